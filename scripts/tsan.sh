#!/usr/bin/env bash
# The driver and daemon tests (the code that crosses threads: drivers, their simulators, the hotplug wiring,
# the daemon's threads and socket service) under ThreadSanitizer: builds only driver_tests and daemon_tests
# (no tools/) in build-tsan/ and runs their CTest tests (labels drivers, daemon). Any race report fails the test that raised it (halt_on_error) and the script; a failure without
# one (a timing budget missed under instrumentation) is retried once.
# Kernels with more mmap randomization than this TSan runtime knows ("unexpected memory mapping") need ASLR
# off: then the build (gtest discovery runs the binary) and the tests run under `setarch -R`.
# Usage: scripts/tsan.sh [ctest args...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-tsan"
# tests/sanitizers/tsan.supp: OpenCV's TBB workers are not instrumented (see there).
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1 second_deadlock_stack=1 history_size=4} suppressions=$root/tests/sanitizers/tsan.supp"

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINELOC_SANITIZE=thread \
  -DLINELOC_WERROR=ON -DLINELOC_BUILD_BENCH=OFF >/dev/null

# Does a TSan binary start here? Probe with a one-line program rather than the (not yet built) tests.
run=()
probe="$build/tsan_probe"
echo 'int main() { return 0; }' | c++ -x c++ -fsanitize=thread -o "$probe" -
if ! "$probe" >/dev/null 2>&1; then
  if setarch "$(uname -m)" -R "$probe" >/dev/null 2>&1; then
    echo "tsan: this kernel's ASLR breaks the TSan runtime; running with setarch -R (ASLR off)"
    run=(setarch "$(uname -m)" -R)
  else
    echo "tsan: a TSan binary does not start here, even with setarch -R:" >&2
    "$probe" || true
    exit 1
  fi
fi

targets=(driver_tests)
# grep without -q reads to the end, so ninja never dies of SIGPIPE under pipefail.
ninja -C "$build" -t targets all | grep '^daemon_tests:' >/dev/null && targets+=(daemon_tests)
"${run[@]}" ninja -C "$build" -j"$(nproc)" "${targets[@]}"
log="$build/ctest-drivers.log"
if ! "${run[@]}" ctest --test-dir "$build" -L 'drivers|daemon' -j"$(nproc)" --output-on-failure "$@" 2>&1 | tee "$log"; then
  # A race report fails for good. Other failures here are the simulators' real-time budgets missed under
  # instrumentation (e.g. a Biclops homing that overruns to the limit switch): those get one more try.
  if grep -q "WARNING: ThreadSanitizer" "$log"; then
    echo "tsan: ThreadSanitizer reported a race (see above)" >&2
    exit 1
  fi
  echo "tsan: failures without a race report; running the failed tests once more"
  "${run[@]}" ctest --test-dir "$build" --rerun-failed --output-on-failure
fi
