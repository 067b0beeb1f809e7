#!/usr/bin/env bash
# `lineloc calibrate` on OpenCV's 13 sample chessboard pairs (../shared/data/stereo; Debian's opencv-doc has
# them too): exit 0, RMS <= 0.5 px (issue 3, acceptance 3), a readable calib.yaml with rms, 13 pictures.
# Skips (77) when the shared data is absent. Usage: calibrate_opencv_pairs.sh LINELOC_BINARY REPO_ROOT
set -u
lineloc=$1
root=$2
data=$root/../shared/data/stereo
if [[ ! -e $data/left01.jpg ]]; then echo "skip: $data is absent"; exit 77; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if ! "$lineloc" calibrate --left "$data/left*.jpg" --right "$data/right*.jpg" --board 9x6 --square 0.025 \
  --out "$work/calib.yaml" --show-corners "$work/corners" >"$work/stdout" 2>"$work/stderr"; then
  echo "FAIL: lineloc calibrate failed"; cat "$work/stderr"; exit 1
fi
cat "$work/stdout"
grep -q "pairs: 13, matched by the number in the file name" "$work/stdout" || { echo "FAIL: pairing"; exit 1; }
rms=$(sed -n 's/^RMS reprojection error: \([0-9.]*\) px.*/\1/p' "$work/stdout")
if [[ -z $rms ]] || ! awk -v r="$rms" 'BEGIN { exit !(r <= 0.5) }'; then echo "FAIL: RMS '$rms' above 0.5 px"; exit 1; fi
grep -q '^rms: ' "$work/calib.yaml" || { echo "FAIL: calib.yaml has no rms"; exit 1; }
grep -q '^pair: wide' "$work/calib.yaml" || { echo "FAIL: calib.yaml has no pair"; exit 1; }
n=$(ls "$work/corners" | wc -l)
[[ $n -eq 13 ]] || { echo "FAIL: $n corner pictures, expected 13"; exit 1; }
echo "ok: RMS $rms px"
