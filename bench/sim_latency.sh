#!/usr/bin/env bash
# Issue 5, acceptance 2, on its own: starts linelocd with the shipped sim profile (renders and stereo keep
# both cores busy during each sweep), waits for the socket, and measures CAN frame -> odom POSE latency at a
# watching client for DURATION seconds (tests/integration/pose_latency.py; it asks for SCHED_FIFO 10).
# Prints the distribution; exit 1 when p99 is above 2 ms. Not a CTest test: this shared machine is too noisy
# to gate on, so BENCHMARKS.md quotes runs of it.
# Usage: sim_latency.sh LINELOCD SOURCE_DIR [DURATION]   (default 45 s)
set -euo pipefail
linelocd="$1" src="$2" duration="${3:-45}"
command -v python3 >/dev/null || { echo "sim_latency: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin sim_latency
mkdir -p "$work/state"
"$linelocd" --config "$src/config/sim.yaml" --socket "$work/l.sock" --state-dir "$work/state" >"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$work/l.sock" 120
sleep 3  # past the start-up (map, classifier, first odometry)
echo "sim_latency: load $(cut -d' ' -f1-3 /proc/loadavg)"
python3 "$src/tests/integration/pose_latency.py" "$work/l.sock" --duration "$duration"
