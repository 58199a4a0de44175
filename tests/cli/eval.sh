#!/usr/bin/env bash
# bathassist-cli eval / report / sessions: both Table I experiments, reference and executed rows, on
# a short run (against the box's own frame); a recorded evaluation reports the same figures from the
# database; bad arguments give one clear line and exit code 2.
set -euo pipefail
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}" "${BATH_SHARED_DATA_DIR:?}"
mkdir -p "$BATH_WORK_DIR"
db="$BATH_WORK_DIR/eval_sessions.db"
rm -f "$db" "$db-wal" "$db-shm"

# json KEY LINE: the number of KEY in a flat JSON line.
json() { sed -n "s/.*\"$1\":\([-0-9.e+]*\).*/\1/p" <<< "$2"; }

# check EXPERIMENT ROLL PITCH YAW: the reference row's angles against bounds (the paper's, or what
# we measure where we do not beat it), and the executed row: a real engine + simulated arm run whose
# range finder reads the 20 cm stand-off within 1 cm, its spread no larger than the paper's 1.055 cm.
check() {
  local out ref exe
  out=$("$BATH_CLI" eval --experiment "$1" --frames 60 --seed 3 --executed-s 8 --record-db "$db")
  echo "$out"
  ref=$(grep '^{"experiment":"'"$1"'","row":"reference",' <<< "$out") || { echo "no reference JSON line"; exit 1; }
  exe=$(grep '^{"experiment":"'"$1"'","row":"executed",' <<< "$out") || { echo "no executed JSON line"; exit 1; }
  [[ $(tail -1 <<< "$out") == "$exe" ]] || { echo "the executed JSON is not the last line"; exit 1; }
  [[ $(json frames "$ref") == 60 ]] || { echo "frames not 60 in $ref"; exit 1; }
  awk -v r="$(json roll_mae_deg "$ref")" -v p="$(json pitch_mae_deg "$ref")" -v y="$(json yaw_mae_deg "$ref")" \
      -v dm="$(json distance_mean_cm "$exe")" -v ds="$(json distance_std_cm "$exe")" -v n="$(json frames "$exe")" \
      -v R="$2" -v P="$3" -v Y="$4" -v name="$1" 'BEGIN {
    bad = 0
    if (!(r < R)) { print name ": reference roll MAE " r " not below " R; bad = 1 }
    if (!(p < P)) { print name ": reference pitch MAE " p " not below " P; bad = 1 }
    if (!(y < Y)) { print name ": reference yaw MAE " y " not below " Y; bad = 1 }
    # The yaw is judged against the box itself now: exactly 0 would mean the check cannot fail.
    if (!(y > 0.02)) { print name ": reference yaw MAE " y " implausibly small"; bad = 1 }
    e = dm - 20; if (e < 0) e = -e
    if (!(e <= 1.0)) { print name ": executed distance mean " dm " cm not within 1 cm of 20 cm"; bad = 1 }
    if (!(ds <= 1.055)) { print name ": executed distance std " ds " cm above the paper'"'"'s 1.055"; bad = 1 }
    if (!(n > 200)) { print name ": only " n " executed cycles judged"; bad = 1 }
    exit bad }'
  echo "$ref" > "$BATH_WORK_DIR/eval_$1.ref.json"
  echo "$exe" > "$BATH_WORK_DIR/eval_$1.exe.json"
}
# The reference beats the paper on every angle of both experiments, the moving box's yaw included
# now that the map is the face's own plane (the image-space map gave about 0.45° against 0.284°).
check static-box 0.673 0.767 0.537
check moving-box 0.721 1.01 0.284
# The executed tool holds the face's x axis (the paper's frame): its yaw follows the box below the
# paper's moving-box 0.284° (0.355° over 42 s with the first-order target smoothing's lag); along
# the path it turned at each crest of the sinusoid (22-27° before).
for name in static-box moving-box; do
  y=$(json yaw_mae_deg "$(cat "$BATH_WORK_DIR/eval_$name.exe.json")")
  awk -v y="$y" -v n="$name" 'BEGIN { if (!(y < 0.284)) { print n ": executed yaw MAE " y " not below 0.284 deg"; exit 1 } }'
