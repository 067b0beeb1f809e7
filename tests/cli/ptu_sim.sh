#!/usr/bin/env bash
# `lineloc ptu --sim` homes the simulated head, moves, sweeps and reports status: one JSON object per action
# with the positions the head reached; bad arguments exit 2 with a message.
set -u
LINELOC="$1"
command -v python3 >/dev/null || { echo "SKIP: python3 needed to check the JSON"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0

"$LINELOC" ptu --sim --velocity 360 --settle 0.02 home move 90 20 sweep status >"$TMP/out.jsonl" 2>"$TMP/err"
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "FAIL: ptu --sim exited $rc: $(cat "$TMP/err")"
  failures=$((failures + 1))
fi
python3 - "$TMP/out.jsonl" <<'PY' || failures=$((failures + 1))
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
def check(cond, what):
    if not cond:
        print("FAIL:", what); sys.exit(1)
check([l["action"] for l in lines] == ["home", "move", "sweep", "status"], "one object per action, in order: %s" % lines)
check(all(l["ok"] for l in lines), "every action ok")
home, move, sweep, status = lines
check(abs(home["position"]["pan_deg"]) < 0.1 and abs(home["position"]["tilt_deg"]) < 0.1, "home ends at 0,0")
check(abs(move["actual"]["pan_deg"] - 90) < 0.5 and abs(move["actual"]["tilt_deg"] - 20) < 0.5, "move 90 20")
pans = [s["pan_deg"] for s in sweep["stops"]]
check(len(pans) == 6, "six sweep stops")
check(all(abs(p - e) < 0.5 for p, e in zip(pans, [-120, -60, 0, 60, 120, 180])), "sweep pans %s" % pans)
check(all(abs(s["tilt_deg"] - 20) < 0.5 for s in sweep["stops"]), "sweep at tilt 20")
check(status["homed"] is True and status["health"]["health"] == "ok", "status: homed, health ok")
check(status["health"]["frames"] > 50 and status["health"]["state"] == "running", "status counters")
PY

# expect_bad DESCRIPTION ARGS...: exit 2 and a message on stderr.
expect_bad() {
  local what="$1"
  shift
  local err rc
  err="$("$LINELOC" ptu "$@" 2>&1 >/dev/null)"
  rc=$?
  if [ "$rc" -ne 2 ] || [ -z "$err" ]; then
    echo "FAIL: $what: exit $rc, expected 2 with a message ($err)"
    failures=$((failures + 1))
  fi
}
expect_bad "no port nor --sim" home
expect_bad "both --port and --sim" --sim --port /dev/null home
expect_bad "unknown action" --sim spin
expect_bad "move without numbers" --sim home move 90
expect_bad "move outside the soft limits" --sim home move 0 75
expect_bad "move before home" --sim move 10 10
expect_bad "bad baud" --port /dev/null --baud 1234 status

# A port that does not exist is a device failure: exit 1.
"$LINELOC" ptu --port "$TMP/no-such-tty" status >/dev/null 2>"$TMP/err2"
rc=$?
if [ "$rc" -ne 1 ]; then
  echo "FAIL: missing port: exit $rc, expected 1"
  failures=$((failures + 1))
fi

[ "$failures" -eq 0 ] && echo "ptu_sim: ok"
exit $((failures > 0))
