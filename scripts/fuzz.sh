#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) in a separate clang build, build-fuzz/, and runs each for
# SECONDS (default 60) from its seed corpus (tests/fuzz/corpus/<fuzzer>/, read-only) plus its working corpus
# (build-fuzz/corpus/<fuzzer>/, kept between runs: new inputs go there). Prints runs and runs/s per fuzzer;
# exits non-zero when a fuzzer crashes, leaks, times out or fails to build. Crash inputs are written to
# build-fuzz/artifacts/<fuzzer>-crash-*; replay one with `build-fuzz/tests/fuzz/<fuzzer> FILE`.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS]" >&2; exit 2; }
fuzzers=(biclops_reply_fuzz can_decoder_fuzz protocol_request_fuzz)
build="$root/build-fuzz"

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DLINELOC_FUZZ=ON -DBUILD_TESTING=OFF -DLINELOC_BUILD_BENCH=OFF -DLINELOC_WERROR=ON >/dev/null
ninja -C "$build" -j"$(nproc)" "${fuzzers[@]}"

mkdir -p "$build/artifacts"
failed=()
for f in "${fuzzers[@]}"; do
  corpus="$build/corpus/$f"
  seeds="$root/tests/fuzz/corpus/$f"
  mkdir -p "$corpus"
  log="$build/$f.log"
  echo "== $f: ${seconds} s"
  rc=0
  "$build/tests/fuzz/$f" "$corpus" "$seeds" -max_total_time="$seconds" -max_len=1024 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$f-" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  units=$(find "$corpus" -type f | wc -l)
  echo "$f: exit $rc, ${runs:-?} runs, ${rate:-?} runs/s, corpus $units inputs"
  if [ "$rc" -ne 0 ]; then
    echo "$f: FAILED; the end of its log ($log):"
    tail -n 40 "$log"
    failed+=("$f")
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: failed: ${failed[*]}"
  exit 1
fi
echo "fuzz: ok (${#fuzzers[@]} fuzzers, ${seconds} s each)"
