#!/usr/bin/env bash
# `lineloc sim --frames` end to end on the shipped campus map: a 2-scan session gets 12 raw RGB8 frames
# (frames.txt, camera.yaml, labels) that load as a session (lineloc replay) and decode through the camera
# path (lineloc camera --source replay:); bad camera descriptions are clear errors (exit 2).
# Usage: sim_frames.sh LINELOC_BINARY REPO_ROOT
set -u
LINELOC="$1"
ROOT="$2"
MAP="$ROOT/config/maps/campus.yaml"
CAMERA="$ROOT/config/cameras/xb3_sim.yaml"
[ -f "$MAP" ] && [ -f "$CAMERA" ] || { echo "skip: $MAP or $CAMERA missing"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

S="$TMP/session"
"$LINELOC" sim --map "$MAP" --scans 2 --rays 2000 --seed 3 --frames --labels --out "$S" >"$TMP/out" 2>"$TMP/err" ||
  fail "sim --frames: exit $? ($(cat "$TMP/err"))"
[ "$(ls "$S/frames" | grep -c '\.ppm$')" -eq 12 ] || fail "frames/ does not hold 12 frames: $(ls "$S/frames" | head)"
[ "$(grep -vc '^#' "$S/frames.txt")" -eq 12 ] || fail "frames.txt does not list 12 frames"
[ "$(ls "$S/labels" | grep -c '\.png$')" -eq 12 ] || fail "labels/ does not hold 12 label images"
[ -s "$S/camera.yaml" ] || fail "no camera.yaml"
[ -s "$S/scans/0001.ply" ] || fail "the point-cloud scans are gone"
head -c 20 "$S/frames/0000_0.ppm" | head -n 3 | tr '\n' ' ' | grep -q '^P6 1280 960 255 ' || fail "frame header is not P6 1280x960"
[ "$(stat -c %s "$S/frames/0000_0.ppm")" -eq $((1280 * 960 * 3 + 16)) ] || fail "frame size is not 1280*960*3 + the 16-byte header"
grep -q 'frames: 12 raw RGB8 frames' "$TMP/out" || fail "summary does not report the frames: $(cat "$TMP/out")"
grep -q 'rendering 6 raw frames per scan' "$TMP/err" || fail "no progress on stderr: $(cat "$TMP/err")"

"$LINELOC" replay "$S" --out "$TMP/est.tum" >"$TMP/replay.out" 2>"$TMP/replay.err" ||
  fail "replay of the session with frames: exit $? ($(cat "$TMP/replay.err"))"
"$LINELOC" camera --source "replay:$S" -n 12 --coding RGB8 >"$TMP/cam.jsonl" 2>"$TMP/cam.err" ||
  fail "camera replay of the frames: exit $? ($(cat "$TMP/cam.err"))"
python3 - "$TMP/cam.jsonl" <<'PY' || fail "camera replay output"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert lines[-1]["frames"] == 12, lines[-1]
assert all(f["bytes"] == 1280 * 960 * 3 for f in lines[:-1])
PY

expect_bad() {  # PATTERN ARGS...: exit 2 and stderr containing PATTERN
  local pattern="$1"
  shift
  "$LINELOC" "$@" >/dev/null 2>"$TMP/bad.err"
  local rc=$?
  [ "$rc" -eq 2 ] || { fail "lineloc $*: exit $rc, expected 2 ($(cat "$TMP/bad.err"))"; return; }
  grep -qF -- "$pattern" "$TMP/bad.err" || fail "lineloc $*: stderr lacks '$pattern': $(cat "$TMP/bad.err")"
}
expect_bad "$TMP/none.yaml" sim --map "$MAP" --scans 1 --frames --camera "$TMP/none.yaml" --out "$TMP/x"
# A calibration-only description: the extrinsics that place the views are missing.
sed '/^T_head_camera:/,$d' "$CAMERA" >"$TMP/calib_only.yaml"
expect_bad "T_head_camera" sim --map "$MAP" --scans 1 --frames --camera "$TMP/calib_only.yaml" --out "$TMP/x"
expect_bad "need --frames" sim --map "$MAP" --scans 1 --labels --out "$TMP/x"
[ -e "$TMP/x" ] && fail "a failed run left $TMP/x behind"
"$LINELOC" sim --help | grep -q -- '--frames' || fail "--help does not describe --frames"

[ "$failures" -eq 0 ] && echo "sim_frames: all passed"
exit $((failures > 0))
