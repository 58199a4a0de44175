// The paper's Table I evaluation: how far the reference tool pose fitted along the path is from the
// ground truth, as mean absolute roll/pitch/yaw errors (degrees) and the end-effector-surface
// distance (cm), each with its standard deviation. Used by `bathassist-cli eval` on simulated
// frames and by `bathassist-cli report` on recorded sessions, so both compute the same numbers.
//
// Conventions (the paper's figures 5-6 plot the Euler angles, in the robot base frame, of the
// object's rotations, of the reference orientation and of the executed end-effector orientation):
//   * the tool frame is toolFrame(n, t) of engine/pose.h: z = -n (towards the surface), x = the path
//     tangent t, y = z x x; both frames are expressed in the same frame (camera or robot base);
//   * roll, pitch, yaw are its Z-Y-X Euler angles: R = Rz(yaw) * Ry(pitch) * Rx(roll), so yaw turns
//     about the frame's z axis, pitch about the new y and roll about the newest x;
//   * the truth is the object's own frame, never a quantity the reference computed: on a rigid face
//     (the box) z = -(the face's normal) and x = the direction the path heads on the face itself,
//     i.e. the canonical heading (dx, dy) carried by the face's own edges and size:
//     t = width·dx·edge_x + height·dy·edge_y (ObjectFace). A map that does not turn, stretch or
//     place the path with the object shows as yaw; a tilted normal as roll and pitch;
//   * on a surface without an object frame (the simulated back, a real camera) only the normal is
//     known: the truth frame then borrows the judged pose's own tangent and the yaw is not judged
//     (reported as n/a, never as 0);
//   * an error is the rotation from the truth frame to the judged one, as Z-Y-X angles about the
//     truth frame's own axes (errorAngles), taken absolute: the paper's "MAE of the object's
//     rotations w.r.t. the reference" for the small errors of a face turned by at most 15°, and still
//     meaningful on a steep flank (differences of base-frame Euler angles are not, see add());
//     the normal error is the angle between the two z axes (percentiles in normal_error_deg);
//   * the distance is, for the reference, the perpendicular distance of the tool point from the true
//     surface plane, and for the executed pose what the range finder along the tool axis read (the
//     paper's HC-SR04 on the Katana's end effector, Fig. 7).
#pragma once

#include "engine/depth_frame.h"
#include "engine/surface_pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bath {

struct RollPitchYaw {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

// Z-Y-X Euler angles of a rotation matrix (see the file comment); pitch in [-90°, 90°].
RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& rotation);
// a - b wrapped to (-pi, pi].
double angleDifference_rad(double a_rad, double b_rad);
// The error of `judged` against `truth`: the Z-Y-X angles of truth^T * judged, i.e. about the
// truth frame's own x (roll), y (pitch) and z (yaw, about the normal) axes.
RollPitchYaw errorAngles(const Eigen::Matrix3d& judged, const Eigen::Matrix3d& truth);

// Mean and sample standard deviation of a series, accumulated without storing it (Welford).
struct MeanStd {
  long count = 0;
  double mean = 0.0;
  double m2 = 0.0;  // sum of squared deviations from the running mean

  void add(double x);
  // Sample standard deviation (n - 1); 0 for fewer than two values.
  double stddev() const;
};

struct TableOneRow {
  MeanStd roll_abs_deg;
  MeanStd pitch_abs_deg;
  MeanStd yaw_abs_deg;  // only samples whose truth had the object's in-plane axis
  MeanStd distance_cm;  // only samples with a known distance
  std::vector<float> normal_error_deg;  // angle between the tool z axes, every sample
  long samples() const { return roll_abs_deg.count; }
  bool yawJudged() const { return yaw_abs_deg.count > 0; }
  // Quantile q in [0, 1] of the normal errors (nearest rank); NaN without samples.
  double normalErrorQuantile_deg(double q) const;
};

