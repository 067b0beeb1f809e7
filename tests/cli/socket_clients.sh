#!/usr/bin/env bash
# The socket client commands (lineloc pose | watch | status | set-pose | global) through the real binary:
# no daemon -> exit 1 with one message naming the socket and how to start linelocd; bad arguments -> exit 2;
# then against a small protocol v1 server written here (tools must work with any v1 server): human output,
# --json, a refused set_pose, and watch -n. Usage: socket_clients.sh <lineloc binary> <repo root>
set -u
LINELOC="$1"
TMP="$(mktemp -d /tmp/lineloc-cli-XXXXXX)"
SERVER_PID=""
trap '[ -n "$SERVER_PID" ] && kill "$SERVER_PID" 2>/dev/null; rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {  # CODE MESSAGE_PART ARGS...
  local code="$1" part="$2"
  shift 2
  local err rc
  err="$("$LINELOC" "$@" 2>&1 >/dev/null)"
  rc=$?
  [ "$rc" -eq "$code" ] || fail "$*: exit $rc, expected $code ($err)"
  echo "$err" | grep -qF -- "$part" || fail "$*: message lacks '$part': $err"
}

# No daemon: a missing socket, and a stale socket file nobody listens on.
for cmd in pose watch status global "set-pose 1 2"; do
  # shellcheck disable=SC2086
  expect 1 "cannot connect to linelocd at $TMP/none.sock" $cmd --socket "$TMP/none.sock"
done
expect 1 "systemctl start linelocd" pose --socket "$TMP/none.sock"
python3 -c "import socket,sys; s=socket.socket(socket.AF_UNIX); s.bind(sys.argv[1])" "$TMP/stale.sock"
expect 1 "$TMP/stale.sock: Connection refused" status --socket "$TMP/stale.sock"
LINELOC_SOCKET="$TMP/env.sock" expect 1 "at $TMP/env.sock" pose
[ "$("$LINELOC" pose --socket "$TMP/none.sock" 2>&1 | wc -l)" -eq 1 ] || fail "no-daemon message is not one line"

# Bad arguments: exit 2 before connecting.
expect 2 "position is required" set-pose --socket "$TMP/none.sock"
expect 2 "" set-pose 1 --socket "$TMP/none.sock"
expect 2 "" set-pose 1 2 3 4 --socket "$TMP/none.sock"
expect 2 "" set-pose one 2 --socket "$TMP/none.sock"
expect 2 "--sigma-xy must be > 0" set-pose 1 2 --sigma-xy 0 --socket "$TMP/none.sock"
expect 2 "--sigma-theta must be > 0" set-pose 1 2 90 --sigma-theta -5 --socket "$TMP/none.sock"
expect 2 "--sigma-theta needs THETA" set-pose 1 2 --sigma-theta 5 --socket "$TMP/none.sock"
expect 2 "finite" set-pose nan 2 --socket "$TMP/none.sock"
expect 2 "-n must be >= 0" watch -n -1 --socket "$TMP/none.sock"
expect 2 "" pose --bogus
"$LINELOC" set-pose --help | grep -q -- "--sigma-theta" || fail "set-pose --help"

# A small v1 server: VERSION, poll -> POSE, status -> STATUS, watch -> 3 POSEs, set_pose with x > 1000 ->
# ERROR; it logs the requests it received.
cat >"$TMP/server.py" <<'PY'
import json, os, socket, sys, threading
path, log = sys.argv[1], open(sys.argv[2], "a", buffering=1)
pose = {"class": "POSE", "seq": 1, "t": 1.7e9, "t_mono": 5.0, "frame": "map", "x": 12.5, "y": -3.25,
        "theta": 1.5707963267948966, "cov": [0.01, 0, 0, 0, 0.04, 0, 0, 0, 0.0003], "source": "scan",
        "converged": True, "particles": 2000, "neff": 812.0}
