#!/usr/bin/env bash
# `lineloc export-views`: a rendered 1-scan session with labels becomes six rectified 640x480 training
# pairs that `lineloc train-classifier` reads; the exported labels are the rendered ones moved by the
# rectification (class counts stay close); bad input is a clear error (exit 2) that writes nothing.
# Usage: export_views.sh LINELOC_BINARY REPO_ROOT
set -u
LINELOC="$1"
ROOT="$2"
MAP="$ROOT/config/maps/campus.yaml"
[ -f "$MAP" ] || { echo "skip: $MAP missing"; exit 77; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

S="$TMP/s3"
"$LINELOC" sim --map "$MAP" --scans 1 --rays 2000 --seed 3 --frames --labels --out "$S" >/dev/null 2>"$TMP/err" ||
  fail "sim --frames --labels: exit $? ($(cat "$TMP/err"))"
"$LINELOC" export-views "$S" --out "$TMP/views" >"$TMP/out" 2>"$TMP/err" ||
  fail "export-views: exit $? ($(cat "$TMP/err"))"
grep -q 'wrote 6 rectified left views (640x480)' "$TMP/out" || fail "summary: $(cat "$TMP/out")"
[ "$(ls "$TMP/views/images" | grep -c '^s3_0000_[0-5]\.png$')" -eq 6 ] || fail "images/: $(ls "$TMP/views/images")"
[ "$(ls "$TMP/views/labels" | grep -c '^s3_0000_[0-5]\.png$')" -eq 6 ] || fail "labels/: $(ls "$TMP/views/labels")"
python3 - "$S/labels" "$TMP/views" <<'PY' || fail "exported pairs"
import sys, zlib, struct
def png(path):  # 8-bit grey or RGB, non-interlaced: (width, height, channels, rows)
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat = 8, b""
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    ch = {0: 1, 2: 3}[colour]
    raw, stride, rows, prev = zlib.decompress(idat), w * ch, [], bytearray(w * ch)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], prev[i - ch] if i >= ch else 0
            p = a + b - c
            pr = a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else (b if abs(p - b) <= abs(p - c) else c)
            line[i] = (line[i] + [0, a, b, (a + b) // 2, pr][f]) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows
src, out = sys.argv[1], sys.argv[2]
w, h, ch, img = png(out + "/images/s3_0000_0.png")
assert (w, h, ch) == (640, 480, 3), (w, h, ch)
w, h, ch, lab = png(out + "/labels/s3_0000_0.png")
assert (w, h, ch) == (640, 480, 1), (w, h, ch)
w0, h0, ch0, full = png(src + "/0000_0.png")
assert (w0, h0, ch0) == (1280, 960, 1)
def shares(rows):
    n, counts = 0, {}
    for r in rows:
        for v in r:
            counts[v] = counts.get(v, 0) + 1
            n += 1
    return {k: v / n for k, v in counts.items()}
a, b = shares(full), shares(lab)
assert set(b) <= set(a) | {11}, (a, b)
for k in a:  # the rectification crops and resamples a little, it does not move classes around
    assert abs(a[k] - b.get(k, 0)) < 0.05, (k, a[k], b.get(k, 0))
PY

expect_bad() {  # PATTERN ARGS...: exit 2, stderr containing PATTERN, nothing written to $TMP/bad
  local pattern="$1"
  shift
  "$LINELOC" "$@" >/dev/null 2>"$TMP/bad.err"
  local rc=$?
  [ "$rc" -eq 2 ] || { fail "lineloc $*: exit $rc, expected 2 ($(cat "$TMP/bad.err"))"; return; }
  grep -qF -- "$pattern" "$TMP/bad.err" || fail "lineloc $*: stderr lacks '$pattern': $(cat "$TMP/bad.err")"
  [ -e "$TMP/bad" ] && { fail "lineloc $*: wrote $TMP/bad"; rm -rf "$TMP/bad"; }
}
expect_bad "$TMP/views: exists and is not an empty folder" export-views "$S" --out "$TMP/views"
mkdir -p "$TMP/nolabels" && cp -r "$S"/. "$TMP/nolabels" && rm "$TMP/nolabels/labels/0000_4.png"
expect_bad "labels/0000_4.png: no label image for frame" export-views "$S" "$TMP/nolabels" --out "$TMP/bad"
"$LINELOC" sim --map "$MAP" --scans 1 --rays 2000 --seed 3 --out "$TMP/noframes" >/dev/null 2>&1
expect_bad "no frames.txt" export-views "$TMP/noframes" --out "$TMP/bad"
mkdir -p "$TMP/again" && cp -r "$S"/. "$TMP/again/s3"
expect_bad "share the folder name 's3'" export-views "$S" "$TMP/again/s3" --out "$TMP/bad"
cp "$S/labels/0000_1.png" "$TMP/nolabels/labels/0000_4.png" && python3 - "$TMP/nolabels/labels/0000_4.png" <<'PY'
import sys, zlib, struct
# A 2x2 grey PNG in place of a 1280x960 label image.
def chunk(k, b): return struct.pack(">I", len(b)) + k + b + struct.pack(">I", zlib.crc32(k + b) & 0xffffffff)
raw = b"\x00\x01\x01\x00\x01\x01"
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 0, 0, 0, 0)) +
                              chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
PY
mv "$TMP/nolabels" "$TMP/small"
expect_bad "expected 8-bit single-channel 1280x960" export-views "$TMP/small" --out "$TMP/bad"
"$LINELOC" export-views --help | grep -q -- '--outside-class' || fail "--help does not describe --outside-class"

[ "$failures" -eq 0 ] && echo "export_views: all passed"
exit $((failures > 0))