// A rigid object's face as the truth knows it (camera or base frame): its normal towards the
// camera, its edges along the canonical x and y axes and its size along them.
struct ObjectFace {
  Eigen::Vector3d normal = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d edge_x = Eigen::Vector3d::UnitX();
  Eigen::Vector3d edge_y = Eigen::Vector3d::UnitY();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double width_m = 0.0, height_m = 0.0;
};
// The face of a frame's object (FrameTruth::object_pose: normal -R.col(2), edges R.col(0), R.col(1)),
// carried into the base frame by `camera_to_base`; nullopt when the frame knows no object face.
std::optional<ObjectFace> objectFace(const FrameTruth& truth,
                                     const Eigen::Isometry3d& camera_to_base = Eigen::Isometry3d::Identity());

// The numbers the paper reports (method.md), for printing beside ours.
struct PaperTableOneRow {
  const char* experiment;  // "static-box", "moving-box"
  double roll_mae_deg, roll_std_deg;
  double pitch_mae_deg, pitch_std_deg;
  double yaw_mae_deg, yaw_std_deg;
  double distance_mean_cm, distance_std_cm;
};
// Null for an experiment the paper did not tabulate.
const PaperTableOneRow* paperTableOne(const std::string& experiment);

class TableOne {
 public:
  // The object's own frame at canonical heading `canonical_direction` (see the file comment).
  static Eigen::Vector3d faceTangent(const ObjectFace& face, const Eigen::Vector2d& canonical_direction);
  static Eigen::Matrix3d objectTruthFrame(const ObjectFace& face, const Eigen::Vector2d& canonical_direction);
  // The truth frame where only the true normal is known: it keeps the judged frame's tangent
  // (column 0), so it judges the normal only; add() must then be told not to judge the yaw.
  static Eigen::Matrix3d normalOnlyTruthFrame(const Eigen::Vector3d& true_normal, const Eigen::Matrix3d& judged);
  // Perpendicular distance of `tool_position` from the plane through `surface_point` with normal
  // `surface_normal`; positive on the side the normal points to (the camera's side).
  static double surfaceDistance_m(const Eigen::Vector3d& tool_position, const Eigen::Vector3d& surface_point,
                                  const Eigen::Vector3d& surface_normal);

  // One comparison. `distance_m` may be NaN (no range reading): it then counts for the angles only.
  // `judge_yaw` false (a normal-only truth): the yaw column skips it.
  void add(const Eigen::Matrix3d& judged, const Eigen::Matrix3d& truth, double distance_m, bool judge_yaw = true);
  // A fitted pose (camera frame) against the object's face at the pose's canonical heading; the
  // distance is the pose's from the face plane. Invalid poses are not compared (they were never
  // sent): returns false for them.
  bool addPose(const SurfacePose& reference, const ObjectFace& face, const Eigen::Vector2d& canonical_direction);
  // A fitted pose against the true normal and surface point under its pixel only (no object frame).
  bool addPoseNormalOnly(const SurfacePose& reference, const Eigen::Vector3d& true_normal,
                         const Eigen::Vector3d& true_point);

  const TableOneRow& row() const { return row_; }
  void clear() { row_ = {}; }

  // The table in the paper's layout ("MAE ± std"), with the paper's row under ours when given; a
  // column nothing was judged in says n/a. formatRow() is one line of it without the header.
  static std::string format(const std::string& label, const TableOneRow& row, const PaperTableOneRow* paper);
  static std::string formatHeader();
  static std::string formatRow(const std::string& label, const TableOneRow& row);
  static std::string formatPaperRow(const PaperTableOneRow& paper);
  // One JSON object's fields (no braces): roll_mae_deg, ..., p50/p95/max of the normal error.
  static std::string jsonFields(const TableOneRow& row);
  // True when every one of our figures is at least as good as the paper's: smaller angle MAEs, and a
  // distance whose mean is as close to the stand-off and whose spread is no larger.
  static bool beatsPaper(const TableOneRow& row, const PaperTableOneRow& paper, double standoff_cm);
  // The angle columns alone (a reference row's distance is its stand-off by construction).
  static bool anglesBeatPaper(const TableOneRow& row, const PaperTableOneRow& paper);

 private:
  TableOneRow row_;
};

}  // namespace bath
