#!/usr/bin/env bash
# Issue 5, acceptance 1, with the real linelocd and simulated devices: the sim profile on the campus map
# (rendered camera, pty Biclops, unix-socket CAN bus, each driven by the real driver). `lineloc watch` reads
# the POSE lines off the socket until the daemon ends its route; then the scan poses are scored against the
# simulator's ground truth (ATE RMSE after convergence <= 0.5 m) and the odometry-rate poses between scans
# are counted (>= 20 Hz). CTest runs a short route; SCANS=30 is the acceptance run (BENCHMARKS.md).
# Usage: sim_route.sh LINELOCD LINELOC SOURCE_DIR   (env: SCANS, default 6; SEED, default 1; KEEP=1)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$3"
scans="${SCANS:-6}" seed="${SEED:-1}"
command -v python3 >/dev/null || { echo "sim_route: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin sim_route
# The shipped profile, with a route of SCANS + 1 stops (the first stand may be over before the head has
# homed) that ends the run after SCANS scans. Relative paths fall back to the source tree's config/.
sed -e "s/^  scans: .*/  scans: $((scans + 1))/" -e "s/^  seed: .*/  seed: $seed/" \
    -e "s/^sim:/sim:\n  stop_after_scans: $scans/" "$src/config/sim.yaml" > "$work/sim.yaml"
mkdir -p "$work/state"
"$linelocd" --config "$work/sim.yaml" --check --socket "$work/l.sock" --state-dir "$work/state"
"$linelocd" --config "$work/sim.yaml" --socket "$work/l.sock" --state-dir "$work/state" >"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$work/l.sock" 120
# Acceptance 2 on the side: CAN frame -> POSE latency, reported (this shared machine is too noisy to gate on).
python3 "$src/tests/integration/pose_latency.py" "$work/l.sock" --duration 30 --p99-ms 1e9 >"$work/latency.txt" 2>&1 &
latency_pid=$!
"$lineloc" watch --socket "$work/l.sock" --json --tum "$work/est.tum" >"$work/poses.jsonl"
wait "$latency_pid" || true
cat "$work/latency.txt"
rc=0
wait "$pid" || rc=$?
pid=""
grep -E "scan [0-9]+:|abandoned|error" "$work/daemon.log" || true
[ "$rc" -eq 0 ] || { tail -30 "$work/daemon.log"; echo "sim_route: linelocd exited $rc"; exit 1; }
"$lineloc" eval --gt "$work/state/groundtruth.tum" --est "$work/est.tum" --json >"$work/eval.json"
python3 - "$work/eval.json" "$work/poses.jsonl" "$scans" <<'PY'
import json, statistics, sys
ev = json.load(open(sys.argv[1]))
poses = [json.loads(l) for l in open(sys.argv[2]) if l.startswith('{"class":"POSE"')]
want = int(sys.argv[3])
scan_t = [p["t_mono"] for p in poses if p["source"] == "scan"]
odom = [p["t_mono"] for p in poses if p["source"] == "odom"]
rates = []
for a, b in zip(scan_t, scan_t[1:]):
    n = sum(1 for t in odom if a < t < b)
    rates.append(n / (b - a))
ate = ev.get("ate_rmse_after")
print(f"sim_route: {len(scan_t)} scan poses (want {want}), converged at scan {ev.get('converged_at')}, "
      f"ATE after convergence {ate} m, ATE all {ev.get('ate_rmse')} m")
if rates:
    print(f"sim_route: odom POSE rate between scans: min {min(rates):.1f} Hz, median "
          f"{statistics.median(rates):.1f} Hz over {len(rates)} gaps")
# A sweep abandoned on a loaded machine (the robot left before the six renders were done) costs a scan; the
# route must still deliver most of them.
ok = len(scan_t) >= max(2, (4 * want + 4) // 5) and ate is not None and ate <= 0.5 and rates and min(rates) >= 20
print("sim_route:", "ok" if ok else "FAILED")
sys.exit(0 if ok else 1)
PY
