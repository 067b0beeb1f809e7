#!/usr/bin/env bash
# Issue 6, the `lineloc ui` server against the real binaries: the map API round trip and .prev, every bad
# input of acceptance 4 refused with the map file's bytes unchanged, imports (a GeoJSON written here, and the
# campus OSM file of the shared data when present), and /api/live without and with a running linelocd.
# Usage: ui_api.sh LINELOCD LINELOC SOURCE_DIR   (KEEP=1 keeps the work folder)
set -euo pipefail
linelocd="$1" lineloc="$2" src="$3"
command -v python3 >/dev/null || { echo "ui_api: python3 is needed"; exit 77; }
work="$(mktemp -d /tmp/lineloc-ui-api.XXXXXX)"
cleanup() { [ "${KEEP:-0}" = 1 ] && echo "ui_api: kept $work" || rm -rf "$work"; }
trap cleanup EXIT
shared="${LINELOC_SHARED:-$src/../shared}"
python3 "$src/tests/integration/ui_api.py" --linelocd "$linelocd" --lineloc "$lineloc" --src "$src" \
  --shared "$shared" --work "$work"
