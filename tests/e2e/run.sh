#!/usr/bin/env bash
# Issue 6, end-to-end: the browser UI in headless Debian chromium (playwright-core, no downloaded browser)
# against the real `lineloc ui`: tracing over a background image, OSM import, server-refused edits, the live
# view on a simulated linelocd, and the Monaco frame times (build/e2e/frame_times.json). Writes the README's
# screenshots docs/ui_editor.png and docs/ui_live.png. Exit 77 (skip) without chromium or node.
# Usage: run.sh LINELOCD LINELOC SOURCE_DIR [TEST_FILE...]   (env: CHROMIUM, LINELOC_SHARED, KEEP=1)
set -euo pipefail
linelocd="$(realpath "$1")" lineloc="$(realpath "$2")" src="$(realpath "$3")"
shift 3
chromium="${CHROMIUM:-/usr/bin/chromium}"
[ -x "$chromium" ] || { echo "e2e: $chromium is missing (apt-get install chromium)"; exit 77; }
command -v node >/dev/null && command -v npm >/dev/null || { echo "e2e: node and npm are needed"; exit 77; }
e2e="$src/tests/e2e"
if [ ! -d "$e2e/node_modules" ]; then
  # playwright-core downloads no browser; the pinned version comes from package-lock.json.
  (cd "$e2e" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
fi
# The pages under test are SOURCE_DIR's ui/ (a built lineloc would serve the tree it was configured from).
export LINELOC_UI_DIR="$src/ui"
work="$(mktemp -d /tmp/lineloc-e2e.XXXXXX)"
pid=""
cleanup() {
  [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null || true
  [ "${KEEP:-0}" = 1 ] && echo "e2e: kept $work" || rm -rf "$work"
}
trap cleanup EXIT
cp "$src/config/maps/campus.yaml" "$work/campus.yaml"
port="$(node -e 'const s=require("net").createServer().listen(0,"127.0.0.1",()=>{console.log(s.address().port);s.close()})')"
"$lineloc" ui --map "$work/campus.yaml" --bind 127.0.0.1 --port "$port" >"$work/ui.log" 2>&1 &
pid=$!
url=""
for _ in $(seq 1 100); do
  url="$(sed -n 's|^lineloc ui: \(http://[^ ]*\).*|\1|p' "$work/ui.log" | head -1)"
  [ -n "$url" ] && break
  kill -0 "$pid" 2>/dev/null || { cat "$work/ui.log"; echo "e2e: lineloc ui died"; exit 1; }
  sleep 0.1
done
[ -n "$url" ] || { cat "$work/ui.log"; echo "e2e: lineloc ui printed no address"; exit 1; }
echo "e2e: lineloc ui at $url (map $work/campus.yaml)"
mkdir -p "$(dirname "$lineloc")/e2e"
tests=("$@")
[ ${#tests[@]} -gt 0 ] || tests=("$e2e"/*.test.mjs)
# One test file at a time: they share the server and its map file, and the machine's two cores.
LINELOC_UI_URL="$url" LINELOC_UI_MAP="$work/campus.yaml" LINELOC_BUILD_DIR="$(dirname "$lineloc")" \
  LINELOCD="$linelocd" LINELOC="$lineloc" CHROMIUM="$chromium" \
  node --test --test-concurrency=1 "${tests[@]}"
