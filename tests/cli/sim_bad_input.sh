#!/usr/bin/env bash
# `lineloc sim` refuses bad input with exit code 2 and a message naming the problem, and writes nothing.
set -u
LINELOC="$1"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0

# A 3x3 grid of 30 x 20 m blocks with 15 m streets.
{
  echo "lineloc_map: 1"
  echo "polygons:"
  for iy in 0 1 2; do
    for ix in 0 1 2; do
      x0=$((15 + ix * 45)); y0=$((15 + iy * 35)); x1=$((x0 + 30)); y1=$((y0 + 20))
      echo "  - {points: [[$x0, $y0], [$x1, $y0], [$x1, $y1], [$x0, $y1]], id: \"block/$ix,$iy\"}"
    done
  done
} >"$TMP/blocks.yaml"

# expect_bad DESCRIPTION EXPECTED_MESSAGE_PART ARGS...
expect_bad() {
  local what="$1" part="$2"
  shift 2
  local err rc
  err="$("$LINELOC" sim "$@" 2>&1 >/dev/null)"
  rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL: $what: exit code $rc, expected 2 ($err)"
    failures=$((failures + 1))
  elif [[ "$err" != *"$part"* ]]; then
    echo "FAIL: $what: message '$err' does not mention '$part'"
    failures=$((failures + 1))
  fi
}

expect_bad "missing map" "nowhere.yaml" --map "$TMP/nowhere.yaml" --out "$TMP/s1"
printf 'lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 1]]}\n' >"$TMP/broken.yaml"
expect_bad "broken map" "broken.yaml" --map "$TMP/broken.yaml" --out "$TMP/s2"
expect_bad "trees neither on nor off" "--trees" --map "$TMP/blocks.yaml" --out "$TMP/s3" --trees maybe
expect_bad "kidnap before the first scan" "--kidnap" --map "$TMP/blocks.yaml" --out "$TMP/s4" --kidnap 0
expect_bad "kidnap after the last scan" "--kidnap" --map "$TMP/blocks.yaml" --out "$TMP/s5" --scans 5 --kidnap 5
mkdir -p "$TMP/full" && touch "$TMP/full/something"
expect_bad "non-empty output folder" "--force" --map "$TMP/blocks.yaml" --out "$TMP/full"
printf 'lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [50, 0], [50, 50], [0, 50]]}\n' >"$TMP/solid.yaml"
expect_bad "map without streets" "clearance" --map "$TMP/solid.yaml" --out "$TMP/s6"

for s in s1 s2 s3 s4 s5 s6; do
  if [ -e "$TMP/$s" ]; then
    echo "FAIL: $s was created by a refused run"
    failures=$((failures + 1))
  fi
done
if [ "$(ls -A "$TMP/full")" != "something" ]; then
  echo "FAIL: the non-empty folder was touched"
  failures=$((failures + 1))
fi
leftovers="$(find "$TMP" -maxdepth 1 -name '.*tmp*' | wc -l)"
if [ "$leftovers" -ne 0 ]; then
  echo "FAIL: temporary folders left behind"
  failures=$((failures + 1))
fi

[ "$failures" -eq 0 ] && echo "sim_bad_input: all passed"
exit $((failures > 0))
