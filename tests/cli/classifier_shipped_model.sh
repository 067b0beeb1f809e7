#!/usr/bin/env bash
# The shipped CamVid model classifies an image: the mask has the image's size, the overlay
# is written, and eval-classifier prints its figures. Needs ../shared/data/camvid (skips with 77 otherwise).
# Usage: classifier_shipped_model.sh LINELOC REPO_ROOT
set -u
lineloc=$1
repo=$2
camvid=$repo/../shared/data/camvid
if [[ ! -d $camvid/dev ]]; then echo "skip: $camvid absent"; exit 77; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
image=$(ls "$camvid/dev"/*.png | head -1)
"$lineloc" classify "$image" --model "$repo/config/classifier/camvid.yaml" --out "$work/mask.png" \
  --overlay "$work/overlay.png" || { echo "FAIL: classify exited $?"; exit 1; }
[[ -s $work/overlay.png ]] || { echo "FAIL: no overlay"; exit 1; }
# A PNG's IHDR holds width and height as big-endian 32-bit words at bytes 16..23.
size=$(od -An -tu1 -j16 -N8 "$work/mask.png" | tr -s ' ' | sed 's/^ //')
[[ $size == "0 0 1 224 0 0 1 104" ]] || { echo "FAIL: mask is not 480x360 (IHDR $size)"; exit 1; }
mkdir -p "$work/img" "$work/ann"
cp "$image" "$work/img/"
cp "$camvid/devannot/$(basename "$image")" "$work/ann/"
"$lineloc" eval-classifier --images "$work/img" --labels "$work/ann" --model "$repo/config/classifier/camvid.yaml" \
  --json >"$work/eval.json" || { echo "FAIL: eval-classifier exited $?"; exit 1; }
grep -q '"balanced_accuracy":' "$work/eval.json" || { echo "FAIL: no balanced_accuracy in $(cat "$work/eval.json")"; exit 1; }
echo "shipped model classified $image"
