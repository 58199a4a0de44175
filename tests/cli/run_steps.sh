#!/usr/bin/env bash
# bathassist-cli run with a wash of several steps (schema version 3, docs/routine-file.md): two
# steps on the simulated back run to the end, the JSON line gives each step's coverage and the
# transfer's least distance from the true body surface, which must not be below the stand-off; a
# transfer distance not above the stand-off, a malformed step and a newer file version are one-line
# errors before anything moves. Each check can fail: coverage null or zero when a step is not
# washed or measured, the clearance when the move across dips towards the back.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
work="$BATH_WORK_DIR/run_steps"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
field() { printf '%s\n' "$1" | tail -1 | sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" | tr -d '"'; }
ge() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 >= b + 0) }'; }

steps() {  # $1 = transfer distance, $2 = the second step's extra keys
  cat <<JSON
{"format": "bathassist-routine", "schema_version": 3, "transfer_distance_m": $1,
 "steps": [
  {"name": "back, left", "region": {"preset": "back"}, "path": {"name": "stroke-vertical", "params": {"position": 0.25}},
   "speed_cm_s": 10},
  {"name": "back, right", "region": {"spec": "preset:back"}, "path": {"name": "stroke-vertical", "params": {"position": 0.75}},
   "speed_cm_s": 10 $2}
 ]}
JSON
}

steps 0.30 "" > "$work/two.json"
out=$("$BATH_CLI" run --camera sim:back --arm sim --routine "$work/two.json" --no-session --duration 240 2>"$work/two.err")
rc=$?
[ "$rc" -eq 0 ] || fail "run exited $rc: $(tail -3 "$work/two.err")"
json=$(printf '%s\n' "$out" | tail -1)
echo "$json"
[ "$(field "$json" state)" = "finished" ] || fail "the two steps did not run to the end: $json"
coverage=$(printf '%s\n' "$json" | sed -n 's/.*"step_coverage":\[\([^]]*\)\].*/\1/p')
[ "$(printf '%s\n' "$coverage" | awk -F, '{ print NF }')" = "2" ] || fail "step_coverage is not two numbers: $json"
for c in $(printf '%s\n' "$coverage" | tr ',' ' '); do
  ge "$c" 0.03 || fail "a step's coverage is $c (a 6 cm wide stroke down the back covers about a tenth of it): $json"
done
clearance=$(field "$json" min_transfer_clearance_m)
[ "$clearance" != "null" ] && [ -n "$clearance" ] || fail "no transfer clearance measured: $json"
ge "$clearance" 0.20 || fail "the transfer came within $clearance m of the body, nearer than the 0.20 m stand-off: $json"
printf '%s\n' "$out" | grep -q "^  step 2 (back, right): stroke-vertical" || fail "the summary lacks the per-step line"
printf '%s\n' "$out" | grep -q "^  transfers      1 at 0.30 m" || fail "the summary lacks the transfer line"

# A one-step routine: one coverage number, no transfer.
out=$("$BATH_CLI" run --camera sim:box-static --arm sim --path stroke-horizontal --no-session --duration 4 2>/dev/null)
json=$(printf '%s\n' "$out" | tail -1)
printf '%s\n' "$json" | grep -Eq '"step_coverage":\[([0-9.]+|null)\]' || fail "one step, one coverage figure: $json"
[ "$(field "$json" min_transfer_clearance_m)" = "null" ] || fail "a one-step run reports a transfer: $json"

# Errors: one line, nothing runs.
expect_error() {  # $1 = expected text, $2 = file
  local err rc
  err=$("$BATH_CLI" run --camera sim:back --arm sim --routine "$2" --no-session --duration 5 2>&1 >/dev/null); rc=$?
  [ "$rc" -ne 0 ] || fail "run accepted $2"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "not one line for $2: $err"
  printf '%s\n' "$err" | grep -qF "$1" || fail "the error for $2 lacks \"$1\": $err"
}
steps 0.15 "" > "$work/near.json"
expect_error "transfer distance 0.15 m is not above the stand-off 0.20 m" "$work/near.json"
steps 0.30 ', "repetitions": 0' > "$work/bad_step.json"
expect_error "step 2 (back, right): \"repetitions\"" "$work/bad_step.json"
printf '{"format": "bathassist-routine", "schema_version": 4, "steps": []}' > "$work/newer.json"
expect_error "newer version of Bath assistant (schema version 4; this version reads up to 3)" "$work/newer.json"
err=$("$BATH_CLI" run --camera sim:back --routine "$work/two.json" --region preset:back --no-session 2>&1 >/dev/null)
printf '%s\n' "$err" | grep -q "each with its own region" || fail "--region with a wash of steps: $err"

# plan and fit take the same file: one block of rows per step, in order, with a step column.
"$BATH_CLI" plan --routine "$work/two.json" --rate 20 --out "$work/plan.csv" || fail "plan --routine failed"
[ "$(head -1 "$work/plan.csv")" = "step,t,target_x,target_y,q_x,q_y,phi" ] || fail "plan --routine header: $(head -1 "$work/plan.csv")"
[ "$(awk -F, 'NR > 1 { print $1 }' "$work/plan.csv" | uniq | tr '\n' ' ')" = "1 2 " ] || fail "plan --routine: steps not in order"
# The first step's strokes run down x = 0.25, the second's down x = 0.75.
awk -F, 'NR > 1 && (($1 == 1 && ($5 < 0.2 || $5 > 0.3)) || ($1 == 2 && ($5 < 0.7 || $5 > 0.8))) { bad = 1 } END { exit bad }' \
  "$work/plan.csv" || fail "plan --routine: a step's path is not its own"
"$BATH_CLI" fit --camera sim:back --routine "$work/two.json" --points 20 --out "$work/fit.csv" >/dev/null || fail "fit --routine failed"
[ "$(awk -F, 'NR > 1 && $NF == 1 { n[$1]++ } END { print n[1] + 0, n[2] + 0 }' "$work/fit.csv")" = "20 20" ] ||
  fail "fit --routine: not 20 valid poses for each step"
err=$("$BATH_CLI" fit --camera sim:back --routine "$work/two.json" --path raster --out "$work/x.csv" 2>&1)
printf '%s\n' "$err" | grep -q "not both" || fail "fit --routine with --path: $err"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "run with steps: ok"
