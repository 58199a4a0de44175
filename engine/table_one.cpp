#include "engine/table_one.h"

#include "engine/pose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace bath {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// method.md, Table I.
constexpr PaperTableOneRow kPaperRows[] = {
    {"static-box", 0.673, 0.443, 0.767, 0.553, 0.537, 0.408, 20.18, 1.055},
    {"moving-box", 0.721, 0.551, 1.01, 0.711, 0.284, 0.212, 19.79, 0.872},
};

}  // namespace

RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& r) {
  RollPitchYaw out;
  // Clamped: a rotation matrix off by rounding must not turn asin into NaN at the poles.
  const double s = std::clamp(-r(2, 0), -1.0, 1.0);
  out.pitch_rad = std::asin(s);
  if (std::abs(s) < 1.0 - 1e-12) {
    out.roll_rad = std::atan2(r(2, 1), r(2, 2));
    out.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Gimbal lock: only yaw - roll (or yaw + roll) is defined; put it all in yaw.
    out.roll_rad = 0.0;
    out.yaw_rad = std::atan2(-r(0, 1), r(1, 1));
  }
  return out;
}

double angleDifference_rad(double a_rad, double b_rad) {
  const double d = std::remainder(a_rad - b_rad, 2.0 * std::numbers::pi);
  return d <= -std::numbers::pi ? d + 2.0 * std::numbers::pi : d;
}

void MeanStd::add(double x) {
  ++count;
  const double delta = x - mean;
  mean += delta / static_cast<double>(count);
  m2 += delta * (x - mean);
}

double MeanStd::stddev() const { return count > 1 ? std::sqrt(m2 / static_cast<double>(count - 1)) : 0.0; }

const PaperTableOneRow* paperTableOne(const std::string& experiment) {
  for (const auto& row : kPaperRows)
    if (experiment == row.experiment) return &row;
  return nullptr;
}

Eigen::Matrix3d TableOne::truthFrame(const Eigen::Vector3d& true_normal, const Eigen::Matrix3d& reference) {
  return toolFrame(true_normal, reference.col(0));
}

double TableOne::surfaceDistance_m(const Eigen::Vector3d& tool_position, const Eigen::Vector3d& surface_point,
                                   const Eigen::Vector3d& surface_normal) {
  return surface_normal.normalized().dot(tool_position - surface_point);
}

void TableOne::add(const Eigen::Matrix3d& reference, const Eigen::Matrix3d& truth, double distance_m) {
  const RollPitchYaw a = rollPitchYaw(reference);
  const RollPitchYaw b = rollPitchYaw(truth);
  row_.roll_abs_deg.add(std::abs(angleDifference_rad(a.roll_rad, b.roll_rad)) * kDegPerRad);
  row_.pitch_abs_deg.add(std::abs(angleDifference_rad(a.pitch_rad, b.pitch_rad)) * kDegPerRad);
  row_.yaw_abs_deg.add(std::abs(angleDifference_rad(a.yaw_rad, b.yaw_rad)) * kDegPerRad);
  if (std::isfinite(distance_m)) row_.distance_cm.add(distance_m * 100.0);
}

bool TableOne::addPose(const SurfacePose& reference, const Eigen::Vector3d& true_normal,
                       const Eigen::Vector3d& true_point) {
  if (!reference.valid() || !true_normal.allFinite() || !true_point.allFinite()) return false;
  const Eigen::Matrix3d ref = reference.tool_cam.rotation();
  add(ref, truthFrame(true_normal, ref), surfaceDistance_m(reference.tool_cam.position, true_point, true_normal));
  return true;
}

std::string TableOne::format(const std::string& label, const TableOneRow& row, const PaperTableOneRow* paper) {
  char line[256];
  std::string out;
  std::snprintf(line, sizeof line, "%-22s %-17s %-17s %-17s %-17s %s\n", "", "roll (deg)", "pitch (deg)", "yaw (deg)",
                "distance (cm)", "samples");
  out += line;
  std::snprintf(line, sizeof line, "%-22s %6.3f ± %-8.3f %6.3f ± %-8.3f %6.3f ± %-8.3f %6.2f ± %-8.3f %ld\n",
                label.c_str(), row.roll_abs_deg.mean, row.roll_abs_deg.stddev(), row.pitch_abs_deg.mean,
                row.pitch_abs_deg.stddev(), row.yaw_abs_deg.mean, row.yaw_abs_deg.stddev(), row.distance_cm.mean,
                row.distance_cm.stddev(), row.samples());
  out += line;
  if (paper) {
    std::snprintf(line, sizeof line, "%-22s %6.3f ± %-8.3f %6.3f ± %-8.3f %6.3f ± %-8.3f %6.2f ± %-8.3f\n",
                  "paper (Table I)", paper->roll_mae_deg, paper->roll_std_deg, paper->pitch_mae_deg,
                  paper->pitch_std_deg, paper->yaw_mae_deg, paper->yaw_std_deg, paper->distance_mean_cm,
                  paper->distance_std_cm);
    out += line;
  }
  return out;
}

bool TableOne::beatsPaper(const TableOneRow& row, const PaperTableOneRow& paper, double standoff_cm) {
  if (row.samples() == 0 || row.distance_cm.count == 0) return false;
  return row.roll_abs_deg.mean < paper.roll_mae_deg && row.pitch_abs_deg.mean < paper.pitch_mae_deg &&
         row.yaw_abs_deg.mean < paper.yaw_mae_deg &&
         std::abs(row.distance_cm.mean - standoff_cm) <= std::abs(paper.distance_mean_cm - standoff_cm) &&
         row.distance_cm.stddev() <= paper.distance_std_cm;
}

}  // namespace bath
