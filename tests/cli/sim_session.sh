#!/usr/bin/env bash
# `lineloc sim` end to end: writes a complete session v1, the same seed gives byte-identical folders, a
# different seed a different one, and --force replaces an existing session.
set -u
LINELOC="$1"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

{
  echo "lineloc_map: 1"
  echo "segments: [[0, 0, 150, 0], [150, 0, 150, 120], [150, 120, 0, 120], [0, 120, 0, 0]]"
  echo "polygons:"
  for iy in 0 1 2; do
    for ix in 0 1 2; do
      x0=$((15 + ix * 45)); y0=$((15 + iy * 35)); x1=$((x0 + 30)); y1=$((y0 + 20))
      echo "  - {points: [[$x0, $y0], [$x1, $y0], [$x1, $y1], [$x0, $y1]], id: \"block/$ix,$iy\"}"
    done
  done
} >"$TMP/blocks.yaml"

ARGS=(--map "$TMP/blocks.yaml" --scans 5 --rays 2000 --seed 11)
"$LINELOC" sim "${ARGS[@]}" --out "$TMP/a" >"$TMP/a.out" 2>"$TMP/a.err" || fail "first run: exit $? ($(cat "$TMP/a.err"))"
for f in session.yaml map.yaml world.yaml trees.txt truth.yaml odometry.tum groundtruth.tum scans.txt \
  scans/0000.ply scans/0004.ply; do
  [ -s "$TMP/a/$f" ] || fail "missing or empty $f"
done
[ "$(grep -vc '^#' "$TMP/a/scans.txt")" -eq 5 ] || fail "scans.txt does not list 5 scans"
grep -q '^map: map.yaml' "$TMP/a/session.yaml" || fail "session.yaml does not point at map.yaml"
grep -q 'initial_pose' "$TMP/a/session.yaml" || fail "session.yaml has no initial_pose"
grep -q 'scans: 5' "$TMP/a.out" || fail "summary does not report the scans: $(cat "$TMP/a.out")"
grep -q 'points per scan' "$TMP/a.out" || fail "summary does not report points per scan"
head -c 200 "$TMP/a/scans/0000.ply" | grep -q 'format binary_little_endian 1.0' || fail "PLY is not binary"

"$LINELOC" sim "${ARGS[@]}" --out "$TMP/b" >/dev/null 2>&1 || fail "second run failed"
diff -r "$TMP/a" "$TMP/b" >/dev/null || fail "same seed gave different sessions"

"$LINELOC" sim --map "$TMP/blocks.yaml" --scans 5 --rays 2000 --seed 12 --out "$TMP/c" >/dev/null 2>&1 ||
  fail "seed 12 failed"
cmp -s "$TMP/a/odometry.tum" "$TMP/c/odometry.tum" && fail "different seeds gave the same odometry"

"$LINELOC" sim "${ARGS[@]}" --global --no-classifier --out "$TMP/c" >/dev/null 2>&1 && fail "overwrote without --force"
"$LINELOC" sim "${ARGS[@]}" --global --no-classifier --force --out "$TMP/c" >/dev/null 2>&1 || fail "--force failed"
grep -q 'initial_pose' "$TMP/c/session.yaml" && fail "--global still wrote initial_pose"
head -c 300 "$TMP/c/scans/0000.ply" | grep -q 'property float building' && fail "--no-classifier wrote the field"
cmp -s "$TMP/a/groundtruth.tum" "$TMP/c/groundtruth.tum" || fail "--global changed the route"

"$LINELOC" sim "${ARGS[@]}" --kidnap 2 --out "$TMP/k" >"$TMP/k.out" 2>&1 || fail "kidnap run failed"
grep -q 'kidnapped before scan 2' "$TMP/k.out" || fail "summary does not report the kidnapping"
grep -q 'kidnap:' "$TMP/k/truth.yaml" || fail "truth.yaml does not record the kidnapping"

"$LINELOC" sim --help | grep -q -- '--kidnap' || fail "--help does not describe --kidnap"

[ "$failures" -eq 0 ] && echo "sim_session: all passed"
exit $((failures > 0))
