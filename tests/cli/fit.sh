#!/usr/bin/env bash
# bathassist-cli fit: the sinusoid on the real box face gives valid, consistent poses for the whole
# path; bad arguments give one clear line and exit code 2.
set -euo pipefail
: "${BATH_CLI:?}" "${BATH_SHARED_DATA_DIR:?}" "${BATH_WORK_DIR:?}"
mkdir -p "$BATH_WORK_DIR"
out="$BATH_WORK_DIR/fit_boxes.csv"
boxes="$BATH_SHARED_DATA_DIR/pcl_grabber_boxes"

"$BATH_CLI" fit --camera "seq:$boxes" --region rect:165,175,355,290 --path sinusoid --frames 3 \
  --out "$out"

header=$(head -1 "$out")
[[ "$header" == "frame,index,u,v,x,y,z,nx,ny,nz,tx,ty,tz,qx,qy,qz,qw,valid" ]] || { echo "bad header: $header"; exit 1; }
rows=$(($(wc -l < "$out") - 1))
[[ $rows -eq 768 ]] || { echo "expected 3 x 256 rows, got $rows"; exit 1; }

# Every pose valid; n and t unit and orthogonal; n towards the camera; the quaternion's z axis is -n;
# and every normal within 2 degrees of its frame's average normal (the face is one plane).
awk -F, 'NR > 1 {
  if ($18 != 1) { print "invalid pose at frame " $1 " index " $2; bad = 1 }
  nn = sqrt($8*$8 + $9*$9 + $10*$10); tt = sqrt($11*$11 + $12*$12 + $13*$13)
  if (nn < 0.999999 || nn > 1.000001 || tt < 0.999999 || tt > 1.000001) { print "not unit at row " NR; bad = 1 }
  if (($8*$11 + $9*$12 + $10*$13)^2 > 1e-12) { print "n and t not orthogonal at row " NR; bad = 1 }
  if ($8*$5 + $9*$6 + $10*$7 >= 0) { print "normal points away from the camera at row " NR; bad = 1 }
  x = $14; y = $15; z = $16; w = $17
  zx = 2*(x*z + w*y); zy = 2*(y*z - w*x); zz = 1 - 2*(x*x + y*y)
  if ((zx + $8)^2 + (zy + $9)^2 + (zz + $10)^2 > 1e-10) { print "tool z is not -n at row " NR; bad = 1 }
  f = $1; sx[f] += $8; sy[f] += $9; sz[f] += $10; n[NR] = $8 " " $9 " " $10; fr[NR] = f
}
END {
  for (r in n) {
    split(n[r], v, " "); f = fr[r]; m = sqrt(sx[f]^2 + sy[f]^2 + sz[f]^2)
    c = (v[1]*sx[f] + v[2]*sy[f] + v[3]*sz[f]) / m
    if (c < cos(2 * 3.14159265 / 180)) { print "normal more than 2 deg off the face at row " r; bad = 1 }
  }
  exit bad
}' "$out"

# The cylinder map: the helix on the simulated limb has its poses (a few may fall on the sensor's
# grazing holes), and the flat box face is refused with the reason.
cyl="$BATH_WORK_DIR/fit_cylinder.csv"
"$BATH_CLI" fit --camera sim:cylinder --region box:-0.3,0.3,-0.2,0.2,0.5,1.3 --path helix --map-shape cylinder \
  --frames 2 --out "$cyl" >/dev/null
awk -F, 'NR > 1 { n++; if ($18 == 1) v++ } END { if (v < 0.95 * n) { print "cylinder: only " v " of " n " valid"; exit 1 } }' "$cyl"
msg=$("$BATH_CLI" fit --camera "seq:$boxes" --region rect:165,175,355,290 --path helix --map-shape cylinder \
  --frames 1 --out "$cyl" 2>&1)
[[ "$msg" == *"not cylinder-like"* && "$msg" == *"0 of 256 valid"* ]] || { echo "box face not refused by the cylinder map: $msg"; exit 1; }

# fit --routine gives each step its own map, as the engine does: a step whose body region is an arm
# gets the cylinder map (the box face is refused by it), the other step the rows map (valid poses);
# --map-shape given applies to every step.
cat > "$BATH_WORK_DIR/fit_two_maps.json" <<'JSON'
{"format": "bathassist-routine", "schema_version": 3, "steps": [
  {"name": "face", "region": {"spec": "rect:165,175,355,290"}, "path": {"name": "sinusoid"}},
  {"name": "as an arm", "region": {"spec": "rect:165,175,355,290", "body": "arm"}, "path": {"name": "helix"}}]}
JSON
msg=$("$BATH_CLI" fit --camera "seq:$boxes" --routine "$BATH_WORK_DIR/fit_two_maps.json" --points 40 --out "$cyl" 2>&1)
[[ "$msg" == *"step 2, frame 0: not cylinder-like"* ]] || { echo "fit --routine: the arm step did not get the cylinder map: $msg"; exit 1; }
[ "$(awk -F, 'NR > 1 && $NF == 1 { n[$1]++ } END { print n[1] + 0, n[2] + 0 }' "$cyl")" = "40 0" ] ||
  { echo "fit --routine: valid poses per step not 40 (rows) and 0 (cylinder): $(awk -F, 'NR > 1 && $NF == 1 { n[$1]++ } END { print n[1] + 0, n[2] + 0 }' "$cyl")"; exit 1; }
"$BATH_CLI" fit --camera "seq:$boxes" --routine "$BATH_WORK_DIR/fit_two_maps.json" --points 40 --map-shape rows --out "$cyl" >/dev/null 2>&1
[ "$(awk -F, 'NR > 1 && $NF == 1 { n[$1]++ } END { print n[1] + 0, n[2] + 0 }' "$cyl")" = "40 40" ] ||
  { echo "fit --routine --map-shape rows: not every step on the rows map"; exit 1; }

# Bad input: exit code 2 and a single line naming the argument.
check_error() {
  local expect="$1"; shift
  set +e
  msg=$("$BATH_CLI" fit "$@" 2>&1 >/dev/null)
  rc=$?
  set -e
  [[ $rc -eq 2 ]] || { echo "expected exit 2 for: $*; got $rc"; exit 1; }
  [[ $(printf '%s\n' "$msg" | wc -l) -eq 1 ]] || { echo "expected one line for: $*; got: $msg"; exit 1; }
  [[ "$msg" == *"$expect"* ]] || { echo "message for $* does not name $expect: $msg"; exit 1; }
}
check_error "--region" --camera "seq:$boxes" --region rect:1,2,3 --path sinusoid --out "$out"
check_error "--path" --camera "seq:$boxes" --region rect:165,175,355,290 --path nowhere --out "$out"
check_error "--camera" --camera nothing:here --region rect:165,175,355,290 --path sinusoid --out "$out"
check_error "--out" --camera "seq:$boxes" --region rect:165,175,355,290 --path sinusoid
check_error "mask:" --camera "seq:$boxes" --region mask:/nonexistent.png --path sinusoid --out "$out"
echo "fit: all checks passed"
