#!/usr/bin/env bash
# bathassist-cli eval / report / sessions: both Table I experiments beat the paper's figures on a
# short run; a recorded evaluation reports the same figures from the database; bad arguments give
# one clear line and exit code 2.
set -euo pipefail
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
mkdir -p "$BATH_WORK_DIR"
db="$BATH_WORK_DIR/eval_sessions.db"
rm -f "$db" "$db-wal" "$db-shm"

# json KEY LINE: the number of KEY in a flat JSON line.
json() { sed -n "s/.*\"$1\":\([-0-9.e+]*\).*/\1/p" <<< "$2"; }

# check EXPERIMENT ROLL PITCH YAW DIST_MEAN DIST_STD: ours must be below the paper's (distance: mean
# at least as close to the 20 cm stand-off, spread no larger).
check() {
  local out line
  out=$("$BATH_CLI" eval --experiment "$1" --frames 60 --seed 3 --record-db "$db")
  echo "$out"
  line=$(tail -1 <<< "$out")
  [[ "$line" == "{\"experiment\":\"$1\","* ]] || { echo "last line is not the JSON: $line"; exit 1; }
  [[ $(json frames "$line") == 60 ]] || { echo "frames not 60 in $line"; exit 1; }
  awk -v r="$(json roll_mae_deg "$line")" -v p="$(json pitch_mae_deg "$line")" -v y="$(json yaw_mae_deg "$line")" \
      -v dm="$(json distance_mean_cm "$line")" -v ds="$(json distance_std_cm "$line")" \
      -v R="$2" -v P="$3" -v Y="$4" -v DM="$5" -v DS="$6" -v name="$1" 'BEGIN {
    bad = 0
    if (!(r < R)) { print name ": roll MAE " r " not below the paper'"'"'s " R; bad = 1 }
    if (!(p < P)) { print name ": pitch MAE " p " not below the paper'"'"'s " P; bad = 1 }
    if (!(y < Y)) { print name ": yaw MAE " y " not below the paper'"'"'s " Y; bad = 1 }
    e = dm - 20; E = DM - 20; if (e < 0) e = -e; if (E < 0) E = -E
    if (!(e <= E)) { print name ": distance mean " dm " cm farther from 20 cm than the paper'"'"'s " DM; bad = 1 }
    if (!(ds <= DS)) { print name ": distance std " ds " cm above the paper'"'"'s " DS; bad = 1 }
    if (r + 0 <= 0 || dm + 0 <= 0) { print name ": implausible zero figures"; bad = 1 }
    exit bad }'
  grep -q "better than the paper on every figure: yes" <<< "$out" || { echo "eval does not say it beats the paper"; exit 1; }
  echo "$line" > "$BATH_WORK_DIR/eval_$1.json"
}
check static-box 0.673 0.767 0.537 20.18 1.055
check moving-box 0.721 1.01 0.284 19.79 0.872

# Both evaluations are sessions 1 and 2, ended, with 60 x 16 samples each.
list=$("$BATH_CLI" sessions --db "$db")
echo "$list"
grep -Eq '^1 .* static-box +sim:box-static +none +960 +2  completed$' <<< "$list" || { echo "session 1 not listed as expected"; exit 1; }
grep -Eq '^2 .* moving-box +sim:box-moving +none +960 +2  completed$' <<< "$list" || { echo "session 2 not listed as expected"; exit 1; }

# The report recomputes Table I from the database: the same figures as eval printed.
csv="$BATH_WORK_DIR/eval_session2.csv"
rep=$("$BATH_CLI" report --session 2 --db "$db" --csv "$csv")
echo "$rep"
rline=$(tail -1 <<< "$rep")
eline=$(cat "$BATH_WORK_DIR/eval_moving-box.json")
for key in roll_mae_deg pitch_mae_deg yaw_mae_deg distance_mean_cm distance_std_cm; do
  [[ $(json "$key" "$rline") == $(json "$key" "$eline") ]] || { echo "report $key $(json "$key" "$rline") != eval's $(json "$key" "$eline")"; exit 1; }
done
grep -q "paper (Table I)" <<< "$rep" || { echo "report does not show the paper's row"; exit 1; }
rows=$(($(wc -l < "$csv") - 1))
[[ $rows -eq 960 ]] || { echo "expected 960 CSV rows, got $rows"; exit 1; }
[[ $(head -1 "$csv" | tr ',' '\n' | wc -l) -eq 37 ]] || { echo "CSV header has not 37 columns"; exit 1; }
[[ $(head -1 "$csv") == *",cycle_ms,latency_ms" ]] || { echo "CSV header does not end with the timing columns"; exit 1; }

# A recording killed with SIGKILL mid-run: the session is there without an end, with the samples
# committed up to about the kill, and it still reports.
"$BATH_CLI" eval --experiment moving-box --frames 100000 --record-db "$db" > /dev/null &
pid=$!
# Killed once its first samples are committed (start-up takes a while on a loaded machine), plus a
# second of recording.
for _ in $(seq 120); do
  sleep 0.5
  n=$("$BATH_CLI" sessions --db "$db" | awk '$1 == 3 { print $7 }')
  [[ -n "$n" && "$n" -gt 0 ]] && break
done
sleep 1
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
list=$("$BATH_CLI" sessions --db "$db")
echo "$list"
killed=$(grep -E '^3 ' <<< "$list") || { echo "the killed session 3 is not listed"; exit 1; }
read -r _ _ ended _ _ _ samples events _ <<< "$killed"
[[ "$ended" == "-" ]] || { echo "the killed session has an end: $killed"; exit 1; }
[[ $samples -gt 0 && $events -eq 1 ]] || { echo "the killed session lost its samples or start event: $killed"; exit 1; }
"$BATH_CLI" report --session 3 --db "$db" | grep -q "ended never" || { echo "report of the killed session"; exit 1; }
if command -v sqlite3 > /dev/null; then
  [[ $(sqlite3 "$db" "PRAGMA integrity_check") == ok ]] || { echo "integrity_check failed after kill -9"; exit 1; }
fi

# Bad input: one line naming the argument, exit code 2.
expect_fail() {
  local want="$1"; shift
  set +e; err=$("$BATH_CLI" "$@" 2>&1 >/dev/null); rc=$?; set -e
  [[ $rc -eq 2 ]] || { echo "'$*' exited $rc, not 2"; exit 1; }
  [[ $(wc -l <<< "$err") -eq 1 && "$err" == *"$want"* ]] || { echo "'$*': unexpected message: $err"; exit 1; }
}
expect_fail "--experiment" eval --experiment person
expect_fail "--frames" eval --experiment static-box --frames 0
expect_fail "--session" report --session 99 --db "$db"
expect_fail "no such file" report --session 1 --db "$BATH_WORK_DIR/missing.db"
expect_fail "no such file" sessions --db "$BATH_WORK_DIR/missing.db"
echo "eval.sh: ok"
