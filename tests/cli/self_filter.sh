#!/usr/bin/env bash
# The arm in the camera's view (docs/self-filter.md), through `bathassist-cli run`: a URDF that is
# missing or malformed is a one-line error and nothing starts; on the simulated back with the arm
# drawn in, the self-filter leaves no pose fitted on the arm's own pixels, and without it poses are
# (the check can fail both ways: a filter that misses the arm, or an arm that is not drawn).
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
work="$BATH_WORK_DIR/self_filter"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
field() { printf '%s\n' "$1" | tail -1 | sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" | tr -d '"'; }
gt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 > b + 0) }'; }

# A missing and a malformed URDF: exit non-zero, one line on stderr, no summary (nothing streamed).
printf '<robot name="broken"><link name="a">' > "$work/broken.urdf"
for urdf in "$work/missing.urdf" "$work/broken.urdf"; do
  out=$("$BATH_CLI" run --camera sim:box-static --robot-urdf "$urdf" --no-session --duration 2 2>"$work/err")
  rc=$?
  [ "$rc" -ne 0 ] || fail "--robot-urdf $urdf: exit 0"
  [ "$(wc -l < "$work/err")" -eq 1 ] || fail "--robot-urdf $urdf: not one line: $(cat "$work/err")"
  grep -q "robot model $urdf: " "$work/err" || fail "--robot-urdf $urdf: the error does not name the file: $(cat "$work/err")"
  [ -z "$out" ] || fail "--robot-urdf $urdf: something ran: $out"
done
grep -q "not valid URDF" "$work/err" || fail "a malformed URDF is not called so: $(cat "$work/err")"

# The back with the arm in view, with and without the filter.
printf '{"path": "sinusoid", "speed_m_s": 0.05}' > "$work/r.json"
for filter in on off; do
  "$BATH_CLI" run --camera sim:back --arm sim --routine "$work/r.json" --no-session --duration 20 \
      --self-filter "$filter" > "$work/$filter.out" 2>"$work/$filter.err" || fail "run --self-filter $filter failed: $(tail -2 "$work/$filter.err")"
done
on=$(tail -1 "$work/on.out")
off=$(tail -1 "$work/off.out")
for key in poses_on_robot_pixels hidden_fraction normal_error_under_tool_median_deg; do
  printf '%s\n' "$on" | grep -q "\"$key\":" || fail "the JSON line lacks $key: $on"
done
[ "$(field "$on" poses_on_robot_pixels)" = "0" ] || fail "with the filter, poses were fitted on the arm: $on"
gt "$(field "$off" poses_on_robot_pixels)" 0 || fail "without the filter, no pose on the arm (is the arm drawn?): $off"
gt "$(field "$on" hidden_fraction)" 0 || fail "the arm never hid the target window: $on"
grep -q "^  arm in view    drawn, self-filter on" "$work/on.out" || fail "the summary lacks its arm line"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "self-filter: ok"
