#!/usr/bin/env bash
# Issue 5, acceptance 6: the soak. The replay profile plays a simulated session LOOPS times as fast as the
# localizer takes it (speed 0) until SCANS scans are localized; tests/integration/soak_monitor.py samples the
# daemon's RSS from /proc and its scan count over the socket, and fails on RSS growth > 5% from the first loop after
# the warm-up to the last. At
# the exit the daemon logs its totals: every odometry increment played must have been applied and none lost,
# every scan localized, none abandoned.
# Usage: replay_soak.sh LINELOCD LINELOC SOURCE_DIR   (env: SCANS, default 1000; SESSION_SCANS, default 50;
#        SEED, default 7; KEEP=1 keeps the work folder with the RSS samples)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$(cd "$3" && pwd)"
scans="${SCANS:-1000}" per="${SESSION_SCANS:-50}" seed="${SEED:-7}"
command -v python3 >/dev/null || { echo "replay_soak: python3 is needed"; exit 77; }
[ $((scans % per)) -eq 0 ] || { echo "replay_soak: SCANS ($scans) must be a multiple of SESSION_SCANS ($per)"; exit 2; }
loops=$((scans / per))
. "$src/tests/integration/lib/harness.sh"
harness_begin replay_soak
kill_signal=KILL
"$lineloc" sim --map "$src/config/maps/campus.yaml" --scans "$per" --seed "$seed" --out "$work/session" >/dev/null
odometry=$(grep -vc '^#' "$work/session/odometry.tum")
cat >"$work/replay.yaml" <<YAML
lineloc_daemon: 1
profile: replay
map: $src/config/maps/campus.yaml
replay: {session: $work/session, speed: 0, loops: $loops}
state: {dir: $work/state}
YAML
mkdir -p "$work/state"
"$linelocd" --config "$work/replay.yaml" --check --socket "$work/l.sock" >/dev/null
start=$(date +%s)
"$linelocd" --config "$work/replay.yaml" --socket "$work/l.sock" >"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$work/l.sock" 120
monitor=0
python3 "$src/tests/integration/soak_monitor.py" "$pid" "$work/l.sock" --scans "$scans" \
  --warmup $((scans / 10)) --loop-scans "$per" --csv "$work/rss.csv" || monitor=$?
rc=0
wait "$pid" || rc=$?
pid=""
echo "replay_soak: $scans scans ($loops loops of a $per-scan session) in $(( $(date +%s) - start )) s"
[ "$rc" -eq 0 ] || { tail -20 "$work/daemon.log"; echo "replay_soak: linelocd exited $rc"; exit 1; }
totals=$(grep -o 'totals: .*' "$work/daemon.log") || { tail -20 "$work/daemon.log"; echo "replay_soak: no totals in the log"; exit 1; }
echo "replay_soak: $totals"
python3 - "$totals" "$scans" $(( (odometry - 1) * loops )) "$monitor" <<'PY'
import re, sys
totals, want_scans, want_odo, monitor = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
n = lambda pattern: int(re.search(pattern, totals).group(1))
scans, abandoned = n(r"(\d+) scans \("), n(r"\((\d+) abandoned")
odo_in, applied, lost = n(r"odometry (\d+) in"), n(r"(\d+) applied"), n(r"(\d+) lost")
problems = []
if scans != want_scans: problems.append(f"{scans} scans localized, {want_scans} played")
if abandoned: problems.append(f"{abandoned} scans abandoned")
if odo_in != want_odo: problems.append(f"{odo_in} odometry increments entered, {want_odo} played")
if applied != odo_in or lost: problems.append(f"odometry: {applied} applied of {odo_in}, {lost} lost")
if monitor: problems.append("RSS growth over the limit" if monitor == 1 else "the RSS could not be judged")
print(f"replay_soak: odometry {odo_in} played, {applied} applied, {lost} lost; {scans} scans")
for p in problems: print("replay_soak: FAILED:", p)
sys.exit(1 if problems else 0)
PY
echo "replay_soak: ok"
