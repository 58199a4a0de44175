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

RollPitchYaw errorAngles(const Eigen::Matrix3d& judged, const Eigen::Matrix3d& truth) {
  return rollPitchYaw(truth.transpose() * judged);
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

double TableOneRow::normalErrorQuantile_deg(double q) const {
  if (normal_error_deg.empty()) return std::nan("");
  std::vector<float> sorted = normal_error_deg;
  const std::size_t rank = static_cast<std::size_t>(
      std::clamp(std::ceil(q * static_cast<double>(sorted.size())) - 1.0, 0.0, static_cast<double>(sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank), sorted.end());
  return sorted[rank];
}

std::optional<ObjectFace> objectFace(const FrameTruth& truth, const Eigen::Isometry3d& camera_to_base) {
  if (!truth.object_pose || !truth.object_face_size_m) return std::nullopt;
  const Eigen::Isometry3d pose = camera_to_base * *truth.object_pose;
  ObjectFace face;
  face.normal = -pose.linear().col(2);
  face.edge_x = pose.linear().col(0);
  face.edge_y = pose.linear().col(1);
  face.centre = pose.translation();
  face.width_m = truth.object_face_size_m->x();
  face.height_m = truth.object_face_size_m->y();
  if (!(face.width_m > 0.0 && face.height_m > 0.0) || !pose.matrix().allFinite()) return std::nullopt;
  return face;
}

Eigen::Vector3d TableOne::faceTangent(const ObjectFace& face, const Eigen::Vector2d& d) {
  // The canonical square covers the face: a canonical step (dx, dy) is dx widths along the face's
  // x edge and dy heights along its y edge.
  return (face.width_m * d.x() * face.edge_x + face.height_m * d.y() * face.edge_y).normalized();
}

Eigen::Matrix3d TableOne::objectTruthFrame(const ObjectFace& face, const Eigen::Vector2d& canonical_direction) {
  return toolFrame(face.normal, faceTangent(face, canonical_direction));
}

Eigen::Matrix3d TableOne::normalOnlyTruthFrame(const Eigen::Vector3d& true_normal, const Eigen::Matrix3d& judged) {
  return toolFrame(true_normal, judged.col(0));
}

double TableOne::surfaceDistance_m(const Eigen::Vector3d& tool_position, const Eigen::Vector3d& surface_point,
                                   const Eigen::Vector3d& surface_normal) {
  return surface_normal.normalized().dot(tool_position - surface_point);
}

void TableOne::add(const Eigen::Matrix3d& judged, const Eigen::Matrix3d& truth, double distance_m, bool judge_yaw) {
  // The error rotation in the truth's own frame: its angles about the truth's x, y and z axes. The
  // differences of the two frames' base-frame Euler angles would agree for small errors on a
  // surface facing the camera, but mix the axes wherever the normal is steep: a tool heading that
  // lags by 90° at a turn on a flank tilted 35° would show as ~70° of "roll" and "pitch".
  const RollPitchYaw e = errorAngles(judged, truth);
  row_.roll_abs_deg.add(std::abs(e.roll_rad) * kDegPerRad);
  row_.pitch_abs_deg.add(std::abs(e.pitch_rad) * kDegPerRad);
  if (judge_yaw) row_.yaw_abs_deg.add(std::abs(e.yaw_rad) * kDegPerRad);
  const double cos_normal = std::clamp(judged.col(2).normalized().dot(truth.col(2).normalized()), -1.0, 1.0);
  row_.normal_error_deg.push_back(static_cast<float>(std::acos(cos_normal) * kDegPerRad));
  if (std::isfinite(distance_m)) row_.distance_cm.add(distance_m * 100.0);
}

bool TableOne::addPose(const SurfacePose& reference, const ObjectFace& face, const Eigen::Vector2d& canonical_direction) {
  if (!reference.valid() || !canonical_direction.allFinite() || canonical_direction.norm() < 1e-12) return false;
  add(reference.tool_cam.rotation(), objectTruthFrame(face, canonical_direction),
      surfaceDistance_m(reference.tool_cam.position, face.centre, face.normal));
  return true;
}

bool TableOne::addPoseNormalOnly(const SurfacePose& reference, const Eigen::Vector3d& true_normal,
                                 const Eigen::Vector3d& true_point) {
  if (!reference.valid() || !true_normal.allFinite() || !true_point.allFinite()) return false;
  const Eigen::Matrix3d ref = reference.tool_cam.rotation();
  add(ref, normalOnlyTruthFrame(true_normal, ref), surfaceDistance_m(reference.tool_cam.position, true_point, true_normal),
      false);
  return true;
}

std::string TableOne::formatHeader() {
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %-17s %-17s %-17s %-17s %s\n", "", "roll (deg)", "pitch (deg)", "yaw (deg)",
                "distance (cm)", "samples");
  return line;
}

std::string TableOne::formatRow(const std::string& label, const TableOneRow& row) {
  char yaw[64], distance[64], line[256];
  if (row.yawJudged())
    std::snprintf(yaw, sizeof yaw, "%6.3f ± %-8.3f", row.yaw_abs_deg.mean, row.yaw_abs_deg.stddev());
  else
    std::snprintf(yaw, sizeof yaw, "%-17s", "   n/a");
  if (row.distance_cm.count > 0)
    std::snprintf(distance, sizeof distance, "%6.2f ± %-8.3f", row.distance_cm.mean, row.distance_cm.stddev());
  else
    std::snprintf(distance, sizeof distance, "%-17s", "   n/a");
  std::snprintf(line, sizeof line, "%-22s %6.3f ± %-8.3f %6.3f ± %-8.3f %s %s %ld\n", label.c_str(),
                row.roll_abs_deg.mean, row.roll_abs_deg.stddev(), row.pitch_abs_deg.mean, row.pitch_abs_deg.stddev(),
                yaw, distance, row.samples());
  return line;
}

std::string TableOne::formatPaperRow(const PaperTableOneRow& paper) {
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %6.3f ± %-8.3f %6.3f ± %-8.3f %6.3f ± %-8.3f %6.2f ± %-8.3f\n",
                "paper (Table I)", paper.roll_mae_deg, paper.roll_std_deg, paper.pitch_mae_deg, paper.pitch_std_deg,
                paper.yaw_mae_deg, paper.yaw_std_deg, paper.distance_mean_cm, paper.distance_std_cm);
  return line;
}

