#!/usr/bin/env bash
# bathassist-cli run to the routine's end, judged by its JSON line: a routine over the simulated
# back runs to its end and washes at least 95 % of its path (the issue's bound; measured 100 % on the
# engine's region-shaped map, where every canonical point lies on the body — on the paper's bounding
# box map the sinusoid's crests ran beside the lower back and 71-89 % was washed), and what was
# washed and left out add up to the whole path; a sensitive area on the path is reported as gone
# round, never hidden in a "washed" figure. Either check can fail: the first if the planner skips or
# ends early, or the map leaves the body, the second if the tally counts what was gone round as washed.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
work="$BATH_WORK_DIR/run_to_end"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
field() { printf '%s\n' "$1" | tail -1 | sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" | tr -d '"'; }
ge() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 >= b + 0) }'; }

# Three back-and-forth passes of the waves at the speed cap (0.10 m/s), over the seated person's back.
printf '{"path": "sinusoid", "speed_m_s": 0.1, "repetitions": 3}' > "$work/r3.json"
out=$("$BATH_CLI" run --camera sim:back --arm sim --routine "$work/r3.json" --no-session --duration 180 2>"$work/r3.err")
rc=$?
[ "$rc" -eq 0 ] || fail "run exited $rc: $(tail -3 "$work/r3.err")"
json=$(printf '%s\n' "$out" | tail -1)
printf '%s\n' "$json" | grep -q '^{"state":' || fail "the last line is not the JSON summary: $json"
[ "$(field "$json" state)" = "finished" ] || fail "the routine did not run to its end: $json"
ge "$(field "$json" washed_fraction)" 0.95 || fail "less than 95 % of the path washed: $json"
# What was washed and what was left out add up to the whole path at the end, whatever the split.
total=$(awk -v a="$(field "$json" washed_fraction)" -v b="$(field "$json" skipped_fraction)" 'BEGIN { print a + b }')
ge "$total" 0.999 && ge 1.001 "$total" || fail "washed + skipped = $total, not the whole path: $json"
for key in washed_fraction skipped_fraction halts state frame_to_pose_p99_ms deadline_miss_fraction; do
  printf '%s\n' "$json" | grep -q "\"$key\":" || fail "the JSON line lacks $key: $json"
done
printf '%s\n' "$out" | grep -q "^  washed         " || fail "the summary lacks its washed line"

# A sensitive area across the path, on a face the camera sees whole (the box): gone round, and said so.
printf '{"path": "sinusoid", "speed_m_s": 0.1, "repetitions": 1}' > "$work/r1.json"
out=$("$BATH_CLI" run --camera sim:box-static --arm sim --routine "$work/r1.json" --no-session --duration 120 \
      --obstacle 0.5,0.5,0.12 2>"$work/r1.err")
rc=$?
[ "$rc" -eq 0 ] || fail "run --obstacle exited $rc: $(tail -3 "$work/r1.err")"
json=$(printf '%s\n' "$out" | tail -1)
[ "$(field "$json" state)" = "finished" ] || fail "the routine with a sensitive area did not finish: $json"
ge "$(field "$json" gone_round_sensitive_fraction)" 0.02 || fail "the sensitive area was not reported: $json"
ge "$(field "$json" skipped_fraction)" 0.02 || fail "skipped_fraction hides the area gone round: $json"
ge 0.98 "$(field "$json" washed_fraction)" || fail "washed_fraction counts the area gone round: $json"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "run to the end: ok"
