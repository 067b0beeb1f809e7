#!/usr/bin/env bash
# Bad session files through the real binary: every case must exit 2 with "lineloc: FILE:LINE: reason".
# TUM files are checked through `lineloc eval`; session folders through `lineloc replay` when that command
# exists in this build. Usage: session_bad_input.sh <lineloc binary> <repo root>
set -euo pipefail
LINELOC=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_bad "pattern" command...: exit code 2 and stderr matching the (grep -E) pattern.
expect_bad() {
  local pattern=$1
  shift
  local err rc
  set +e
  err=$("$@" 2>&1 > /dev/null)
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "exit $rc (expected 2) for: $* -- $err"
  echo "$err" | grep -qE "$pattern" || fail "stderr does not match '$pattern': $err"
  echo "ok: $err"
}

good="$TMP/good.tum"
printf '0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n' > "$good"
bad() { printf "$2" > "$TMP/$1"; echo "$TMP/$1"; }

expect_bad '^lineloc: .*cols\.tum:2: expected 8 columns' \
  "$LINELOC" eval --gt "$(bad cols.tum '0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n')" --est "$good"
expect_bad '^lineloc: .*text\.tum:1: column y: .abc. is not a number' \
  "$LINELOC" eval --gt "$good" --est "$(bad text.tum '0.5 0 abc 0 0 0 0 1\n')"
expect_bad '^lineloc: .*nan\.tum:3: column x: .nan. is not a finite number' \
  "$LINELOC" eval --gt "$(bad nan.tum '# c\n0 0 0 0 0 0 0 1\n1 nan 0 0 0 0 0 1\n')" --est "$good"
expect_bad '^lineloc: .*back\.tum:2: time goes backwards' \
  "$LINELOC" eval --gt "$(bad back.tum '1 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n')" --est "$good"
expect_bad '^lineloc: .*absent\.tum: cannot open' "$LINELOC" eval --gt "$TMP/absent.tum" --est "$good"

# Session folders need a command that loads them.
if ! "$LINELOC" --help | grep -qE '^ +replay( |$)'; then
  echo "session_bad_input: TUM cases ok; 'lineloc replay' not in this build, session cases not run"
  exit 0
fi
PLY_HEAD1=$'ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n'
make_session() {  # a valid session in $TMP/$1
  local s="$TMP/$1"
  mkdir -p "$s/scans"
  printf 'lineloc_map: 1\nsegments: [[0, 0, 10, 0]]\n' > "$s/map.yaml"
  printf 'lineloc_session: 1\nmap: map.yaml\n' > "$s/session.yaml"
  cp "$good" "$s/odometry.tum"
  printf '%s1 2 0\n' "$PLY_HEAD1" > "$s/scans/0.ply"
  printf '0.5 scans/0.ply\n' > "$s/scans.txt"
  echo "$s"
}
s=$(make_session version)
printf 'lineloc_session: 7\nmap: map.yaml\n' > "$s/session.yaml"
expect_bad '^lineloc: .*session\.yaml:1: lineloc_session: unknown version 7' \
  "$LINELOC" replay "$s" --out "$TMP/est.tum"
s=$(make_session key)
printf 'lineloc_session: 1\nmap: map.yaml\ninitial_pose: {x: 0, y: 0, sigma_xy: 1, yaw: 2}\n' > "$s/session.yaml"
expect_bad '^lineloc: .*session\.yaml:3: initial_pose\.yaw: unknown key' "$LINELOC" replay "$s" --out "$TMP/est.tum"
s=$(make_session scans)
printf '0.5 scans/0.ply\n0.25 scans/0.ply\n' > "$s/scans.txt"
expect_bad '^lineloc: .*scans\.txt:2: time goes backwards' "$LINELOC" replay "$s" --out "$TMP/est.tum"
s=$(make_session ply)
printf '0.5 scans/missing.ply\n' > "$s/scans.txt"
expect_bad '^lineloc: .*scans\.txt:1: PLY file .*missing\.ply does not exist' \
  "$LINELOC" replay "$s" --out "$TMP/est.tum"
s=$(make_session plybody)
printf '%s1 2 0\n' "${PLY_HEAD1/vertex 1/vertex 2}" > "$s/scans/0.ply"  # one vertex short
expect_bad '^lineloc: .*0\.ply: .*truncated' "$LINELOC" replay "$s" --out "$TMP/est.tum"
echo "session_bad_input: ok"
