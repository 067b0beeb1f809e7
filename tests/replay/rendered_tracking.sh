#!/usr/bin/env bash
# A cheap regression guard on the image path (issue 3, acceptance 4; the full run is ten 10-scan sessions,
# see BENCHMARKS.md): two rendered sessions on the embedded campus map (trees on), 5 scans each, localized
# from their raw frames (decode, rectify, disparity, classifier config/classifier/sim.yaml, reprojection).
# Fails when either does not converge within 3 scans, or the pooled ATE after convergence exceeds 0.36 m or
# its yaw RMSE 0.7 deg. Measured at 48d9bbd with filter seeds 1-4: 0.244-0.272 m and 0.38-0.40 deg, against
# 0.446-0.464 m and 0.90-0.98 deg with the column fit off (stereo.column_fit.enabled false), which this
# catches.
# About a minute of rendering and a few seconds of replay per session on one core.
set -euo pipefail
LINELOC="$1"
ROOT="$2"
[ -f "$ROOT/config/classifier/sim.yaml" ] || { echo "skip: no config/classifier/sim.yaml"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
sessions=()
for seed in 3 5; do
  "$LINELOC" sim --map "$ROOT/config/maps/campus.yaml" --scans 5 --seed "$seed" --frames --out "$TMP/s$seed" \
    >/dev/null 2>&1
  sessions+=("$TMP/s$seed")
done
"$LINELOC" suite "${sessions[@]}" --from frames --model "$ROOT/config/classifier/sim.yaml" --within 3 \
  --min-converged 2 --max-ate 0.36 --max-yaw 0.7