done
# The image map against the face's plane map: the same run shows the perspective error as yaw, so
# the column can fail.
aff=$("$BATH_CLI" eval --experiment moving-box --frames 60 --seed 3 --executed-s 0 --map principal-axis | grep '"row":"reference"')
awk -v y="$(json yaw_mae_deg "$aff")" -v p="$(json yaw_mae_deg "$(cat "$BATH_WORK_DIR/eval_moving-box.ref.json")")" 'BEGIN {
  if (!(y > p + 0.1)) { print "principal-axis map yaw " y " not above the plane map'"'"'s " p; exit 1 } }'

# The real box (the PCL grabber frames): the reference row against each frame's whole-face PCA.
real=$("$BATH_CLI" eval --experiment real-box --camera "seq:$BATH_SHARED_DATA_DIR/pcl_grabber_boxes")
echo "$real"
rb=$(grep '^{"experiment":"real-box","row":"reference",' <<< "$real") || { echo "no real-box JSON line"; exit 1; }
[[ $(json frames "$rb") == 3 ]] || { echo "real-box: not 3 frames in $rb"; exit 1; }
awk -v r="$(json roll_mae_deg "$rb")" -v p="$(json pitch_mae_deg "$rb")" -v y="$(json yaw_mae_deg "$rb")" 'BEGIN {
  if (!(r > 0 && r < 3 && p > 0 && p < 3 && y > 0 && y < 3)) { print "real-box angles out of bounds: " r " " p " " y; exit 1 } }'

# Both evaluations are sessions 1 and 2, ended, with 60 x 16 reference samples plus the executed cycles.
list=$("$BATH_CLI" sessions --db "$db")
echo "$list"
grep -Eq '^1 .* static-box +sim:box-static +sim +[0-9]+ +2  completed$' <<< "$list" || { echo "session 1 not listed as expected"; exit 1; }
grep -Eq '^2 .* moving-box +sim:box-moving +sim +[0-9]+ +2  completed$' <<< "$list" || { echo "session 2 not listed as expected"; exit 1; }

# The report recomputes both rows from the database: the same figures as eval printed.
csv="$BATH_WORK_DIR/eval_session2.csv"
rep=$("$BATH_CLI" report --session 2 --db "$db" --csv "$csv")
echo "$rep"
for row in reference executed; do
  rline=$(grep '"row":"'$row'"' <<< "$rep") || { echo "report has no $row row"; exit 1; }
  [[ $row == reference ]] && eline=$(cat "$BATH_WORK_DIR/eval_moving-box.ref.json") || eline=$(cat "$BATH_WORK_DIR/eval_moving-box.exe.json")
  for key in roll_mae_deg pitch_mae_deg yaw_mae_deg distance_mean_cm distance_std_cm; do
    [[ $(json "$key" "$rline") == $(json "$key" "$eline") ]] || { echo "report $row $key $(json "$key" "$rline") != eval's $(json "$key" "$eline")"; exit 1; }
  done
done
grep -q "paper (Table I)" <<< "$rep" || { echo "report does not show the paper's row"; exit 1; }
rows=$(($(wc -l < "$csv") - 1))
want=$((960 + $(json frames "$(cat "$BATH_WORK_DIR/eval_moving-box.exe.json")")))
[[ $rows -eq $want ]] || { echo "expected $want CSV rows, got $rows"; exit 1; }
[[ $(head -1 "$csv" | tr ',' '\n' | wc -l) -eq 43 ]] || { echo "CSV header has not 43 columns"; exit 1; }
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
expect_fail "--arm-lag-s" eval --experiment static-box --arm-lag-s 0
expect_fail "--executed-s" eval --experiment static-box --executed-s -1
expect_fail "--camera" eval --experiment static-box --camera sim:back
expect_fail "--executed-s" eval --experiment real-box --executed-s 5
expect_fail "--map" eval --experiment back --map plane
expect_fail "--heading" eval --experiment static-box --heading sideways
expect_fail "--camera" eval --experiment real-box --camera "seq:$BATH_WORK_DIR/no-such-folder"
expect_fail "--session" report --session 99 --db "$db"
expect_fail "no such file" report --session 1 --db "$BATH_WORK_DIR/missing.db"
expect_fail "no such file" sessions --db "$BATH_WORK_DIR/missing.db"
echo "eval.sh: ok"
