#!/usr/bin/env bash
# `lineloc calibrate` on bad input: exit code 2, a message naming the file or option and the reason, and no
# --out file left behind. Usage: calibrate_bad_input.sh LINELOC_BINARY REPO_ROOT
set -u
lineloc=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

# expect_fail CODE PATTERN -- ARGS...: runs lineloc ARGS, checks the exit code, stderr and that no calib.yaml
# (nor a temporary of it) was written.
expect_fail() {
  local code=$1 pattern=$2
  shift 3
  "$lineloc" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL: lineloc $* exited $rc, expected $code"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$pattern" "$work/stderr"; then
    echo "FAIL: lineloc $*: stderr lacks '$pattern':"; cat "$work/stderr"; failures=$((failures + 1)); return
  fi
  if compgen -G "$work/out/*" >/dev/null; then
    echo "FAIL: lineloc $* left $(ls "$work/out") behind"; failures=$((failures + 1)); rm -f "$work"/out/*; return
  fi
  echo "ok: lineloc $*"
}

# pgm FILE W H VALUE: a flat 8-bit binary PGM.
pgm() {
  { printf 'P5\n%d %d\n255\n' "$2" "$3"; head -c $(($2 * $3)) /dev/zero | tr '\0' "\\$(printf '%03o' "$4")"; } >"$1"
}

mkdir -p "$work/flat" "$work/mixed" "$work/broken" "$work/uneven" "$work/out"
for i in 1 2 3; do pgm "$work/flat/left$i.pgm" 64 48 128; pgm "$work/flat/right$i.pgm" 64 48 128; done
pgm "$work/mixed/left1.pgm" 64 48 128
pgm "$work/mixed/right1.pgm" 32 24 128
pgm "$work/broken/left1.pgm" 64 48 128
printf 'not an image\n' >"$work/broken/right1.pgm"
pgm "$work/uneven/left1.pgm" 64 48 128
pgm "$work/uneven/left2.pgm" 64 48 128
pgm "$work/uneven/right1.pgm" 64 48 128
pgm "$work/uneven/left3.pgm" 64 48 128
pgm "$work/uneven/right3.pgm" 64 48 128

out=$work/out/calib.yaml
flat=(--left "$work/flat/left*.pgm" --right "$work/flat/right*.pgm")
expect_fail 2 "--left '$work/nothing/left*.png': no files match" -- \
  calibrate --left "$work/nothing/left*.png" --right "$work/flat/right*.pgm" --square 0.025 --out "$out"
expect_fail 2 "--right '$work/flat/missing*.pgm': no files match" -- \
  calibrate --left "$work/flat/left*.pgm" --right "$work/flat/missing*.pgm" --square 0.025 --out "$out"
expect_fail 2 "broken/right1.pgm: cannot read as an image" -- \
  calibrate --left "$work/broken/left*.pgm" --right "$work/broken/right*.pgm" --square 0.025 --out "$out"
expect_fail 2 "mixed/left1.pgm is 64x48 but $work/mixed/right1.pgm is 32x24: left/right size mismatch" -- \
  calibrate --left "$work/mixed/left*.pgm" --right "$work/mixed/right*.pgm" --square 0.025 --out "$out"
expect_fail 2 "3 left and 2 right images: the counts must match" -- \
  calibrate --left "$work/uneven/left*.pgm" --right "$work/uneven/right*.pgm" --square 0.025 --out "$out"
expect_fail 2 "too few usable views: 0 (at least 3 needed)" -- calibrate "${flat[@]}" --square 0.025 --out "$out"
expect_fail 2 "left1.pgm + right1.pgm: board 9x6 not found in either image" -- \
  calibrate "${flat[@]}" --square 0.025 --out "$out"
expect_fail 2 "--board '9by6': expected WIDTHxHEIGHT inner corners, e.g. 9x6" -- \
  calibrate "${flat[@]}" --board 9by6 --square 0.025 --out "$out"
expect_fail 2 "--board '9x1': each side needs at least 2 inner corners" -- \
  calibrate "${flat[@]}" --board 9x1 --square 0.025 --out "$out"
expect_fail 2 "--square -0.0250: must be a positive length in metres" -- \
  calibrate "${flat[@]}" --square=-0.025 --out "$out"
expect_fail 2 "--pair 'middle': expected wide or narrow" -- \
  calibrate "${flat[@]}" --square 0.025 --pair middle --out "$out"
expect_fail 2 "--finder 'fast': expected classic or sb" -- \
  calibrate "${flat[@]}" --square 0.025 --finder fast --out "$out"
expect_fail 2 "--square is required" -- calibrate "${flat[@]}" --out "$out"

# Pictures are still written when too few views are usable: they show why.
"$lineloc" calibrate "${flat[@]}" --square 0.025 --out "$out" --show-corners "$work/pictures" >/dev/null 2>&1
if [[ $(ls "$work/pictures" 2>/dev/null | wc -l) -ne 3 ]]; then
  echo "FAIL: --show-corners wrote $(ls "$work/pictures" 2>/dev/null | wc -l) pictures, expected 3"; failures=$((failures + 1))
fi

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all bad-input checks passed"
