#!/usr/bin/env bash
# Issue 5, acceptance 4, with the real linelocd and simulated devices (sim profile, faults scheduled by
# `sim.faults`): the pan-tilt's serial line hangs up mid-sweep -> STATUS shows the head not ok, odometry POSEs
# continue, and sweeps resume once it is back; the CAN bus goes silent -> odometry degraded and a POSE with
# converged false; the camera drops frames -> the view is retried and the scan completes.
# Usage: sim_faults.sh LINELOCD LINELOC SOURCE_DIR   (KEEP=1 keeps the work folder)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$3"
command -v python3 >/dev/null || { echo "sim_faults: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin sim_faults
# Stops at about 0, 25, 50, 75, 100, 125 s after the devices start (20 s stands, set here whatever the shipped
# profile says, and 5 m legs): the hang-up lands in the second sweep, the drops in the fourth, the silence at
# the fifth stop, once the pose has converged.
sed -e "s/^  scans: .*/  scans: 7/" -e "s/^  stand_time: .*/  stand_time: 20.0/" \
    -e "s/^sim:/sim:\n  stop_after_scans: 5\n  faults: [{at: 31, pantilt_hangup: 3}, {at: 80, camera_drop: 2}, {at: 110, can_silence: 2}]/" \
    "$src/config/sim.yaml" > "$work/sim.yaml"
mkdir -p "$work/state"
"$linelocd" --config "$work/sim.yaml" --socket "$work/l.sock" --state-dir "$work/state" >"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$work/l.sock" 120 "$lineloc"
# STATUS twice a second, stamped, for the whole run.
( while kill -0 "$pid" 2>/dev/null; do
    "$lineloc" status --socket "$work/l.sock" --json 2>/dev/null >>"$work/status.jsonl" || true
    sleep 0.5
  done ) &
helper_pid=$!
"$lineloc" watch --socket "$work/l.sock" --json >"$work/poses.jsonl"
rc=0
wait "$pid" || rc=$?
pid=""
wait "$helper_pid" 2>/dev/null || true
helper_pid=""
grep -E "sim fault|scan [0-9]+:|abandoned|attempt|silent|pantilt" "$work/daemon.log" || true
[ "$rc" -eq 0 ] || { tail -30 "$work/daemon.log"; echo "sim_faults: linelocd exited $rc"; exit 1; }
python3 - "$work/status.jsonl" "$work/poses.jsonl" "$work/daemon.log" <<'PY'
import json, sys
statuses = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
poses = [json.loads(l) for l in open(sys.argv[2]) if l.startswith('{"class":"POSE"')]
log = open(sys.argv[3]).read()
def state(s, name):
    return next((d["state"] for d in s["drivers"] if d["name"] == name), None)
checks = []
head_not_ok = [s for s in statuses if state(s, "pantilt") != "ok"]
checks.append(("STATUS showed the pan-tilt not ok during the hang-up", bool(head_not_ok)))
if head_not_ok:
    t0, t1 = head_not_ok[0]["t_mono"], head_not_ok[-1]["t_mono"]
    odom = [p["t_mono"] for p in poses if p["source"] == "odom" and t0 - 1 <= p["t_mono"] <= t1 + 1]
    gaps = [b - a for a, b in zip(odom, odom[1:])]
    checks.append((f"odometry POSEs continued while the head was away (max gap {max(gaps, default=99):.3f} s)",
                   bool(gaps) and max(gaps) < 0.5))
    later = [p for p in poses if p["source"] == "scan" and p["t_mono"] > t1]
    checks.append((f"sweeps resumed after the head came back ({len(later)} scans later)", len(later) >= 1))
# (Before the first scan the bus may not be connected yet: that is start-up, not the fault.)
first_scan = min((p["t_mono"] for p in poses if p["source"] == "scan"), default=float("inf"))
silent = [s for s in statuses if state(s, "odometry") != "ok" and s["t_mono"] > first_scan]
checks.append(("STATUS showed the odometry not ok during the CAN silence", bool(silent)))
if silent:
    t_silent = silent[0]["t_mono"]
    before = [p for p in poses if p["t_mono"] < t_silent - 1]
    was_converged = bool(before) and before[-1]["converged"]
    unconverged = [p for p in poses if t_silent - 1 <= p["t_mono"] and not p["converged"]]
    checks.append((f"the pose was converged before the silence ({was_converged}) and a POSE said converged false "
                   f"after it ({len(unconverged)})", was_converged and bool(unconverged)))
checks.append(("the camera's dropped frames were retried", "attempt 1 of" in log))
scans = sum(1 for p in poses if p["source"] == "scan")
checks.append((f"the run still delivered its scans ({scans})", scans >= 5))
for what, ok in checks:
    print(("ok      " if ok else "FAILED  ") + what)
sys.exit(0 if all(ok for _, ok in checks) else 1)
PY
echo "sim_faults: ok"
