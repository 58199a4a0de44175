#include "engine/target_smoother.h"

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

// The rotation vector of q (angle at most pi).
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Eigen::Vector3d capped(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

}  // namespace

MappedPose TargetSmoother::filter(const MappedPose& raw, double standoff_m, double dt_s, double lead_s) {
  if (!(config_.time_constant_s > 0.0) || !raw.ok() || !raw.pose.isFinite()) return raw;
  // Tool z = -normal, so the surface point lies stand-off along tool z.
  const Eigen::Vector3d surface = raw.pose.position + standoff_m * raw.pose.rotation().col(2);
  const double turn = have_ ? raw.pose.orientation.angularDistance(orientation_) : 0.0;
  const bool jump = have_ && ((surface - surface_).norm() > config_.gate_m || turn > config_.gate_rad);
  if (!have_ || jump || !(dt_s > 0.0)) {
    surface_ = surface;
    orientation_ = raw.pose.orientation;
    velocity_.setZero();
    angular_velocity_.setZero();
    have_ = true;
    return raw;
  }
  // Critically damped: predict along the velocity, then correct by the innovation e with gains
  // 2w (position) and w^2 (velocity); a constant rate leaves no steady-state error.
  const double w = 0.4 / config_.time_constant_s;
  surface_ += velocity_ * dt_s;
  const Eigen::Vector3d e = surface - surface_;
  surface_ += std::min(1.0, 2.0 * w * dt_s) * e;
  velocity_ = capped(velocity_ + w * w * dt_s * e, config_.max_speed_m_s);

  // The orientation likewise, in rotation vectors of the base frame; the whole step of a cycle
  // turns no faster than max_turn_rad_s.
  const Eigen::Vector3d predicted_turn = angular_velocity_ * dt_s;
  const Eigen::Vector3d innovation =
      rotationVector(raw.pose.orientation * (fromRotationVector(predicted_turn) * orientation_).inverse());
  const Eigen::Vector3d step =
      capped(predicted_turn + std::min(1.0, 2.0 * w * dt_s) * innovation, config_.max_turn_rad_s * dt_s);
  orientation_ = (fromRotationVector(step) * orientation_).normalized();
  angular_velocity_ = capped(angular_velocity_ + w * w * dt_s * innovation, config_.max_turn_rad_s);

  const double lead = std::clamp(std::isfinite(lead_s) ? lead_s : 0.0, 0.0, config_.max_lead_s);
  const Eigen::Quaterniond orientation = (fromRotationVector(angular_velocity_ * lead) * orientation_).normalized();
  MappedPose out = raw;
  out.pose.orientation = orientation;
  out.pose.position = surface_ + velocity_ * lead - standoff_m * orientation.toRotationMatrix().col(2);
  return out;
}

}  // namespace bath
