#!/usr/bin/env bash
# `lineloc camera` grabs simulated frames through the decoder (per-frame JSON + a summary), records them and
# replays the recording; `lineloc probe --json` prints valid JSON and exits 0 even with no devices; bad
# arguments exit 2.
set -u
LINELOC="$1"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$LINELOC" camera --source sim -n 10 --record "$TMP/rec" >"$TMP/sim.jsonl" 2>"$TMP/sim.err" || fail "camera sim: exit $? ($(cat "$TMP/sim.err"))"
python3 - "$TMP/sim.jsonl" <<'PY' || fail "camera sim output"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
frames, summary = lines[:-1], lines[-1]
assert len(frames) == 10, len(frames)
assert all(f["bytes"] == 1280 * 960 * 3 and set(f["planes"]) == {"left", "middle", "right"} for f in frames)
assert [f["seq"] for f in frames] == list(range(10)), [f["seq"] for f in frames]
assert summary["summary"] and summary["frames"] == 10 and summary["drops"] == 0, summary
assert abs(summary["fps"] - 15.0) < 0.1, summary
PY

"$LINELOC" camera --source "replay:$TMP/rec" -n 20 --coding RGB8 >"$TMP/replay.jsonl" 2>"$TMP/replay.err" || fail "camera replay: exit $? ($(cat "$TMP/replay.err"))"
python3 - "$TMP/sim.jsonl" "$TMP/replay.jsonl" <<'PY' || fail "replay output"
import json, sys
sim = [json.loads(l) for l in open(sys.argv[1])][:-1]
rep = [json.loads(l) for l in open(sys.argv[2])]
assert rep[-1]["frames"] == 10 and rep[-1]["source"] == "replay", rep[-1]
assert all(abs(a["t"] - b["t"]) < 1e-6 for a, b in zip(sim, rep[:-1]))
PY

"$LINELOC" camera --source sim -n 5 --coding RAW16 --rate 30 | python3 -c '
import json, sys
lines = [json.loads(l) for l in sys.stdin]
assert lines[0]["bytes"] == 1280 * 960 * 2 and set(lines[0]["planes"]) == {"left", "right"}
assert abs(lines[-1]["fps"] - 30.0) < 0.2, lines[-1]' || fail "RAW16 at 30 Hz"

"$LINELOC" probe --json >"$TMP/probe.json" || fail "probe --json exit $?"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); [j[k] for k in ("iidc_cameras", "serial_ports", "can_interfaces", "usb_devices")]' "$TMP/probe.json" || fail "probe --json is not the expected JSON"
"$LINELOC" probe >/dev/null || fail "probe (text) exit $?"

expect_exit() {  # CODE DESCRIPTION ARGS...
  local code="$1" what="$2"
  shift 2
  "$LINELOC" "$@" >/dev/null 2>"$TMP/err"
  local rc=$?
  [ "$rc" -eq "$code" ] || fail "$what: exit $rc, expected $code ($(cat "$TMP/err"))"
  [ "$code" -eq 0 ] || [ -s "$TMP/err" ] || fail "$what: no message on stderr"
}
expect_exit 2 "unknown source" camera --source usb
expect_exit 2 "bad GUID" camera --source dc1394:nothex
expect_exit 2 "bad coding" camera --coding YUV422
expect_exit 2 "zero frames" camera -n 0
expect_exit 1 "missing replay folder" camera --source "replay:$TMP/none"
expect_exit 0 "help" camera --help
if python3 -c 'import json, sys; sys.exit(len(json.load(open(sys.argv[1]))["iidc_cameras"]) != 0)' "$TMP/probe.json"; then
  expect_exit 1 "dc1394 with no camera on the bus" camera --source dc1394 -n 1
fi

[ "$failures" -eq 0 ] && echo "camera_sim: ok"
exit $((failures > 0))
