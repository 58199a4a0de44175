#!/usr/bin/env bash
# bathassist-cli run: argument errors, a routine file streamed to the simulated arm, and (when the
# DDS peer is built) streaming to a separate DDS process that notices when the publisher is killed.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
mkdir -p "$BATH_WORK_DIR"
work="$BATH_WORK_DIR/run"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# One-line errors naming the argument, exit code 2, never a crash.
expect_error() {
  local pattern="$1"; shift
  local err rc
  err=$("$BATH_CLI" run "$@" 2>&1 >/dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "run $* exited $rc, expected 2"
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "run $*: expected one line, got: $err"
  printf '%s' "$err" | grep -q -- "$pattern" || fail "run $*: message lacks '$pattern': $err"
}
expect_error "--duration" --duration abc
expect_error "--duration" --duration -3
expect_error "unknown arm" --arm bogus
expect_error "unknown camera" --camera bogus:thing
expect_error "$work/missing.json: cannot be opened" --routine "$work/missing.json"
printf '{"path": "sinusoid", "speeed": 1}' > "$work/typo.json"
expect_error "unknown key \"speeed\"" --routine "$work/typo.json"
expect_error "not both" --routine "$work/typo.json" --path sinusoid

"$BATH_CLI" run --help | grep -q -- "--routine FILE" || fail "run --help does not document --routine"

# A routine file on the simulated camera and arm: poses flow, the range finder sees the stand-off.
cat > "$work/routine.json" <<'JSON'
{ "path": "sinusoid", "speed_m_s": 0.08, "repetitions": 1, "standoff_m": 0.20, "region": "back" }
JSON
out=$("$BATH_CLI" run --routine "$work/routine.json" --camera sim:box-static --arm sim --duration 8 \
      --log "$work/run.log" 2>"$work/run.err"); rc=$?
echo "$out"
[ "$rc" -eq 0 ] || fail "run exited $rc: $(cat "$work/run.err")"
sent=$(printf '%s\n' "$out" | awk '/poses sent/ {print $3}')
[ "${sent:-0}" -gt 500 ] || fail "only ${sent:-0} poses sent in 8 s at 100 Hz"
range=$(printf '%s\n' "$out" | awk '/range finder/ {print $4}')
awk -v r="${range:-0}" 'BEGIN { exit !(r > 0.18 && r < 0.22) }' || fail "range finder mean ${range:-none}, expected 0.20 m"
grep -q "cycle p50" "$work/run.log" || fail "log lacks timing figures"
grep -q "rss" "$work/run.log" || fail "log lacks resident memory"
grep -q "stop pressed" "$work/run.log" || fail "log lacks the final controlled halt"

# Every run is a session: --session-db records it (samples at the engine rate, start and stop
# events), `sessions` lists it, `report` reads it; --no-session records nothing; a database that
# cannot be opened is one line and the run still streams.
sdb="$work/sessions.db"
out=$("$BATH_CLI" run --routine "$work/routine.json" --camera sim:box-static --arm sim --duration 3 \
      --session-db "$sdb" 2>"$work/session.err"); rc=$?
[ "$rc" -eq 0 ] || fail "run --session-db exited $rc: $(cat "$work/session.err")"
sline=$(printf '%s\n' "$out" | grep "^  session ")
echo "$sline"
sid=$(printf '%s\n' "$sline" | awk '{print $2}')
[ "${sid:-}" = "1" ] || fail "run did not record session 1: $sline"
nsamples=$(printf '%s\n' "$sline" | awk '{print $5}')
[ "${nsamples:-0}" -gt 200 ] || fail "only ${nsamples:-0} samples recorded in 3 s at 100 Hz"
printf '%s\n' "$sline" | grep -q " 0 records dropped" || fail "records were dropped: $sline"
list=$("$BATH_CLI" sessions --db "$sdb")
printf '%s\n' "$list" | awk '$1 == 1 && $4 == "run" && $5 == "sim:box-static" && $6 == "sim" { ok = 1 } END { exit !ok }' \
  || fail "sessions does not list the run: $list"
rep=$("$BATH_CLI" report --session 1 --db "$sdb")
printf '%s\n' "$rep" | grep -q "events: .*start 1.*stop 1" || fail "report lacks the start and stop events: $rep"
printf '%s\n' "$rep" | grep -q "roll (deg)" || fail "report of a simulated run has no Table I: $rep"
printf '%s\n' "$rep" | grep -q "engine cycle p50 [0-9.]*, p99 [0-9.]*, max [0-9.]* ms over [1-9][0-9]* cycles" ||
  fail "report of a run lacks the recorded engine timing: $rep"
printf '%s\n' "$rep" | grep -q "frame-to-pose p50 .* over [1-9][0-9]* frames" || fail "report lacks frame-to-pose: $rep"
out=$("$BATH_CLI" run --path sinusoid --camera sim:box-static --arm sim --duration 1 --no-session 2>&1)
printf '%s\n' "$out" | grep -q "session        not recorded" || fail "run --no-session: $out"
: > "$work/not-a-folder"
out=$("$BATH_CLI" run --path sinusoid --camera sim:box-static --arm sim --duration 1 \
      --session-db "$work/not-a-folder/s.db" 2>"$work/bad-db.err"); rc=$?
[ "$rc" -eq 0 ] || fail "run with an unusable --session-db exited $rc"
grep -q "not recording the session" "$work/bad-db.err" || fail "no message for an unusable --session-db: $(cat "$work/bad-db.err")"
printf '%s\n' "$out" | grep -q "poses sent" || fail "run with an unusable --session-db did not stream"

# The method engine's options: bad values are one line naming the option; an obstacle is avoided.
expect_error "--obstacle" --obstacle 0.5,0.5
expect_error "--obstacle" --obstacle 1.5,0.5,0.1
expect_error "overlaps" --obstacle 0.5,0.5,0.1 --obstacle 0.52,0.5,0.1
expect_error "--mapper" --mapper magic
expect_error "--motion" --motion teleport
expect_error "--region" --region rect:1,2
# A routine file as the GUI saves it (schema version 2) with a sensitive area, plus one --obstacle.
cat > "$work/gui.json" <<'JSON'
{ "format": "bathassist-routine", "schema_version": 2, "region": {"preset": "back"},
  "path": {"name": "sinusoid"}, "sensitive_areas": [{"centre": [0.3, 0.87], "radius_x": 0.03, "radius_y": 0.03, "angle_rad": 0}],
  "speed_cm_s": 5, "repetitions": 1 }
JSON
out=$("$BATH_CLI" run --routine "$work/gui.json" --camera sim:box-static --arm sim --duration 8 --obstacle 0.72,0.13,0.03 \
      2>"$work/obstacle.err"); rc=$?
echo "$out"
[ "$rc" -eq 0 ] || fail "run --obstacle exited $rc: $(cat "$work/obstacle.err")"
printf '%s\n' "$out" | grep -q "2 obstacle(s)" || fail "run --routine GUI file: its sensitive area did not become an obstacle"
printf '%s\n' "$out" | grep -Eq "deadline verdict (WITHIN|OVER) the tolerance" || fail "run summary lacks the deadline verdict"
printf '%s\n' "$out" | grep -q "fitter mapper, planner motion" || fail "run does not use the method engine by default"
printf '%s\n' "$out" | grep -q "never inside an obstacle" || fail "run --obstacle: the canonical target entered the obstacle"

# DDS: a separate peer process receives the stream; killing the publisher is noticed within 0.5 s.
peer="$(dirname "$BATH_CLI")/../tests/tools/bath_dds_peer"
if [ -x "$peer" ]; then
  domain=$((150 + $$ % 50))
  "$peer" --domain "$domain" --count 0 --lost-timeout 0.5 >"$work/peer.out" 2>&1 &
  peer_pid=$!
  "$BATH_CLI" run --path sinusoid --arm dds --domain "$domain" --duration 20 >"$work/dds.out" 2>&1 &
  cli_pid=$!
  # The CLI waits for discovery and the peer's first executed pose, then streams; let it stream.
  sleep 5
  [ -d "/proc/$cli_pid" ] || fail "run --arm dds ended early: $(cat "$work/dds.out")"
  kill -9 "$cli_pid" 2>/dev/null
  wait "$cli_pid" 2>/dev/null
  # The peer exits by itself once the publisher is silent for 0.5 s; a watchdog bounds the wait.
  ( sleep 5; kill "$peer_pid" 2>/dev/null ) &
  watchdog=$!
  wait "$peer_pid"; peer_rc=$?
  kill "$watchdog" 2>/dev/null; wait "$watchdog" 2>/dev/null
  cat "$work/peer.out"
  [ "$peer_rc" -eq 3 ] || fail "peer exited $peer_rc, expected 3 (publisher lost)"
  grep -q "publisher lost after [1-9][0-9]* poses" "$work/peer.out" || fail "peer did not report the lost publisher"
  grep -q " 0 invalid" "$work/peer.out" || fail "peer saw invalid poses"
  silent=$(sed -n 's/.*silent for \([0-9.]*\) s.*/\1/p' "$work/peer.out")
  awk -v s="${silent:-9}" 'BEGIN { exit !(s < 0.6) }' || fail "peer noticed the lost publisher after ${silent:-?} s"
else
  echo "DDS peer not built: DDS part skipped"
fi

[ "$failures" -eq 0 ] && echo "cli run: all checks passed"
exit "$failures"
