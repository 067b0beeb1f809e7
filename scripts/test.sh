#!/usr/bin/env bash
# The README's test command: installs what is missing, builds everything with warnings as errors and runs
# every CTest test (unit, integration, replay; tests that need ../shared/data skip when it is absent).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/build.sh"
ctest --test-dir "$root/build" -j"$(nproc)" --output-on-failure "$@"
