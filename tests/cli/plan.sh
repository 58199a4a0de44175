#!/usr/bin/env bash
# bathassist-cli plan: CSV shape, the detour round an obstacle on the sinusoid, and one-line refusals of bad
# arguments (unknown path, obstacle outside the square, non-positive duration).
set -u
: "${BATH_CLI:?BATH_CLI must point at bathassist-cli}"
work="${BATH_WORK_DIR:-$(mktemp -d)}/plan"
mkdir -p "$work"
failures=0
fail() { echo "plan.sh: FAIL: $*" >&2; failures=$((failures + 1)); }

# --help lists every path and its parameters.
help="$("$BATH_CLI" plan --help)" || fail "--help exited non-zero"
for name in sinusoid raster spiral circles stroke-vertical stroke-horizontal bands helix; do
  grep -q "^  $name:" <<<"$help" || fail "--help does not list $name"
done
grep -q "periods (default 3" <<<"$help" || fail "--help does not list the sinusoid's parameters"

# The routine with a disk across the sinusoid.
csv="$work/sinusoid_obstacle.csv"
"$BATH_CLI" plan --path sinusoid --obstacle 0.5,0.5,0.1 --duration 30 --rate 100 --out "$csv" \
  || fail "plan with an obstacle exited non-zero"
[ "$(head -1 "$csv")" = "t,target_x,target_y,q_x,q_y,phi" ] || fail "wrong CSV header: $(head -1 "$csv")"
rows=$(($(wc -l <"$csv") - 1))
[ "$rows" -ge 3000 ] || fail "expected at least 3000 rows at 100 Hz over 30 s, got $rows"
# Every q stays outside the disk and inside the square; q leaves the target to go round and rejoins it.
awk -F, 'NR > 1 {
  d = sqrt(($4 - 0.5)^2 + ($5 - 0.5)^2); if (d <= 0.1) { print "q inside the disk at t=" $1; bad = 1 }
  if ($4 <= 0 || $4 >= 1 || $5 <= 0 || $5 >= 1) { print "q outside the square at t=" $1; bad = 1 }
  e = sqrt(($4 - $2)^2 + ($5 - $3)^2); if (e > maxe) maxe = e; last = e
  if ($6 < 0 || $6 > 1) { print "phi outside [0,1] at t=" $1; bad = 1 }
  if (NR > 2 && $1 <= prev) { print "time not increasing at row " NR; bad = 1 }; prev = $1
} END {
  if (maxe < 0.1) { print "q never went round the disk (max error " maxe ")"; bad = 1 }
  if (last > 0.02) { print "q did not rejoin the target (final error " last ")"; bad = 1 }
  exit bad
}' "$csv" || fail "detour properties (see above)"

# Standard output without --out, other paths and options.
out="$("$BATH_CLI" plan --path spiral --duration 5 --repetitions 2 --rate 50 --param turns=2)" \
  || fail "spiral to stdout exited non-zero"
[ "$(head -1 <<<"$out")" = "t,target_x,target_y,q_x,q_y,phi" ] || fail "stdout CSV lacks the header"
"$BATH_CLI" plan --path raster --speed 0.1 --ellipse 0.5,0.5,0.2,0.05,30,0.02 --out "$work/raster.csv" \
  || fail "raster with an ellipse exited non-zero"

# A carer's drawing as a points file.
printf '# a drawn L\n0.2,0.2\n0.2,0.8\n\n0.8,0.8\n' >"$work/drawing.csv"
"$BATH_CLI" plan --path custom --points "$work/drawing.csv" --duration 6 --out "$work/custom.csv" \
  || fail "custom path from a points file exited non-zero"
tail -1 "$work/custom.csv" | awk -F, '{ if (($4 - 0.8)^2 + ($5 - 0.8)^2 > 0.02^2) exit 1 }' \
  || fail "custom path did not end at the drawing's last point"
printf '0.2,0.2\n1.4,0.3\n' >"$work/bad_drawing.csv"
printf '0.2;0.2\n' >"$work/garbled.csv"

# Bad arguments: non-zero exit and exactly one line on stderr.
expect_refusal() {
  local what="$1"; shift
  local err
  if err="$("$BATH_CLI" plan "$@" 2>&1 >/dev/null)"; then
    fail "$what: exited zero"
  elif [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then
    fail "$what: expected one line on stderr, got: $err"
  fi
}
expect_refusal "unknown path" --path zigzag9
expect_refusal "obstacle outside the square" --path sinusoid --obstacle 1.5,0.5,0.1
expect_refusal "negative radius" --path sinusoid --obstacle 0.5,0.5,-0.1
expect_refusal "malformed obstacle" --path sinusoid --obstacle 0.5,0.5
expect_refusal "zero duration" --path sinusoid --duration 0
expect_refusal "negative duration" --path sinusoid --duration -3
expect_refusal "non-numeric duration" --path sinusoid --duration soon
expect_refusal "zero repetitions" --path sinusoid --repetitions 0
expect_refusal "zero rate" --path sinusoid --rate 0
expect_refusal "missing path" --duration 10
expect_refusal "unknown option" --path sinusoid --colour blue
expect_refusal "unknown parameter" --path sinusoid --param wobble=2
expect_refusal "overlapping obstacles" --path sinusoid --obstacle 0.4,0.5,0.1 --obstacle 0.5,0.5,0.1
expect_refusal "drawing outside the square" --path custom --points "$work/bad_drawing.csv"
expect_refusal "garbled drawing" --path custom --points "$work/garbled.csv"
expect_refusal "missing drawing" --path custom --points "$work/none.csv"
expect_refusal "custom without points" --path custom
expect_refusal "unwritable output" --path sinusoid --out /nonexistent-dir/plan.csv

if [ "$failures" -ne 0 ]; then
  echo "plan.sh: $failures failure(s)" >&2
  exit 1
fi
echo "plan.sh: all checks passed ($rows rows with the obstacle)"
