// The paper's Table I evaluation: how far the reference tool pose fitted along the path is from the
// ground truth, as mean absolute roll/pitch/yaw errors (degrees) and the end-effector-surface
// distance (cm), each with its standard deviation. Used by `bathassist-cli eval` on simulated
// frames and by `bathassist-cli report` on recorded sessions, so both compute the same numbers.
//
// Conventions (the paper's figures 5-6 plot the Euler angles of the tool frame):
//   * the tool frame is toolFrame(n, t) of engine/pose.h: z = -n (towards the surface), x = the path
//     tangent t, y = z x x; both frames are expressed in the same frame (camera or robot base);
//   * roll, pitch, yaw are its Z-Y-X Euler angles: R = Rz(yaw) * Ry(pitch) * Rx(roll), so yaw turns
//     about the frame's z axis, pitch about the new y and roll about the newest x;
//   * the truth frame is toolFrame(true normal, the reference's own tangent): the tangent is a
//     choice of the path, not something perception can get wrong, so only the normal is judged;
//   * an error is the difference of the two frames' angles, wrapped to (-180°, 180°], taken absolute;
//   * the distance is the perpendicular distance of the tool point from the true surface plane
//     (what a range finder along the tool axis reads when the tool faces the surface).
#pragma once

#include "engine/surface_pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>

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
  MeanStd yaw_abs_deg;
  MeanStd distance_cm;  // only samples with a known distance
  long samples() const { return roll_abs_deg.count; }
};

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
  // The truth frame for a reference frame: the true normal with the reference's tangent (column 0).
  static Eigen::Matrix3d truthFrame(const Eigen::Vector3d& true_normal, const Eigen::Matrix3d& reference);
  // Perpendicular distance of `tool_position` from the plane through `surface_point` with normal
  // `surface_normal`; positive on the side the normal points to (the camera's side).
  static double surfaceDistance_m(const Eigen::Vector3d& tool_position, const Eigen::Vector3d& surface_point,
                                  const Eigen::Vector3d& surface_normal);

  // One comparison. `distance_m` may be NaN (no range reading): it then counts for the angles only.
  void add(const Eigen::Matrix3d& reference, const Eigen::Matrix3d& truth, double distance_m);
  // A fitted pose (camera frame) against the true normal and true surface point under its pixel.
  // Invalid poses are not compared (they were never sent): returns false for them.
  bool addPose(const SurfacePose& reference, const Eigen::Vector3d& true_normal, const Eigen::Vector3d& true_point);

  const TableOneRow& row() const { return row_; }
  void clear() { row_ = {}; }

  // The table in the paper's layout ("MAE ± std"), with the paper's row under ours when given.
  static std::string format(const std::string& label, const TableOneRow& row, const PaperTableOneRow* paper);
  // True when every one of our figures is at least as good as the paper's: smaller angle MAEs, and a
  // distance whose mean is as close to the stand-off and whose spread is no larger.
  static bool beatsPaper(const TableOneRow& row, const PaperTableOneRow& paper, double standoff_cm);

 private:
  TableOneRow row_;
};

}  // namespace bath
