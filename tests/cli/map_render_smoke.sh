#!/usr/bin/env bash
# `lineloc map info` and `map render` on the shipped campus map, and an import of the real campus OSM file
# when the shared data is there. Usage: map_render_smoke.sh LINELOC_BINARY REPO_ROOT
set -eu
lineloc=$1
repo=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

map=$repo/config/maps/campus.yaml
"$lineloc" map info "$map" | tee "$work/info.txt"
grep -q "polygons: " "$work/info.txt"
grep -q "origin: lat -12.0" "$work/info.txt"

"$lineloc" map render "$map" --out "$work/campus.png" --size 800
[[ -s $work/campus.png ]] || { echo "FAIL: no PNG written"; exit 1; }
# PNG signature: 89 50 4E 47.
[[ $(head -c 4 "$work/campus.png" | od -An -tx1 | tr -d ' \n') == 89504e47 ]] || { echo "FAIL: not a PNG"; exit 1; }

campus_osm=$repo/../shared/data/osm/unmsm_campus_lima.osm
if [[ -f $campus_osm ]]; then
  "$lineloc" map import "$campus_osm" --out "$work/campus.yaml" | tee "$work/import.txt"
  grep -q "ODbL 1.0" "$work/import.txt"
  "$lineloc" map info "$work/campus.yaml" >/dev/null
else
  echo "shared data absent ($campus_osm): import step not run"
fi
echo "map render smoke test passed"
