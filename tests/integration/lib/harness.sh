# Shared by the scripts that run the real linelocd (tests/integration/*.sh, bench/sim_latency.sh); sourced,
# not run. It gives each run a scratch folder, removed at exit unless KEEP=1, kills the daemon and one helper
# process at exit, however the script ends, and waits until a started daemon answers.
#
#   . "$src/tests/integration/lib/harness.sh"
#   harness_begin NAME            # sets $work (/tmp/lineloc-NAME.XXXXXX) and the exit trap; NAME prefixes messages
#   "$linelocd" ... >"$work/daemon.log" 2>&1 & pid=$!
#   wait_for_daemon SOCKET [SECONDS] [LINELOC]
#
# Globals: `pid` (the daemon; "" when it has been waited for) and `helper_pid` (e.g. a monitor) are killed at
# exit, the daemon with $kill_signal (TERM unless the script sets KILL: a test that judges a clean exit
# itself does not want the cleanup's TERM to look like one).

harness_begin() {
  name="$1"
  work="$(mktemp -d "/tmp/lineloc-$name.XXXXXX")"
  pid="" helper_pid=""
  trap harness_cleanup EXIT
}

harness_cleanup() {
  if [ -n "$pid" ]; then kill "-${kill_signal:-TERM}" "$pid" 2>/dev/null || true; fi
  if [ -n "$helper_pid" ]; then kill "$helper_pid" 2>/dev/null || true; fi
  if [ "${KEEP:-0}" = 1 ]; then echo "$name: kept $work"; else rm -rf "$work"; fi
}

# Until SOCKET exists, or with LINELOC given until `LINELOC status` answers on it (listening, not just a
# file). Exits the script, with the daemon's log, when the daemon died or after SECONDS (default 60).
wait_for_daemon() {
  local sock="$1" seconds="${2:-60}" client="${3:-}"
  local tries=$((seconds * 10))
  for _ in $(seq 1 "$tries"); do
    if [ -n "$client" ]; then
      "$client" status --socket "$sock" >/dev/null 2>&1 && return 0
    elif [ -S "$sock" ]; then
      return 0
    fi
    kill -0 "$pid" 2>/dev/null || { cat "$work/daemon.log"; echo "$name: linelocd died"; exit 1; }
    sleep 0.1
  done
  tail -20 "$work/daemon.log"
  echo "$name: linelocd did not answer on $sock within $seconds s"
  exit 1
}
