#!/usr/bin/env bash
# `lineloc eval` on hand-made trajectories with known figures: JSON fields, the table, the PNG plot and the
# refusal of an estimate outside the ground truth. Usage: eval_basic.sh <lineloc binary> <repo root>
set -euo pipefail
LINELOC=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Ground truth: 1 m/s along x, heading 0. Estimates between its stamps with position errors 5, 0.8, 0.6, 0.5 m
# and yaw errors 0, 10, -3, 2 deg.
for i in $(seq 0 10); do echo "$i $i 0 0 0 0 0 1"; done > "$TMP/gt.tum"
cat > "$TMP/est.tum" <<'EOF'
# t x y z qx qy qz qw
0.5 3.5 4 0 0 0 0 1
1.5 1.5 0.8 0 0 0 0.08715574274765817 0.9961946980917455
2.5 2.5 -0.6 0 0 0 -0.026176948307873153 0.9996573249755573
3.5 3.8 0.4 0 0 0 0.01745240643728351 0.9998476951563913
EOF

json=$("$LINELOC" eval --gt "$TMP/gt.tum" --est "$TMP/est.tum" --json)
echo "$json"
field() {  # numeric value of a top-level JSON field (the output is one line)
  echo "$json" | grep -oE "\"$1\":[^,}]*" | head -n1 | cut -d: -f2
}
near() {  # near NAME EXPECTED TOLERANCE
  local v
  v=$(field "$1")
  awk -v v="$v" -v e="$2" -v t="$3" 'BEGIN { d = v - e; if (d < 0) d = -d; exit !(v != "" && d <= t) }' ||
    fail "$1 = '$v', expected $2"
}
near n_scans 4 0
near ate_rmse 2.5617376914898995 1e-9
near mean 1.725 1e-9
near max 5 1e-9
near yaw_rmse_deg 5.315072906367325 1e-6
near converged_at 1 0
near converged_at_strict 2 0
near ate_rmse_after 0.6454972243679028 1e-9
near yaw_rmse_after 6.137317546507322 1e-6

# Thresholds are options: with 0.55 m only the last scan counts, and a 1 deg yaw bound is never met.
json=$("$LINELOC" eval --gt "$TMP/gt.tum" --est "$TMP/est.tum" --json --converge-m 0.55 --converge-yaw-deg 1)
near converged_at 3 0
near converged_at_strict -1 0
echo "$json" | grep -q '"ate_rmse_after_strict":null' || fail "never-converged RMSE should be null: $json"

table=$("$LINELOC" eval --gt "$TMP/gt.tum" --est "$TMP/est.tum")
echo "$table"
echo "$table" | grep -qE '^ATE RMSE \(no alignment\) +2\.562 m$' || fail "table lacks the ATE RMSE row"
echo "$table" | grep -qE 'converged \(error < 1 m\) +scan 1$' || fail "table lacks the convergence row"

"$LINELOC" eval --gt "$TMP/gt.tum" --est "$TMP/est.tum" --plot "$TMP/plot.png" > /dev/null
[ -s "$TMP/plot.png" ] || fail "no plot written"
[ "$(head -c 8 "$TMP/plot.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "plot is not a PNG"

# An estimate 5 s past the end of the ground truth is bad input (exit 2), named in the message.
echo "15 0 0 0 0 0 0 1" >> "$TMP/est.tum"
set +e
err=$("$LINELOC" eval --gt "$TMP/gt.tum" --est "$TMP/est.tum" 2>&1 > /dev/null)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "expected exit 2 for an estimate outside the ground truth, got $rc"
echo "$err" | grep -q "lineloc: .*est.tum.*estimate 4 .*after the ground truth ends" || fail "message: $err"

"$LINELOC" eval --help | grep -q "ATE RMSE" || fail "--help lacks a description"
echo "eval_basic: ok"
