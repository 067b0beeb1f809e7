#!/usr/bin/env bash
# `lineloc disparity` and `lineloc stereo-eval` on bad input: exit code 2, a message naming the file and the
# problem, and no --out file left behind; then one good run on a synthetic pair (PFM + PNG written).
# Usage: disparity_bad_input.sh LINELOC_BINARY REPO_ROOT
set -u
lineloc=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect_fail CODE PATTERN OUTFILE -- ARGS...
expect_fail() {
  local code=$1 pattern=$2 out=$3
  shift 4
  "$lineloc" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL: lineloc $* exited $rc, expected $code"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$pattern" "$work/stderr"; then
    echo "FAIL: lineloc $*: stderr lacks '$pattern':"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if [[ -n $out && -e $out ]]; then
    echo "FAIL: lineloc $* left $out behind"; failures=$((failures + 1)); return
  fi
  echo "ok: lineloc $*"
}

# Synthetic images as binary PGM (no image tools needed): a 200x100 noise pair and a 201x100 one.
make_pgm() {  # make_pgm FILE WIDTH HEIGHT SEED
  { printf 'P5\n%d %d\n255\n' "$2" "$3"; head -c $(($2 * $3)) </dev/urandom; } >"$1"
}
make_pgm "$work/left.pgm" 200 100
make_pgm "$work/right.pgm" 200 100
make_pgm "$work/wide.pgm" 201 100
printf 'not an image' >"$work/garbage.png"
cat >"$work/swapped.yaml" <<'YAML'
%YAML:1.0
---
image_size: [200, 100]
K1: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [150, 0, 100, 0, 150, 50, 0, 0, 1]}
D1: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [0, 0, 0, 0, 0]}
K2: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [150, 0, 100, 0, 150, 50, 0, 0, 1]}
D2: !!opencv-matrix {rows: 1, cols: 5, dt: d, data: [0, 0, 0, 0, 0]}
R: !!opencv-matrix {rows: 3, cols: 3, dt: d, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}
T: !!opencv-matrix {rows: 3, cols: 1, dt: d, data: [0.24, 0, 0]}
pair: wide
bayer: GBRG
YAML
sed -e 's/image_size: \[200, 100\]/image_size: [640, 480]/' -e 's/data: \[0.24, 0, 0\]/data: [-0.24, 0, 0]/' \
  "$work/swapped.yaml" >"$work/vga.yaml"
sed -e '/^K2:/d' "$work/vga.yaml" >"$work/nok2.yaml"
printf 'stereo:\n  disparity: {blok_size: 5}\n' >"$work/typo.yaml"

out=$work/d.pfm
expect_fail 2 "missing.png: no such file" "$out" -- disparity "$work/missing.png" "$work/right.pgm" --out "$out"
expect_fail 2 "garbage.png: cannot decode" "$out" -- disparity "$work/left.pgm" "$work/garbage.png" --out "$out"
expect_fail 2 "left.pgm is 200x100 but $work/wide.pgm is 201x100" "$out" -- \
  disparity "$work/left.pgm" "$work/wide.pgm" --out "$out"
expect_fail 2 "swapped.yaml: stereo rectifier: T =" "$out" -- \
  disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --calib "$work/swapped.yaml"
expect_fail 2 "calibrated for 640x480" "$out" -- \
  disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --calib "$work/vga.yaml"
expect_fail 2 "K2" "$out" -- disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --calib "$work/nok2.yaml"
expect_fail 2 "no_calib.yaml" "$out" -- \
  disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --calib "$work/no_calib.yaml"
expect_fail 2 "typo.yaml:2: stereo.disparity.blok_size: unknown key" "$out" -- \
  disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --options "$work/typo.yaml"
expect_fail 1 "no/such/dir/d.pfm" "" -- disparity "$work/left.pgm" "$work/right.pgm" --out "$work/no/such/dir/d.pfm"
expect_fail 2 "missing_gt.png: no such file" "" -- \
  stereo-eval --left "$work/left.pgm" --right "$work/right.pgm" --gt "$work/missing_gt.png"
expect_fail 2 "is 200x100 but" "" -- stereo-eval --left "$work/left.pgm" --right "$work/wide.pgm" --gt "$work/left.pgm"

# A good run: PFM and PNG appear, the summary names the density.
if "$lineloc" disparity "$work/left.pgm" "$work/right.pgm" --out "$out" --png "$work/d.png" --filled \
  >"$work/stdout" 2>"$work/stderr" && [[ -s $out && -s $work/d.png ]] && grep -q "density" "$work/stdout" &&
  head -c 2 "$out" | grep -q Pf; then
  echo "ok: good run"
else
  echo "FAIL: good run"; cat "$work/stderr"; failures=$((failures + 1))
fi
if ls -A "$work" | grep -q '^\.'; then echo "FAIL: a temporary file was left behind"; failures=$((failures + 1)); fi

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all disparity bad-input checks passed"
