#include "engine/target_smoother.h"

#include <algorithm>
#include <cmath>

namespace bath {

MappedPose TargetSmoother::filter(const MappedPose& raw, double standoff_m, double dt_s) {
  if (!(config_.time_constant_s > 0.0) || !raw.ok() || !raw.pose.isFinite()) return raw;
  // Tool z = -normal, so the surface point lies stand-off along tool z.
  const Eigen::Vector3d surface = raw.pose.position + standoff_m * raw.pose.rotation().col(2);
  const double turn = have_ ? raw.pose.orientation.angularDistance(orientation_) : 0.0;
  const bool jump = have_ && ((surface - surface_).norm() > config_.gate_m || turn > config_.gate_rad);
  if (!have_ || jump || !(dt_s > 0.0)) {
    surface_ = surface;
    orientation_ = raw.pose.orientation;
    have_ = true;
    return raw;
  }
  const double alpha = 1.0 - std::exp(-dt_s / config_.time_constant_s);
  surface_ += alpha * (surface - surface_);
  if (turn > 1e-12) {
    const double step = std::min(alpha * turn, config_.max_turn_rad_s * dt_s);
    orientation_ = orientation_.slerp(std::min(1.0, step / turn), raw.pose.orientation).normalized();
  }
  MappedPose out = raw;
  out.pose.orientation = orientation_;
  out.pose.position = surface_ - standoff_m * orientation_.toRotationMatrix().col(2);
  return out;
}

}  // namespace bath
