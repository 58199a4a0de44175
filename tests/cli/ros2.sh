#!/usr/bin/env bash
# fit and run over ROS 2 (when the ROS 2 camera peer is built): an independent process publishes a
# recorded frame of the simulated back as sensor_msgs/Image (32FC1) + CameraInfo. fit --camera
# ros2:... gives the poses fit --camera seq:DIR gives on the same frame (within 0.1 deg and 1 mm);
# run --camera ros2:... streams, publishes the plan (path and region) back to the peer, and reports
# its frame-to-pose latency.
set -u
: "${BATH_CLI:?}" "${BATH_WORK_DIR:?}"
peer="$(dirname "$BATH_CLI")/../tests/tools/bath_dds_camera_peer"
if [ ! -x "$peer" ]; then
  echo "no ROS 2 camera peer in this build: nothing to test"
  exit 0
fi
work="$BATH_WORK_DIR/ros2"
rm -rf "$work" && mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# A domain of this test's own (the fault tests use 10..89, the arm tests 100..199, the GUI 200..229).
export ROS_DOMAIN_ID=$((90 + $$ % 10))
"$BATH_CLI" record --camera sim:back --frames 1 --out "$work/back" >/dev/null || fail "record sim:back failed"
"$peer" --domain "$ROS_DOMAIN_ID" --recording "$work/back" --loop --repeat 1 --rate 30 \
  --listen-path --listen-marker >"$work/peer.out" 2>&1 &
peer_pid=$!
trap 'kill "$peer_pid" 2>/dev/null' EXIT

"$BATH_CLI" fit --camera "seq:$work/back" --region preset:back --path sinusoid --out "$work/seq.csv" >/dev/null ||
  fail "fit --camera seq: failed"
"$BATH_CLI" fit --camera ros2:/camera/depth/image_rect_raw --region preset:back --path sinusoid \
  --out "$work/ros2.csv" >/dev/null || fail "fit --camera ros2: failed: $(cat "$work/peer.out")"

# Row by row: the same validity, positions within 1 mm, tool orientations within 0.1 degree.
compare=$(paste -d, "$work/seq.csv" "$work/ros2.csv" | awk -F, 'NR > 1 {
  if ($18 != $36) { bad = 1; print "validity differs at row " NR }
  if ($18 == 1) {
    mm = 1000 * sqrt(($5 - $23)^2 + ($6 - $24)^2 + ($7 - $25)^2)
    # |q1 . q2| / (|q1| |q2|): the CSV rounds the components, so they are normalised first.
    d = ($14 * $32 + $15 * $33 + $16 * $34 + $17 * $35) / sqrt(($14^2 + $15^2 + $16^2 + $17^2) * ($32^2 + $33^2 + $34^2 + $35^2))
    if (d < 0) d = -d; if (d > 1) d = 1
    deg = 2 * atan2(sqrt(1 - d * d), d) * 180 / 3.14159265358979
    if (mm > worst_mm) worst_mm = mm; if (deg > worst_deg) worst_deg = deg; n++
  }
} END {
  printf "%d valid poses compared, worst %.6f mm, %.6f deg\n", n, worst_mm, worst_deg
  exit bad || n < 100 || worst_mm > 1.0 || worst_deg > 0.1
}') || fail "fit over ROS 2 differs from fit on the recording: $compare"
echo "fit over ROS 2 vs seq: $compare"
[ "$(wc -l < "$work/seq.csv")" -eq "$(wc -l < "$work/ros2.csv")" ] || fail "the two fits have different row counts"

# run over ROS 2: streams the routine; the peer hears the path and the region outline.
out=$("$BATH_CLI" run --camera ros2:/camera/depth/image_rect_raw --path sinusoid --duration 10 --no-session 2>"$work/run.err")
rc=$?
[ "$rc" -eq 0 ] || fail "run --camera ros2: exited $rc: $(cat "$work/run.err")"
printf '%s\n' "$out" | grep "frame-to-pose"
json=$(printf '%s\n' "$out" | tail -1)
p99=$(printf '%s' "$json" | sed -n 's/.*"frame_to_pose_p99_ms":\([0-9.]*\).*/\1/p')
[ -n "$p99" ] || fail "run printed no frame_to_pose_p99_ms: $json"
poses=$(printf '%s' "$json" | sed -n 's/.*"poses_sent":\([0-9]*\).*/\1/p')
[ "${poses:-0}" -gt 100 ] || fail "run --camera ros2: sent ${poses:-no} poses"
grep -q "path poses=[1-9][0-9]* frame=base_link" "$work/peer.out" || fail "the peer heard no path: $(cat "$work/peer.out")"
grep -q "marker type=4 action=0 points=[1-9][0-9]* frame=base_link ns=bathassist_region closed=1" "$work/peer.out" ||
  fail "the peer heard no region outline: $(cat "$work/peer.out")"
echo "run --camera ros2: frame-to-pose p99 $p99 ms, load $(cut -d' ' -f1-3 /proc/loadavg)"

[ "$failures" -eq 0 ] || exit 1
echo "ros2: all checks passed"
