#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then starts linelocd with the sim profile on the
# embedded campus map (every device simulated: the rendered XB3, the pty Biclops, the unix-socket CAN bus),
# shows the poses live as they arrive (`lineloc watch`), stops after the route, prints the error against the
# simulator's ground truth and writes the figure to lineloc-demo/trajectory.png.
#   bash scripts/demo.sh [--scans N] [--seed S] [--stand SECONDS] [--out DIR]
#     (defaults: 10 scans, seed 1, 40 s standing at each stop, lineloc-demo)
#   bash scripts/demo.sh --offline [lineloc demo options]     (the offline demo: simulate, replay, evaluate)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${1:-}" = "--offline" ]; then
  shift
  bash "$root/scripts/build.sh" lineloc
  exec "$root/build/lineloc" demo "$@"
fi
scans=10 seed=1 stand=40 out=lineloc-demo
while [ $# -gt 0 ]; do
  case "$1" in
    --scans) scans="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --stand) stand="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "demo.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$scans" =~ ^[1-9][0-9]*$ ]] || { echo "demo.sh: --scans must be a positive integer" >&2; exit 2; }
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "demo.sh: --seed must be a non-negative integer" >&2; exit 2; }
[[ "$stand" =~ ^[1-9][0-9]*$ ]] || { echo "demo.sh: --stand must be a positive number of seconds" >&2; exit 2; }
bash "$root/scripts/build.sh" lineloc linelocd
mkdir -p "$out"
out="$(cd "$out" && pwd)"
rm -rf "$out/state" && mkdir -p "$out/state"
# The shipped sim profile with this route: one stop more than scans (the first stand may pass while the head
# homes), ending the run after the scans. Relative paths in it resolve to the shipped data. The simulated
# robot keeps its schedule whatever the daemon does, so each stand must outlast a sweep: six rendered views
# take 10-15 s on two idle cores and 20-35 s beside a parallel build; a sweep the robot drives away from is
# abandoned (the shipped profile stands 40 s too).
sed -e "s/^  scans: .*/  scans: $((scans + 1))/" -e "s/^  seed: .*/  seed: $seed/" \
    -e "s/^  stand_time: .*/  stand_time: $stand/" \
    -e "s/^sim:/sim:\n  stop_after_scans: $scans/" "$root/config/sim.yaml" > "$out/sim.yaml"
sock="$out/lineloc.sock"
echo "demo: linelocd --config $out/sim.yaml (log: $out/linelocd.log); about $(((scans + 1) * (stand + 8) / 60 + 1)) min"
"$root/build/linelocd" --config "$out/sim.yaml" --socket "$sock" --state-dir "$out/state" >"$out/linelocd.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT INT TERM
for _ in $(seq 1 600); do
  [ -S "$sock" ] && break
  kill -0 "$pid" 2>/dev/null || { tail -20 "$out/linelocd.log"; echo "demo: linelocd failed to start" >&2; exit 1; }
  sleep 0.1
done
"$root/build/lineloc" watch --socket "$sock" --max-rate 1 --tum "$out/estimate.tum"
wait "$pid"
trap - EXIT INT TERM
echo "demo: error against ground truth ($out/state/groundtruth.tum):"
"$root/build/lineloc" eval --gt "$out/state/groundtruth.tum" --est "$out/estimate.tum" --plot "$out/trajectory.png"
echo "demo: figure: $out/trajectory.png"
# linelocd's last words count the scans it took and abandoned (a sweep the robot drove away from).
totals="$(grep -o 'totals: [0-9]* scans ([0-9]* abandoned)' "$out/linelocd.log" | tail -1 || true)"
taken="$(echo "$totals" | sed -n 's/totals: \([0-9]*\) scans.*/\1/p')"
abandoned="$(echo "$totals" | sed -n 's/.*(\([0-9]*\) abandoned)/\1/p')"
if [ -n "$abandoned" ] && [ "$abandoned" -gt 0 ]; then
  echo "demo: warning: ${taken} scans taken, ${abandoned} abandoned because the robot drove on during the" \
       "sweep (a busy machine renders slowly); run again with a longer --stand (now ${stand} s)" >&2
fi