std::string TableOne::format(const std::string& label, const TableOneRow& row, const PaperTableOneRow* paper) {
  std::string out = formatHeader() + formatRow(label, row);
  if (paper) out += formatPaperRow(*paper);
  return out;
}

std::string TableOne::jsonFields(const TableOneRow& row) {
  // JSON has no NaN: a column nothing was judged in is null.
  auto number = [](double v, const char* format) {
    if (!std::isfinite(v)) return std::string("null");
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return std::string(buf);
  };
  const double nan = std::nan("");
  return "\"roll_mae_deg\":" + number(row.samples() ? row.roll_abs_deg.mean : nan, "%.4f") +
         ",\"pitch_mae_deg\":" + number(row.samples() ? row.pitch_abs_deg.mean : nan, "%.4f") +
         ",\"yaw_mae_deg\":" + number(row.yawJudged() ? row.yaw_abs_deg.mean : nan, "%.4f") +
         ",\"distance_mean_cm\":" + number(row.distance_cm.count ? row.distance_cm.mean : nan, "%.4f") +
         ",\"distance_std_cm\":" + number(row.distance_cm.count ? row.distance_cm.stddev() : nan, "%.4f") +
         ",\"p50_deg\":" + number(row.normalErrorQuantile_deg(0.50), "%.4f") +
         ",\"p95_deg\":" + number(row.normalErrorQuantile_deg(0.95), "%.4f") +
         ",\"max_deg\":" + number(row.normalErrorQuantile_deg(1.0), "%.4f");
}

bool TableOne::beatsPaper(const TableOneRow& row, const PaperTableOneRow& paper, double standoff_cm) {
  if (row.samples() == 0 || row.distance_cm.count == 0 || !row.yawJudged()) return false;
  return row.roll_abs_deg.mean < paper.roll_mae_deg && row.pitch_abs_deg.mean < paper.pitch_mae_deg &&
         row.yaw_abs_deg.mean < paper.yaw_mae_deg &&
         std::abs(row.distance_cm.mean - standoff_cm) <= std::abs(paper.distance_mean_cm - standoff_cm) &&
         row.distance_cm.stddev() <= paper.distance_std_cm;
}

bool TableOne::anglesBeatPaper(const TableOneRow& row, const PaperTableOneRow& paper) {
  return row.samples() > 0 && row.yawJudged() && row.roll_abs_deg.mean < paper.roll_mae_deg &&
         row.pitch_abs_deg.mean < paper.pitch_mae_deg && row.yaw_abs_deg.mean < paper.yaw_mae_deg;
}

}  // namespace bath
