#!/usr/bin/env bash
# campus_tracking.sh's guard on a map nothing was tuned on: the centre of Monaco (OpenStreetMap,
# ../shared/data/osm/monaco.osm.pbf, cut to a 1.6 x 1.6 km box: ~2300 buildings, dense), imported with
# `lineloc map import --bbox`. Four simulated sessions (seeds 1-4, 20 scans, the simulator's defaults);
# at least 3 must converge within 3 scans, and pooled ATE / yaw after convergence stay within issue 2's
# targets. Seed 3 is expected to miss: its route runs between two large buildings that the simulator drew
# 1.7-1.9 m off (BENCHMARKS.md, session 25). Skips (77) without the shared data.
set -euo pipefail
LINELOC="$1"
ROOT="$2"
PBF="$ROOT/../shared/data/osm/monaco.osm.pbf"
[ -f "$PBF" ] || { echo "skip: $PBF is absent (shared data not available)"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
"$LINELOC" map import "$PBF" --out "$TMP/monaco.yaml" --bbox 43.733,7.413,43.745,7.432 >/dev/null
MAP="$TMP/monaco.yaml" bash "$(dirname "$0")/campus_tracking.sh" "$LINELOC" "$ROOT"
