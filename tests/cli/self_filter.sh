#!/usr/bin/env bash
# The arm in the camera's view (docs/self-filter.md), through `bathassist-cli run`: a URDF that is
# missing or malformed is a one-line error and nothing starts; with the arm drawn in and filtered,
# the summary and the JSON line report it and no pose is fitted on the arm's own pixels.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
work="$BATH_WORK_DIR/self_filter"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
field() { printf '%s\n' "$1" | tail -1 | sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" | tr -d '"'; }

# A missing and a malformed URDF: exit non-zero, one line on stderr, no summary (nothing streamed).
printf '<robot name="broken"><link name="a">' > "$work/broken.urdf"
for urdf in "$work/missing.urdf" "$work/broken.urdf"; do
  out=$("$BATH_CLI" run --camera sim:box-static --arm-visible on --self-filter on --robot-urdf "$urdf" --no-session \
        --duration 2 2>"$work/err")
  rc=$?
  [ "$rc" -ne 0 ] || fail "--robot-urdf $urdf: exit 0"
  [ "$(wc -l < "$work/err")" -eq 1 ] || fail "--robot-urdf $urdf: not one line: $(cat "$work/err")"
  grep -q "robot model $urdf: " "$work/err" || fail "--robot-urdf $urdf: the error does not name the file: $(cat "$work/err")"
  [ -z "$out" ] || fail "--robot-urdf $urdf: something ran: $out"
done
grep -q "not valid URDF" "$work/err" || fail "a malformed URDF is not called so: $(cat "$work/err")"

# The box with the arm in view, filtered: the arm line and the three JSON keys, and no pose on the
# arm's own pixels (that the filter makes the difference is tests/fault/self_filter_fault_test.cpp:
# the same method engine without it fits poses on the arm). The arm starts 0.5 m before the camera,
# over the face, so this run mostly holds: it checks the reporting, not the washing.
printf '{"path": "sinusoid", "speed_m_s": 0.05}' > "$work/r.json"
"$BATH_CLI" run --camera sim:box-static --arm sim --routine "$work/r.json" --no-session --duration 5 \
    --arm-visible on --self-filter on > "$work/on.out" 2>"$work/on.err" || fail "run --self-filter on failed: $(tail -2 "$work/on.err")"
on=$(tail -1 "$work/on.out")
for key in poses_on_robot_pixels hidden_fraction normal_error_under_tool_median_deg; do
  printf '%s\n' "$on" | grep -q "\"$key\":" || fail "the JSON line lacks $key: $on"
done
[ "$(field "$on" poses_on_robot_pixels)" = "0" ] || fail "with the filter, poses were fitted on the arm: $on"
grep -q "^  arm in view    drawn, self-filter on" "$work/on.out" || fail "the summary lacks its arm line"
# By default (for now) the arm is neither drawn nor filtered.
"$BATH_CLI" run --camera sim:box-static --arm sim --path sinusoid --no-session --duration 2 > "$work/default.out" 2>/dev/null
grep -q "^  arm in view    not drawn, self-filter off" "$work/default.out" || fail "the defaults changed: $(grep 'arm in view' "$work/default.out")"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "self-filter: ok"
