#!/usr/bin/env bash
# bathassist-cli record: every kind of source into the own format, replay of a recording is
# identical, bad input gives a one-line error naming the path and a non-zero exit.
set -u
CLI=${BATH_CLI:?} DATA=${BATH_SHARED_DATA_DIR:?} WORK=${BATH_WORK_DIR:?}/record
rm -rf "$WORK" && mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
frames_in() { grep -c '^frame ' "$1/manifest.txt"; }

# Simulated sources, each with its ground-truth pose when it has one.
for spec in sim:box-static sim:box-moving sim:back; do
  out="$WORK/${spec#sim:}"
  msg=$("$CLI" record --camera "$spec" --frames 4 --out "$out" 2>&1) || fail "$spec: $msg"
  [[ "$msg" == *"recorded 4 of 4 frames"* ]] || fail "$spec: unexpected report: $msg"
  [[ -f "$out/manifest.txt" && $(frames_in "$out") -eq 4 ]] || fail "$spec: manifest does not list 4 frames"
  grep -q '^dropped ' "$out/manifest.txt" || fail "$spec: no dropped count in the manifest"
  [[ $(stat -c %s "$out/depth_000003.f32") -eq $((512 * 424 * 4)) ]] || fail "$spec: wrong frame file size"
done
grep -q ' pose ' "$WORK/box-moving/manifest.txt" || fail "box-moving: ground-truth pose not recorded"

# --clean: the exact geometry, so the centre pixel of the static box is exactly 1 m (float 1.0 = 0000803f).
"$CLI" record --camera sim:box-static --frames 1 --clean --out "$WORK/clean" >/dev/null 2>&1 || fail "clean: record failed"
centre=$(( (212 * 512 + 256) * 4 ))
[[ $(od -An -tx1 -j $centre -N4 "$WORK/clean/depth_000000.f32" | tr -d ' ') == "0000803f" ]] || fail "clean: centre pixel is not 1.0 m"

# Recorded sources: the PCL grabber TIFF folder (3 frames) and a PCD file.
msg=$("$CLI" record --camera "seq:$DATA/pcl_grabber_boxes" --frames 3 --fast --out "$WORK/boxes" 2>&1) || fail "seq tiff: $msg"
[[ $(frames_in "$WORK/boxes") -eq 3 ]] || fail "seq tiff: expected 3 frames"
grep -q '^width 640' "$WORK/boxes/manifest.txt" || fail "seq tiff: width not 640"
grep -q '^fx 525' "$WORK/boxes/manifest.txt" || fail "seq tiff: fx not 525"
msg=$("$CLI" record --camera "pcd:$DATA/pcl_people/five_people.pcd" --frames 2 --loop --fast --out "$WORK/people" 2>&1) \
  || fail "pcd: $msg"
[[ $(frames_in "$WORK/people") -eq 2 ]] || fail "pcd: expected 2 frames"
# A folder of PCD clouds from one camera plays as one sequence with one set of intrinsics.
msg=$("$CLI" record --camera "seq:$DATA/pcl_people" --frames 2 --fast --out "$WORK/people-dir" 2>&1) || fail "pcd folder: $msg"
[[ $(frames_in "$WORK/people-dir") -eq 2 ]] || fail "pcd folder: expected 2 frames"
grep -q '^fx 525$' "$WORK/people-dir/manifest.txt" || fail "pcd folder: fitted fx is not 525"
grep -q '^dropped 0$' "$WORK/people-dir/manifest.txt" || fail "pcd folder: frames dropped"

# A recording replayed into a new recording is identical, frame for frame.
msg=$("$CLI" record --camera "seq:$WORK/box-moving" --frames 4 --fast --out "$WORK/replay" 2>&1) || fail "replay: $msg"
for i in 0 1 2 3; do
  cmp -s "$WORK/box-moving/depth_00000$i.f32" "$WORK/replay/depth_00000$i.f32" || fail "replay: frame $i differs"
done
diff <(grep '^frame' "$WORK/box-moving/manifest.txt" | awk '{print $3, $6, $7, $8, $9, $10, $11, $12}') \
     <(grep '^frame' "$WORK/replay/manifest.txt" | awk '{print $3, $6, $7, $8, $9, $10, $11, $12}') >/dev/null \
  || fail "replay: sequence numbers or poses differ"

# Bad input: a clear one-line message naming the path, non-zero exit, never a crash.
expect_error() {  # expect_error WHAT NEEDLE ARGS...
  local what=$1 needle=$2; shift 2
  local out rc
  out=$("$CLI" record "$@" 2>&1); rc=$?
  [[ $rc -ne 0 && $rc -lt 128 ]] || fail "$what: exit code $rc"
  [[ "$out" == *"$needle"* ]] || fail "$what: message lacks '$needle': $out"
  [[ $(printf '%s\n' "$out" | wc -l) -le 2 ]] || fail "$what: more than a short message: $out"
}
expect_error "missing folder" "/nonexistent/seq" --camera seq:/nonexistent/seq --frames 2 --out "$WORK/x1"
mkdir -p "$WORK/cut" && head -c 20000 "$DATA/pcl_grabber_boxes/frame_20121214T142255.814212_depth.tiff" \
  > "$WORK/cut/frame_20121214T142255.814212_depth.tiff" && cp "$DATA/pcl_grabber_boxes/frame_20121214T142255.814212.xml" "$WORK/cut/"
expect_error "truncated tiff" "_depth.tiff" --camera "seq:$WORK/cut" --frames 2 --out "$WORK/x2"
head -c 500000 "$DATA/pcl_people/five_people.pcd" > "$WORK/cut.pcd"
expect_error "truncated pcd" "cut.pcd" --camera "pcd:$WORK/cut.pcd" --frames 2 --out "$WORK/x3"
expect_error "unknown camera" "sim:box-static" --camera webcam --frames 2 --out "$WORK/x4"
expect_error "openni2 without device" "OpenNI2" --camera openni2 --frames 2 --out "$WORK/x5"
expect_error "existing recording" "already holds a recording" --camera sim:box-static --frames 1 --out "$WORK/box-static"
expect_error "bad frame count" "--frames" --camera sim:box-static --frames many --out "$WORK/x6"

if [[ $failures -ne 0 ]]; then echo "$failures failure(s)"; exit 1; fi
echo "record: all checks passed"