status = {"class": "STATUS", "t": 1.7e9, "t_mono": 5.0, "profile": "sim", "state": "degraded",
          "drivers": [{"name": "pantilt", "kind": "sim", "state": "down", "rate_hz": 0.0, "frames": 3,
                       "errors": 2, "retries": 1, "drops": 0, "reconnects": 1, "last_data_age_s": 4.5,
                       "detail": "no reply"}],
          "queues": [], "scans": 4, "scans_abandoned": 1, "last_scan_duration_s": 6.2, "converged": False,
          "clients": 1, "notes": []}
def send(c, m): c.sendall((json.dumps(m) + "\n").encode())
def serve(c):
    try:
        serve_requests(c)
    except OSError:  # a client that got what it wanted and left
        pass
    c.close()
def serve_requests(c):
    send(c, {"class": "VERSION", "release": "fake", "proto_major": 1, "proto_minor": 0})
    for line in c.makefile("rb"):
        r = json.loads(line)
        log.write(json.dumps(r) + "\n")
        if r["cmd"] == "poll": send(c, pose)
        elif r["cmd"] == "status": send(c, status)
        elif r["cmd"] == "watch":
            for i in range(3): send(c, dict(pose, seq=10 + i, source="odom"))
        elif r["cmd"] == "set_pose" and r["x"] > 1000: send(c, {"class": "ERROR", "message": "outside the map"})
s = socket.socket(socket.AF_UNIX); s.bind(path); s.listen(8)
open(path + ".ready", "w").close()
while True:
    c, _ = s.accept()
    threading.Thread(target=serve, args=(c,), daemon=True).start()
PY
python3 "$TMP/server.py" "$TMP/s.sock" "$TMP/requests.log" &
SERVER_PID=$!
for _ in $(seq 100); do [ -e "$TMP/s.sock.ready" ] && break; sleep 0.1; done
S=(--socket "$TMP/s.sock")

out="$("$LINELOC" pose "${S[@]}")" || fail "pose: exit $?"
for part in "x 12.500 m" "y -3.250 m" "theta 90.0 deg" "sigma 10.0 cm, 20.0 cm, 0.99 deg" "scan" "converged"; do
  echo "$out" | grep -qF -- "$part" || fail "pose output lacks '$part': $out"
done
"$LINELOC" pose --json "${S[@]}" | python3 -c "import json,sys; assert json.load(sys.stdin)['class'] == 'POSE'" ||
  fail "pose --json"
out="$("$LINELOC" status "${S[@]}")" || fail "status: exit $?"
for part in "linelocd sim: degraded" "pantilt" "down" "no reply" "4 scans (1 abandoned)"; do
  echo "$out" | grep -qF -- "$part" || fail "status output lacks '$part': $out"
done
[ "$("$LINELOC" watch -n 3 --json "${S[@]}" | grep -c '"source": "odom"')" -eq 3 ] || fail "watch -n 3 --json"
[ "$("$LINELOC" watch -n 2 "${S[@]}" | grep -c 'odom')" -eq 2 ] || fail "watch -n 2"
"$LINELOC" set-pose -4.5 7 180 --sigma-xy 0.5 --sigma-theta 20 "${S[@]}" >/dev/null || fail "set-pose accepted"
python3 - "$TMP/requests.log" <<'PY' || fail "set_pose request on the wire"
import json, math, sys
reqs = [json.loads(l) for l in open(sys.argv[1])]
sp = [r for r in reqs if r["cmd"] == "set_pose"][0]
assert sp["x"] == -4.5 and sp["y"] == 7 and sp["sigma_xy"] == 0.5, sp
assert abs(sp["theta"] - math.pi) < 1e-12 and abs(sp["sigma_theta"] - math.radians(20)) < 1e-12, sp
PY
expect 1 "linelocd refused: outside the map" set-pose 2000 0 "${S[@]}"
"$LINELOC" global "${S[@]}" | grep -q "accepted" || fail "global"

[ "$failures" -eq 0 ] && echo "socket_clients: ok"
[ "$failures" -eq 0 ]
