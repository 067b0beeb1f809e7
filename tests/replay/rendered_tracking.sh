#!/usr/bin/env bash
# A cheap regression guard on the image path (issue 3, acceptance 4; the full run is ten 10-scan sessions,
# see BENCHMARKS.md): two rendered sessions on the embedded campus map (trees on), 5 scans each, localized
# from their raw frames (decode, rectify, disparity, classifier config/classifier/sim.yaml, reprojection).
# Fails when either does not converge within 3 scans, or the pooled ATE after convergence exceeds 0.46 m or
# its yaw RMSE 0.6 deg. Measured at 0e2f87b (the texture check on) with filter seeds 1-4: 0.380-0.419 m and
# 0.40-0.47 deg, against 0.407-0.435 m and 0.80 deg with the column fit off as well (stereo.column_fit.enabled
# false), which the yaw bound catches. These two short sessions are among those the texture check makes
# worse (at 48d9bbd, without it: 0.244-0.272 m, 0.38-0.40 deg); over twenty 10-scan sessions it took the
# count under 0.5 m from 14 to 17 (BENCHMARKS.md, session 24).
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
  --min-converged 2 --max-ate 0.46 --max-yaw 0.6
