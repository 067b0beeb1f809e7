#!/usr/bin/env bash
# Issue 6, protocol v1.1 with the real linelocd: the replay profile plays a short simulated session, and over
# the real socket a watcher that asks for particles and grid gets PARTICLES and GRID lines while a v1.0
# watcher gets neither (tests/integration/live_view_check.py), and `lineloc watch --particles N --grid`
# prints their one-line summaries. About 30 s.
# Usage: socket_live_view.sh LINELOCD LINELOC SOURCE_DIR   (KEEP=1 keeps the work folder)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$(cd "$3" && pwd)"
command -v python3 >/dev/null || { echo "socket_live_view: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin socket_live_view
kill_signal=KILL
"$lineloc" sim --map "$src/config/maps/campus.yaml" --scans 12 --seed 5 --out "$work/session" >/dev/null
cat >"$work/replay.yaml" <<YAML
lineloc_daemon: 1
profile: replay
map: $src/config/maps/campus.yaml
replay: {session: $work/session, speed: 1.0, loops: 100}
state: {dir: $work/state, period: 0.5, warm_start: false}
YAML
mkdir -p "$work/state"
sock="$work/l.sock"
"$linelocd" --config "$work/replay.yaml" --socket "$sock" >>"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$sock" 120 "$lineloc"

echo "== PARTICLES and GRID to the watcher that asked, nothing new to a v1.0 watcher"
python3 "$src/tests/integration/live_view_check.py" "$sock" --particles 300 --timeout 40 ||
  { tail -20 "$work/daemon.log"; echo "socket_live_view: FAILED"; exit 1; }

echo "== lineloc watch --particles 100 --grid"
# watch ends by SIGPIPE once awk has one summary of each; timeout guards a daemon that sends neither.
{ timeout 40 "$lineloc" watch --socket "$sock" --particles 100 --grid || true; } |
  awk '/^particles scan/ && !p { print; p = 1 } /^grid scan/ && !g { print; g = 1 } p && g { exit }' |
  tee "$work/summaries.txt"
grep -q '^particles scan [0-9]*: [0-9]* of [0-9]* sent' "$work/summaries.txt" &&
  grep -q '^grid scan [0-9]*: [0-9]* x [0-9]* px' "$work/summaries.txt" ||
  { echo "socket_live_view: lineloc watch did not print both summaries"; exit 1; }
"$lineloc" watch --socket "$sock" --particles 10001 2>"$work/bad.txt" && { echo "socket_live_view: --particles 10001 accepted"; exit 1; }
grep -q "particles" "$work/bad.txt" || { cat "$work/bad.txt"; echo "socket_live_view: no error naming --particles"; exit 1; }

kill -TERM "$pid"; wait "$pid" || true; pid=""
echo "socket_live_view: ok"
