#!/usr/bin/env bash
# `lineloc train-classifier`, `classify` and `eval-classifier` on bad input: exit code 2 and a
# "lineloc: FILE: reason" message, no output file left behind. Usage: classifier_bad_input.sh LINELOC REPO_ROOT
set -u
lineloc=$1
repo=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect_fail CODE PATTERN OUTFILE -- ARGS...: runs lineloc ARGS, checks exit code, stderr and no OUTFILE.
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

# A tiny labelled set written with the binary's own PNG encoder is not available, so use PPM/PGM text
# formats that OpenCV reads: 32x32 image, labels 32x32 and a 16x32 mismatched one.
mkdir -p "$work/img" "$work/ann" "$work/ann_small" "$work/ann_rgb" "$work/empty"
{ printf 'P3\n32 32\n255\n'; for ((i = 0; i < 1024; i++)); do printf '%d %d %d\n' $((i % 255)) 80 120; done; } >"$work/img/a.ppm"
{ printf 'P2\n32 32\n255\n'; for ((i = 0; i < 1024; i++)); do printf '%d\n' $((i % 2)); done; } >"$work/ann/a.ppm"
{ printf 'P2\n16 32\n255\n'; for ((i = 0; i < 512; i++)); do printf '1\n'; done; } >"$work/ann_small/a.ppm"
cp "$work/img/a.ppm" "$work/ann_rgb/a.ppm"
printf 'not an image' >"$work/broken.png"
printf '%%YAML:1.0\n---\nlineloc_building_classifier: 9\n' >"$work/v9.yaml"
printf 'lineloc_building_classifier: 1\n' >"$work/headerless.yaml"
head -c 2000 "$repo/config/classifier/camvid.yaml" >"$work/truncated.yaml"

model=$work/model.yaml
expect_fail 2 "$work/nope: no such directory" "$model" -- \
  train-classifier --images "$work/nope" --labels "$work/ann" --building-class 1 --out "$model"
expect_fail 2 "$work/empty: no images" "$model" -- \
  train-classifier --images "$work/empty" --labels "$work/ann" --building-class 1 --out "$model"
expect_fail 2 "$work/img/a.ppm: no label image $work/empty/a.ppm" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/empty" --building-class 1 --out "$model"
expect_fail 2 "$work/img/a.ppm (32x32) and $work/ann_small/a.ppm (16x32) differ in size" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/ann_small" --building-class 1 --out "$model"
expect_fail 2 "$work/ann_rgb/a.ppm: a label image must be 8-bit single-channel" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/ann_rgb" --building-class 1 --out "$model"
expect_fail 2 "unknown feature set 'fancy'" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/ann" --building-class 1 --features fancy --out "$model"
expect_fail 2 "too few windows" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/ann" --building-class 1 --out "$model"
expect_fail 2 "--building-class is required" "$model" -- \
  train-classifier --images "$work/img" --labels "$work/ann" --out "$model"

mask=$work/mask.png
expect_fail 2 "$work/missing.yaml: cannot open" "$mask" -- classify "$work/img/a.ppm" --model "$work/missing.yaml" --out "$mask"
expect_fail 2 "$work/v9.yaml: unsupported model version 9" "$mask" -- classify "$work/img/a.ppm" --model "$work/v9.yaml" --out "$mask"
expect_fail 2 "$work/headerless.yaml: not a model file" "$mask" -- \
  classify "$work/img/a.ppm" --model "$work/headerless.yaml" --out "$mask"
expect_fail 2 "$work/truncated.yaml:" "$mask" -- classify "$work/img/a.ppm" --model "$work/truncated.yaml" --out "$mask"
expect_fail 2 "$work/broken.png: not an image OpenCV can decode" "$mask" -- \
  classify "$work/broken.png" --model "$repo/config/classifier/camvid.yaml" --out "$mask"
expect_fail 2 "$work/nothing.png: no such file" "$mask" -- \
  classify "$work/nothing.png" --model "$repo/config/classifier/camvid.yaml" --out "$mask"
expect_fail 1 "$work/no/dir/mask.png" "$work/no/dir/mask.png" -- \
  classify "$work/img/a.ppm" --model "$repo/config/classifier/camvid.yaml" --out "$work/no/dir/mask.png"

expect_fail 2 "$work/v9.yaml: unsupported model version 9" "" -- \
  eval-classifier --images "$work/img" --labels "$work/ann" --model "$work/v9.yaml"
expect_fail 2 "differ in size" "" -- \
  eval-classifier --images "$work/img" --labels "$work/ann_small" --model "$repo/config/classifier/camvid.yaml"

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all bad-input checks passed"
