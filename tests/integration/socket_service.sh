#!/usr/bin/env bash
# Issue 5, acceptance 3-5 with the real linelocd: the replay profile plays a simulated session at its own
# pace, and over the real socket: 64 watchers and the 65th refused, a client that stops reading dropped
# without delaying the others (tests/integration/socket_limits.py measures the delays); bad requests
# (malformed JSON, a 1 MB line, binary garbage, set_pose with NaN or strings) answered with ERROR while the
# daemon keeps serving; SIGTERM -> exit 0 within 1 s with the last pose saved; SIGKILL, then a restart
# resumes from the saved pose (warm start).
# Usage: socket_service.sh LINELOCD LINELOC SOURCE_DIR   (KEEP=1 keeps the work folder)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$3"
command -v python3 >/dev/null || { echo "socket_service: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin socket_service
kill_signal=KILL
"$lineloc" sim --map "$src/config/maps/campus.yaml" --scans 12 --seed 3 --out "$work/session" >/dev/null
cat >"$work/replay.yaml" <<YAML
lineloc_daemon: 1
profile: replay
map: $src/config/maps/campus.yaml
replay: {session: $work/session, speed: 1.0}
state: {dir: $work/state, period: 0.5, warm_start: true}
# The POSE path above the measuring clients' SCHED_FIFO 10 (socket_limits.py), as on the robot and in sim.yaml.
realtime: {threads: {odometry: {priority: 40}, pose: {priority: 20}, server: {priority: 15}}}
YAML
mkdir -p "$work/state"
sock="$work/l.sock"
start_daemon() {
  "$linelocd" --config "$work/replay.yaml" --socket "$sock" >>"$work/daemon.log" 2>&1 &
  pid=$!
  wait_for_daemon "$sock" 120 "$lineloc"
}
start_daemon
# Wait for the first scan pose (the localizer has a fix) before measuring.
{ "$lineloc" watch --socket "$sock" --json || true; } | grep -m1 '"source":"scan"' >/dev/null  # watch ends by SIGPIPE

echo "== 64 watchers, the 65th refused, a slow client dropped"
python3 "$src/tests/integration/socket_limits.py" "$sock" --control 4

echo "== bad requests"
python3 - "$sock" <<'PY'
import json, socket, sys, time
path = sys.argv[1]
def connect():
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.connect(path)
    s.settimeout(10)
    f = s.makefile("rb")
    assert json.loads(f.readline())["class"] == "VERSION"
    return s, f
def reply(f):
    while True:
        m = json.loads(f.readline())
        if m["class"] != "POSE":
            return m
s, f = connect()
watcher, wf = connect()
watcher.sendall(b'{"cmd":"watch","enable":true}\n')
bad = [b'{"cmd":', b'[1,2,3]', b'{"cmd":"fly"}', b'{"cmd":"set_pose","x":"abc","y":1}',
       b'{"cmd":"set_pose","x":NaN,"y":1}', b'{"cmd":"set_pose","x":1e999,"y":1}', bytes(range(256)).replace(b"\n", b""),
       b"x" * (1 << 20)]
for request in bad:
    s.sendall(request + b"\n")
    m = reply(f)
    assert m["class"] == "ERROR", (request[:40], m)
    print("ERROR for", repr(request[:40]), "->", m["message"][:90])
s.sendall(b'{"cmd":"poll"}\n')
m = json.loads(f.readline())  # this connection does not watch: the next line is the reply
assert m["class"] == "POSE", m
s.sendall(b'{"cmd":"status"}\n')
st = reply(f)
assert st["class"] == "STATUS", st
print("the same connection still answers: poll -> POSE, status -> STATUS (bad requests counted:",
      st.get("server", {}).get("bad_requests"), ")")
seen = 0
deadline = time.time() + 5
while time.time() < deadline and seen < 5:
    if json.loads(wf.readline())["class"] == "POSE":
        seen += 1
assert seen >= 5, "the watcher stopped receiving"
print("another client kept receiving POSE throughout")
PY

echo "== SIGTERM: clean exit within 1 s, last pose saved"
before=$(date +%s%N)
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
pid=""
ms=$(( ($(date +%s%N) - before) / 1000000 ))
echo "exit $rc after $ms ms"
[ "$rc" -eq 0 ] && [ "$ms" -lt 1000 ] || { tail -20 "$work/daemon.log"; echo "socket_service: FAILED (SIGTERM)"; exit 1; }
[ -S "$sock" ] && { echo "socket_service: the socket file was left behind"; exit 1; }
python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print('saved pose', s['pose'])" "$work/state/state.json"

echo "== SIGKILL, then a warm start from the saved pose"
start_daemon
{ "$lineloc" watch --socket "$sock" --json || true; } | grep -m1 '"source":"scan"' >/dev/null  # watch ends by SIGPIPE
sleep 1.5  # at least one state write (period 0.5 s) after that fix
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true
pid=""
saved=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['pose']['x'], s['pose']['y'], s['t_unix'])" "$work/state/state.json")
start_daemon  # the killed daemon left its socket file: a stale one is replaced
first=$("$lineloc" watch --socket "$sock" --json -n 1)
# The replay's POSEs carry the session's clock, so the saved pose can be held against the session's ground
# truth at its time: the robot stands where it was killed, and the restarted daemon must resume within 1 m.
python3 - "$saved" "$first" "$work/session/groundtruth.tum" <<'PY'
import bisect, json, math, sys
x, y, t = map(float, sys.argv[1].split())
p = json.loads(sys.argv[2])
gt = [list(map(float, l.split()[:3])) for l in open(sys.argv[3]) if l.strip() and not l.startswith("#")]
ts = [g[0] for g in gt]
i = bisect.bisect_left(ts, t)
if i <= 0 or i >= len(gt):
    sys.exit(f"socket_service: the saved pose's time {t:.3f} is outside the ground truth ({ts[0]:.3f}..{ts[-1]:.3f})")
a, b = gt[i - 1], gt[i]
f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
tx, ty = a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])
saved_err = math.hypot(x - tx, y - ty)
d = math.hypot(p["x"] - x, p["y"] - y)
first_err = math.hypot(p["x"] - tx, p["y"] - ty)
print(f"saved pose {saved_err:.3f} m from the truth at its time; first pose after the restart {d:.3f} m from "
      f"the saved one, {first_err:.3f} m from the truth where the robot was killed")
sys.exit(0 if first_err <= 1.0 else 1)
PY
grep -q "warm start from" "$work/daemon.log" || { echo "socket_service: no warm start in the log"; exit 1; }
kill -TERM "$pid"; wait "$pid" || true; pid=""
echo "socket_service: ok"
