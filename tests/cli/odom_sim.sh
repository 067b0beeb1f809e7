#!/usr/bin/env bash
# `lineloc odom --sim -n 20` prints 20 JSON pose lines from the simulated CAN bus, with increasing
# timestamps; bad arguments and configuration exit 2 with a message, a missing device exits 1.
set -u
LINELOC="$1"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$LINELOC" odom --sim -n 20 >"$TMP/out.jsonl" 2>"$TMP/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "odom --sim exit $rc: $(cat "$TMP/err.txt")"
python3 - "$TMP/out.jsonl" <<'PY' || fail "odom --sim output"
import json, sys
lines = open(sys.argv[1]).read().splitlines()
assert len(lines) == 20, f"{len(lines)} lines"
poses = [json.loads(l) for l in lines]
for p in poses:
    for key in ("t_mono", "x", "y", "theta", "d_left", "d_right"):
        assert isinstance(p[key], (int, float)), key
ts = [p["t_mono"] for p in poses]
assert all(b >= a for a, b in zip(ts, ts[1:])), "timestamps go back"
assert abs(ts[-1] - ts[0] - 0.19) < 0.1, f"not at 100 Hz: {ts[-1] - ts[0]}"
assert abs(poses[-1]["theta"]) <= 3.1416
PY
grep -q '"health":"ok"' "$TMP/err.txt" || fail "no ok health report on stderr: $(cat "$TMP/err.txt")"

expect() {  # CODE MESSAGE_PART ARGS...
  local code="$1" part="$2"
  shift 2
  local err rc
  err="$("$LINELOC" odom "$@" 2>&1 >/dev/null)"
  rc=$?
  [ "$rc" -eq "$code" ] || fail "odom $*: exit $rc, expected $code ($err)"
  echo "$err" | grep -q -- "$part" || fail "odom $*: message lacks '$part': $err"
}
expect 2 "exactly one of" -n 3
expect 2 "exactly one of" --sim --can can0
printf 'odometry:\n  track_width: -1\n' >"$TMP/bad.yaml"
expect 2 "odometry.track_width" --sim --config "$TMP/bad.yaml"
expect 2 "cannot read" --sim --config "$TMP/none.yaml"
expect 1 "unix:$TMP/none.sock" --can "unix:$TMP/none.sock" -n 1
expect 1 "nosuchcan0" --can nosuchcan0 -n 1
"$LINELOC" odom --help | grep -q -- "--can" || fail "odom --help"

[ "$failures" -eq 0 ] && echo "odom_sim: ok"
[ "$failures" -eq 0 ]
