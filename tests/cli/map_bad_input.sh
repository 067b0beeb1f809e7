#!/usr/bin/env bash
# `lineloc map` on bad input: exit code 2, a "lineloc: FILE..." message naming the problem, and no --out
# file left behind. Usage: map_bad_input.sh LINELOC_BINARY REPO_ROOT
set -u
lineloc=$1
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
  if ls -A "$work" | grep -q '^\.'; then  # save_map/save_png temporaries are hidden files
    echo "FAIL: lineloc $* left a temporary file"; failures=$((failures + 1)); return
  fi
  echo "ok: lineloc $*"
}

printf 'this is not OSM\n' >"$work/not_osm.osm"
printf '<?xml version="1.0"?>\n<osm version="0.6">\n  <node id="1" lat="1" lon="2"\n' >"$work/truncated.osm"
printf '\0\0\0\x0d\x0a\x09OSMHeader junk junk junk' >"$work/broken.osm.pbf"
printf '{"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1], [0, 0]]]}}]}' >"$work/bad.geojson"
printf '{"type": "Feature", "geometry": nul' >"$work/malformed.geojson"
printf 'plain text' >"$work/mystery.dat"
printf 'lineloc_map: 1\nsegments: [[0, 0, 1, 1]\n' >"$work/malformed.yaml"
printf 'lineloc_map: 7\n' >"$work/version.yaml"
printf 'lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, .nan], [1, 1]]}\n' >"$work/nan.yaml"
printf 'lineloc_map: 1\npolygons:\n  - {points: [[0, 0], [1, 0]]}\n' >"$work/short.yaml"
printf 'lineloc_map: 1\nsegments: [[0, 0, 1, 1]]\n' >"$work/good.yaml"

out=$work/out.yaml
expect_fail 2 "not_osm.osm: cannot read OSM XML" "$out" -- map import "$work/not_osm.osm" --out "$out"
expect_fail 2 "truncated.osm: cannot read OSM XML" "$out" -- map import "$work/truncated.osm" --out "$out"
expect_fail 2 "broken.osm.pbf: cannot read OSM PBF" "$out" -- map import "$work/broken.osm.pbf" --out "$out"
expect_fail 2 'bad.geojson: features[0].geometry.coordinates[0][2]: expected [lon, lat]' "$out" -- \
  map import "$work/bad.geojson" --out "$out"
expect_fail 2 "malformed.geojson:1:" "$out" -- map import "$work/malformed.geojson" --out "$out"
expect_fail 2 "mystery.dat: cannot tell the format" "$out" -- map import "$work/mystery.dat" --out "$out"
expect_fail 2 "missing.osm: no such file" "$out" -- map import "$work/missing.osm" --out "$out"
expect_fail 2 "--origin '1,2,3': expected LAT,LON" "$out" -- map import "$work/not_osm.osm" --out "$out" --origin 1,2,3
expect_fail 2 "--bbox: bbox west must be less than east" "$out" -- \
  map import "$work/not_osm.osm" --out "$out" --bbox=-12.1,-77,-12,-77.1
# yaml-cpp notices the unclosed flow sequence at the end of the file, line 3.
expect_fail 2 "malformed.yaml:3: malformed YAML: end of sequence flow not found" "" -- map info "$work/malformed.yaml"
expect_fail 2 "version.yaml:1: lineloc_map: unsupported version 7" "" -- map info "$work/version.yaml"
expect_fail 2 "nan.yaml:3: polygons[0].points[1]: '.nan' is not a finite number" "" -- map info "$work/nan.yaml"
png=$work/out.png
expect_fail 2 "short.yaml:3: polygons[0].points: 2 distinct points (a ring needs at least 3)" "$png" -- \
  map render "$work/short.yaml" --out "$png"
expect_fail 2 "--size must be between" "$png" -- map render "$work/good.yaml" --out "$png" --size 5
expect_fail 1 "out.png" "$work/no/such/dir/out.png" -- map render "$work/good.yaml" --out "$work/no/such/dir/out.png"

# An existing output is replaced only on success: a failed import leaves it untouched.
printf 'keep me\n' >"$out"
"$lineloc" map import "$work/not_osm.osm" --out "$out" >/dev/null 2>&1
if [[ $(cat "$out") != "keep me" ]]; then echo "FAIL: failed import clobbered an existing --out"; failures=$((failures + 1)); fi

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all bad-input checks passed"
