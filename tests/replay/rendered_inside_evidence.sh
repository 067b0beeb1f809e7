#!/usr/bin/env bash
# A second regression guard on the image path (issue 3, acceptance 4), on three rendered sessions whose
# result depends on how the likelihood charges samples that land inside a drawn building: seeds 8, 9 and
# 10 on the embedded campus map (trees on), 5 scans each, localized from their raw frames with
# config/classifier/sim.yaml. rendered_tracking.sh (seeds 3 and 5) does not see that dependence: the
# floor-only inside penalty (likelihood.inside_floor_only, off by default) keeps seeds 3 and 5 good but
# loses these. Which of their points land inside a building, and why, was not measured; the figures below
# are what was. Measured at d22944e with filter seeds 1-4: defaults 0.398-0.404 m pooled ATE after
# convergence, yaw 0.70-0.74 deg; with `likelihood: {inside_floor_only: true}` 0.594-0.604 m (BENCHMARKS.md,
# session 28). Fails when a session does not converge within 3 scans, or the pooled ATE exceeds 0.48 m or
# its yaw RMSE 0.9 deg. About a minute of rendering and a few seconds of replay per session on one core.
set -euo pipefail
LINELOC="$1"
ROOT="$2"
[ -f "$ROOT/config/classifier/sim.yaml" ] || { echo "skip: no config/classifier/sim.yaml"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
sessions=()
for seed in 8 9 10; do
  "$LINELOC" sim --map "$ROOT/config/maps/campus.yaml" --scans 5 --seed "$seed" --frames --out "$TMP/s$seed" \
    >/dev/null 2>&1
  sessions+=("$TMP/s$seed")
done
"$LINELOC" suite "${sessions[@]}" --from frames --model "$ROOT/config/classifier/sim.yaml" --within 3 \
  --min-converged 3 --max-ate 0.48 --max-yaw 0.9
