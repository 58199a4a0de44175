#include "devices/simulated_arm.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bath {
namespace {

// The integration step: small enough that the first-order lag is stable for any command rate.
constexpr double kSubStep_s = 0.002;

}  // namespace

SimulatedArm::SimulatedArm(SimulatedArmConfig config) : config_(std::move(config)), range_rng_(config_.range_seed) {
  executed_ = config_.initial_pose;
  last_command_.pose = executed_;
}

SimulatedArm::~SimulatedArm() { SimulatedArm::stop(); }

bool SimulatedArm::start(std::string* /*error*/) {
  std::lock_guard lock(mutex_);
  started_ = true;
  sim_time_ = Clock::time_point{};
  return true;
}

void SimulatedArm::stop() {
  std::lock_guard lock(mutex_);
  started_ = false;
}

void SimulatedArm::setCableCut(bool cut) {
  std::lock_guard lock(mutex_);
  cable_cut_ = cut;
}

void SimulatedArm::command(const ArmCommand& cmd) {
  std::lock_guard lock(mutex_);
  if (!started_ || cable_cut_) return;
  advanceLocked(cmd.stamp);
  last_command_ = cmd;
  have_command_ = true;
  last_command_time_ = cmd.stamp;
}

ArmCommand SimulatedArm::lastCommand() const {
  std::lock_guard lock(mutex_);
  return last_command_;
}

bool SimulatedArm::executedAt(Clock::time_point stamp, Pose* pose) const {
  std::lock_guard lock(mutex_);
  const PoseAtStamp p = history_.at(stamp);
  if (p.status != PoseLookup::Interpolated && p.status != PoseLookup::Extrapolated) return false;
  *pose = p.pose;
  return true;
}

void SimulatedArm::advanceLocked(Clock::time_point now) {
  if (sim_time_ == Clock::time_point{}) {
    sim_time_ = now;
    history_.push(now, executed_);
  }
  double remaining_s = std::chrono::duration<double>(now - sim_time_).count();
  if (remaining_s <= 0.0) return;
  sim_time_ = now;
  remaining_s = std::min(remaining_s, 5.0);  // a long pause is not worth simulating step by step
  while (remaining_s > 1e-9) {
    const double dt = std::min(kSubStep_s, remaining_s);
    remaining_s -= dt;
    const double since_command_s =
        have_command_ ? std::chrono::duration<double>(now - last_command_time_).count() - remaining_s : 1e9;
    const bool watchdog = !have_command_ || cable_cut_ || since_command_s > config_.command_timeout_s;
    Eigen::Vector3d desired = Eigen::Vector3d::Zero();
    if (!watchdog) desired = (last_command_.pose.position - executed_.position) / config_.lag_s;
    if (desired.norm() > config_.max_speed_m_s) desired *= config_.max_speed_m_s / desired.norm();
    Eigen::Vector3d dv = desired - velocity_m_s_;
    const double max_dv = config_.max_accel_m_s2 * dt;
    if (dv.norm() > max_dv) dv *= max_dv / dv.norm();
    velocity_m_s_ += dv;
    executed_.position += velocity_m_s_ * dt;
    if (!watchdog) {
      const double angle = executed_.orientation.angularDistance(last_command_.pose.orientation);
      if (angle > 1e-12) {
        const double step = std::min(angle, std::min(angle * dt / config_.lag_s, config_.max_angular_speed_rad_s * dt));
        executed_.orientation = executed_.orientation.slerp(step / angle, last_command_.pose.orientation).normalized();
      }
    }
  }
  history_.push(now, executed_);
}

double SimulatedArm::rangeLocked() {
  if (!config_.surface) return std::nan("");
  const DepthFramePtr frame = config_.surface();
  if (!frame || !frame->intrinsics.plausible()) return std::nan("");
  const Intrinsics& k = frame->intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  const std::vector<float>* true_depth =
      frame->truth && frame->truth->depth_m.size() == pixels ? &frame->truth->depth_m : nullptr;
  const Eigen::Isometry3d base_to_camera = config_.camera_to_base.inverse();
  const Eigen::Vector3d origin = base_to_camera * executed_.position;
  const Eigen::Vector3d axis = base_to_camera.linear() * executed_.rotation().col(2);
  // Whether the point at distance d along the tool axis lies behind the observed surface.
  const auto behind = [&](double d) {
    const Eigen::Vector3d p = origin + d * axis;
    if (p.z() <= 0.05) return false;
    const long u = std::lround(k.fx * p.x() / p.z() + k.cx);
    const long v = std::lround(k.fy * p.y() / p.z() + k.cy);
    if (u < 0 || v < 0 || u >= k.width || v >= k.height) return false;
    const std::size_t idx = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u);
    const float z = true_depth ? (*true_depth)[idx] : frame->depth_m[idx];
    return std::isfinite(z) && z > 0.0f && p.z() >= z;
  };
  // March along the tool axis until the ray passes behind the surface, then bisect the last step
  // (the step alone would bias every reading long by up to its length).
  constexpr double kStep_m = 0.002;
  for (double d = 0.0; d <= config_.range_max_m; d += kStep_m) {
    if (!behind(d)) continue;
    double lo = std::max(0.0, d - kStep_m), hi = d;
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (behind(mid) ? hi : lo) = mid;
    }
    double reading = 0.5 * (lo + hi);
    if (config_.range_noise_std_m > 0.0)
      reading += std::normal_distribution<double>(0.0, config_.range_noise_std_m)(range_rng_);
    // Outside its range the sensor reports nothing, as the HC-SR04's echo times out.
    if (reading < config_.range_min_m || reading > config_.range_max_m) return std::nan("");
    return reading;
  }
  return std::nan("");
}

ArmFeedback SimulatedArm::feedback(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  ArmFeedback fb;
  if (!started_) {
    fb.message = "simulated arm not started";
    return fb;
  }
  if (cable_cut_) {
    fb.message = "simulated arm: cable cut (fault injection)";
    return fb;
  }
  advanceLocked(now);
  fb.connection = ArmConnection::Connected;
  fb.executed = executed_;
  fb.executed_valid = true;
  fb.executed_velocity_m_s = velocity_m_s_;
  fb.range_m = rangeLocked();
  return fb;
}

}  // namespace bath
