#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then simulates a run of the robot on the
# embedded campus map, localizes it, prints the error against ground truth and writes the figures to
# lineloc-demo/ (run.png, trajectory.png). Extra arguments go to `lineloc demo` (see --help).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh" lineloc
exec "$root/build/lineloc" demo "$@"
