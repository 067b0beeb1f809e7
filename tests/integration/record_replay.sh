#!/usr/bin/env bash
# Issue 5, `linelocd --record DIR`: the sim profile records a short route (raw frames with the pan/tilt angles
# measured at each view, the OmniScans, the wheel odometry, its map and start), and `lineloc replay` of the
# recording reproduces the daemon's scan poses, both from the recorded OmniScans and through the image path
# from the raw frames. Also checks that the recording is self-contained (relative paths, its own map) and on
# one clock (frame, scan and odometry times are unix seconds of the same run).
# Usage: record_replay.sh LINELOCD LINELOC SOURCE_DIR   (env: SCANS, default 3; KEEP=1)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$3"
scans="${SCANS:-3}"
command -v python3 >/dev/null || { echo "record_replay: python3 is needed"; exit 77; }
. "$src/tests/integration/lib/harness.sh"
harness_begin record_replay
sed -e "s/^  scans: .*/  scans: $((scans + 1))/" -e "s/^sim:/sim:\n  stop_after_scans: $scans/" \
  "$src/config/sim.yaml" >"$work/sim.yaml"
mkdir -p "$work/state"
"$linelocd" --config "$work/sim.yaml" --socket "$work/l.sock" --state-dir "$work/state" --record "$work/rec" \
  >"$work/daemon.log" 2>&1 &
pid=$!
wait_for_daemon "$work/l.sock" 120
"$lineloc" watch --socket "$work/l.sock" --json --tum "$work/daemon.tum" >/dev/null 2>&1 || true
rc=0
wait "$pid" || rc=$?
pid=""
[ "$rc" -eq 0 ] || { tail -30 "$work/daemon.log"; echo "record_replay: linelocd exited $rc"; exit 1; }
# Moved elsewhere, the recording must still load: nothing in it may point back at where it was made.
mv "$work/rec" "$work/moved"
"$lineloc" replay "$work/moved" --from scans --out "$work/scans.tum" >"$work/replay_scans.log" 2>&1 ||
  { cat "$work/replay_scans.log"; echo "record_replay: replay --from scans failed"; exit 1; }
# The daemon's classifier (config/sim.yaml: classifier/camvid.yaml), so both see the same building points.
"$lineloc" replay "$work/moved" --from frames --model "$src/config/classifier/camvid.yaml" \
  --out "$work/frames.tum" >"$work/replay_frames.log" 2>&1 ||
  { cat "$work/replay_frames.log"; echo "record_replay: replay --from frames failed"; exit 1; }
python3 - "$work" <<'PY'
import math, os, sys
work = sys.argv[1]
rec = os.path.join(work, "moved")

def tum(path):
    rows = []
    for line in open(path):
        if line.strip() and not line.startswith("#"):
            t, x, y, _z, _qx, _qy, qz, qw = map(float, line.split())
            rows.append((t, x, y, 2 * math.atan2(qz, qw)))
    return rows

def table(path, n):
    return [line.split()[:n] for line in open(path) if line.strip() and not line.startswith("#")]

failures = []
daemon = tum(os.path.join(work, "daemon.tum"))
scans = table(os.path.join(rec, "scans.txt"), 2)
frames = table(os.path.join(rec, "frames.txt"), 6)
odom = tum(os.path.join(rec, "odometry.tum"))
if not daemon:
    failures.append("the daemon published no scan pose")
if len(scans) != len(daemon):
    failures.append(f"scans.txt has {len(scans)} scans, the daemon published {len(daemon)} scan poses")
for t, path in scans:
    if os.path.isabs(path):
        failures.append(f"scans.txt names an absolute path: {path}")
if len(frames) != 6 * len(scans):
    failures.append(f"frames.txt has {len(frames)} frames for {len(scans)} scans (6 views each)")
t0, t1 = odom[0][0], odom[-1][0]
for f in frames:
    if not t0 - 60 <= float(f[0]) <= t1 + 1:
        failures.append(f"frame time {f[0]} is outside the odometry's {t0:.3f}..{t1:.3f}: not the session clock")
        break
for name in ("scans", "frames"):
    est = tum(os.path.join(work, name + ".tum"))
    if len(est) != len(daemon):
        failures.append(f"replay --from {name}: {len(est)} estimates for {len(daemon)} daemon scan poses")
        continue
    for i, (a, b) in enumerate(zip(daemon, est)):
        d = math.hypot(a[1] - b[1], a[2] - b[2])
        dyaw = abs(math.degrees(math.remainder(a[3] - b[3], 2 * math.pi)))
        print(f"record_replay: scan {i}: replay --from {name} {d:.3f} m, {dyaw:.2f} deg from the daemon's pose")
        if abs(a[0] - b[0]) > 1e-3:
            failures.append(f"replay --from {name} scan {i}: time {b[0]} vs the daemon's {a[0]}")
        if d > 0.3 or dyaw > 3:
            failures.append(f"replay --from {name} scan {i}: {d:.3f} m / {dyaw:.2f} deg from the daemon's pose")
for f in failures:
    print("record_replay: FAILED:", f)
print("record_replay:", "ok" if not failures else "FAILED")
sys.exit(1 if failures else 0)
PY
