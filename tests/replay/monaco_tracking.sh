#!/usr/bin/env bash
# The tracking guard of campus_tracking.sh on a map nothing was tuned on: the centre of Monaco (OpenStreetMap,
# ../shared/data/osm/monaco.osm.pbf, cut to a 1.6 x 1.6 km box: ~2300 buildings, dense), imported with
# `lineloc map import --bbox`. Four simulated sessions (seeds 1-4, 20 scans, the simulator's defaults:
# trees, classifier errors, map errors, start sigma 5 m, heading unknown). Fails when fewer than 3 of the 4
# converge within 3 scans, or when pooled ATE / yaw after convergence exceed issue 2's targets. Seed 3 is
# expected to miss: its route runs between two large buildings that the simulator drew 1.7-1.9 m off
# (BENCHMARKS.md, session 25). Skips (77) without the shared data.
set -euo pipefail
LINELOC="$1"
ROOT="$2"
PBF="$ROOT/../shared/data/osm/monaco.osm.pbf"
[ -f "$PBF" ] || { echo "skip: $PBF is absent (shared data not available)"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
"$LINELOC" map import "$PBF" --out "$TMP/monaco.yaml" --bbox 43.733,7.413,43.745,7.432 >/dev/null 2>&1
sessions=()
for seed in 1 2 3 4; do
  "$LINELOC" sim --map "$TMP/monaco.yaml" --scans 20 --seed "$seed" --out "$TMP/s$seed" >/dev/null
  sessions+=("$TMP/s$seed")
done
"$LINELOC" suite "${sessions[@]}" --within 3 --min-converged 3 --max-ate 0.5 --max-yaw 2.0
