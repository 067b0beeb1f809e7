#!/usr/bin/env bash
# A regression guard on the acceptance run of issue 2 (the full one is 20 sessions, see BENCHMARKS.md):
# four simulated sessions on the embedded campus map (trees, classifier errors and map errors on, start
# sigma 5 m, heading unknown), 20 scans each, replayed with the default localizer. Fails when fewer than 3
# of the 4 converge within 3 scans, or when pooled ATE / yaw after convergence exceed the targets.
# MAP=FILE runs the same guard on another map v1 file (monaco_tracking.sh does).
set -euo pipefail
LINELOC="$1"
ROOT="$2"
MAP="${MAP:-$ROOT/config/maps/campus.yaml}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
sessions=()
for seed in 1 2 3 4; do
  "$LINELOC" sim --map "$MAP" --scans 20 --seed "$seed" --out "$TMP/s$seed" >/dev/null
  sessions+=("$TMP/s$seed")
done
"$LINELOC" suite "${sessions[@]}" --within 3 --min-converged 3 --max-ate 0.5 --max-yaw 2.0
