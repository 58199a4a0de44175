#include "engine/safety_filter.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace bath {
namespace {

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

void clampNorm(Eigen::Vector3d* v, double max_norm) {
  const double n = v->norm();
  if (n > max_norm && n > 0.0) *v *= max_norm / n;
}

}  // namespace

const char* haltReasonName(HaltReason reason) {
  switch (reason) {
    case HaltReason::None: return "none";
    case HaltReason::StopCommand: return "stop command";
    case HaltReason::ArmDisconnected: return "arm disconnected";
    case HaltReason::StaleCamera: return "stale camera";
    case HaltReason::CycleOverrun: return "engine cycle overrun";
    case HaltReason::RegionLost: return "region lost";
    case HaltReason::InvalidPose: return "pose invalid";
    case HaltReason::NonFinitePose: return "non-finite pose";
    case HaltReason::NonOrthonormalPose: return "non-orthonormal pose";
    case HaltReason::StepTooLarge: return "target step too large";
    case HaltReason::OutsideWorkspace: return "target outside workspace";
    case HaltReason::Holdoff: return "resume hold-off";
    case HaltReason::OperatorLost: return "operator screen not responding";
    case HaltReason::kCount: break;
  }
  return "unknown";
}

double regionSpeedCap_m_s(const std::string& region, double global_cap_m_s) {
  // Slower where skin is thin or the person is more sensitive; the back is the paper's case.
  struct Cap {
    const char* region;
    double cap_m_s;
  };
  static constexpr std::array<Cap, 8> kCaps{{{"back", 0.10},
                                             {"leg", 0.10},
                                             {"arm", 0.08},
                                             {"chest", 0.08},
                                             {"hand", 0.05},
                                             {"foot", 0.05},
                                             {"neck", 0.04},
                                             {"face", 0.03}}};
  for (const auto& c : kCaps)
    if (region == c.region) return std::min(c.cap_m_s, global_cap_m_s);
  return global_cap_m_s;
}

SafetyFilter::SafetyFilter(SafetyConfig config)
    : config_(config), speed_cap_m_s_(config.surface_speed_cap_m_s) {}

void SafetyFilter::resetTo(const Pose& pose) {
  commanded_ = pose;
  commanded_.orientation.normalize();
  v_.setZero();
  w_.setZero();
  mode_ = SafetyMode::Held;
  step_reference_valid_ = false;
}

void SafetyFilter::setRegion(const std::string& region) {
  speed_cap_m_s_ = regionSpeedCap_m_s(region, config_.surface_speed_cap_m_s);
}

void SafetyFilter::latchStop() { stop_latched_ = true; }

bool SafetyFilter::reset() {
  if (mode_ != SafetyMode::Held) return false;
  stop_latched_ = false;
  return true;
}

void SafetyFilter::acknowledge() {
  arm_latched_ = false;
  arm_latch_message_.clear();
  operator_latched_ = false;
  operator_latch_message_.clear();
}

HaltReason SafetyFilter::checkTarget(const SafetyInput& in, std::string* why) {
  const MappedPose& t = in.target;
  if (!t.ok()) {
    step_reference_valid_ = false;
    *why = std::string(mapStatusName(t.status)) + (t.reason.empty() ? "" : ": " + t.reason);
    return t.status == MapStatus::RegionLost || t.status == MapStatus::NoFrame ? HaltReason::RegionLost
                                                                                : HaltReason::InvalidPose;
  }
  HaltReason bad = HaltReason::None;
  if (!t.pose.isFinite()) {
    bad = HaltReason::NonFinitePose;
    *why = "target pose rejected: NaN or Inf in position or orientation";
  } else {
    const Eigen::Matrix3d r = t.pose.orientation.toRotationMatrix();
    // A scaled quaternion can still give an orthonormal matrix (a scaled identity does), so its
    // norm is checked as well as the matrix it implies.
    const double err = std::max((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                                std::abs(t.pose.orientation.norm() - 1.0));
    if (err > config_.orthonormal_tolerance || r.determinant() < 0.0) {
      bad = HaltReason::NonOrthonormalPose;
      *why = format("target pose rejected: rotation not orthonormal (error %.3g, tolerance %.1g)", err,
                    config_.orthonormal_tolerance);
    } else if (!config_.workspace.contains(t.pose.position)) {
      bad = HaltReason::OutsideWorkspace;
      *why = "target pose rejected: position (" + format("%.3f, %.3f", t.pose.position.x(), t.pose.position.y()) +
             format(", %.3f) m is outside the workspace box", t.pose.position.z());
    } else if (step_reference_valid_) {
      // Measured against the last accepted target over the time since then, so a target that
      // really moved is accepted once a plausible motion could have got it there.
      const double since_s = std::max(in.dt_s, std::chrono::duration<double>(in.now - step_reference_time_).count());
      const double step_m = (t.pose.position - step_reference_.position).norm();
      const double limit_m = config_.max_target_speed_m_s * since_s;
      const double turn_rad = t.pose.orientation.angularDistance(step_reference_.orientation);
      const double turn_limit_rad = config_.max_target_angular_speed_rad_s * since_s;
      if (step_m > limit_m) {
        bad = HaltReason::StepTooLarge;
        *why = format("target step rejected: %.4f m since the last accepted target exceeds the limit %.4f m", step_m, limit_m);
      } else if (turn_rad > turn_limit_rad) {
        bad = HaltReason::StepTooLarge;
        *why = format("target step rejected: %.4f rad since the last accepted target exceeds the limit %.4f rad", turn_rad,
                      turn_limit_rad);
      }
    }
  }
  if (bad != HaltReason::None) {
    ++rejected_;
    return bad;
  }
  step_reference_ = t.pose;
  step_reference_time_ = in.now;
  step_reference_valid_ = true;
  last_valid_target_ = t.pose;
  last_valid_target_.orientation.normalize();
  has_valid_target_ = true;
  return HaltReason::None;
}

SafetyOutput SafetyFilter::step(const SafetyInput& in) {
  SafetyOutput out;
  HaltReason fault = HaltReason::None;
  std::string why;
  if (stop_latched_) {
    fault = HaltReason::StopCommand;
    why = "stop pressed: controlled halt latched; reset, then start, to move again";
  }
  if (in.arm != ArmConnection::Connected && !arm_latched_) {
    arm_latched_ = true;
    arm_latch_message_ = "arm " + std::string(armConnectionName(in.arm)) +
                         (in.arm_message.empty() ? "" : ": " + in.arm_message) + "; start again once it is back";
  }
  if (fault == HaltReason::None && arm_latched_) {
    fault = HaltReason::ArmDisconnected;
    why = arm_latch_message_;
  }
  if (config_.operator_timeout_s > 0.0 && in.operator_silence_s > config_.operator_timeout_s && !operator_latched_ &&
      in.demand == MotionDemand::Track) {
    operator_latched_ = true;
    operator_latch_message_ = format("the screen did not respond for %.1f s (limit %.1f s), so Stop could not be "
                                     "pressed; start again once it responds",
                                     in.operator_silence_s, config_.operator_timeout_s);
  }
  if (fault == HaltReason::None && operator_latched_) {
    fault = HaltReason::OperatorLost;
    why = operator_latch_message_;
  }
  const double stale_limit_s =
      std::min(config_.stale_camera_periods * in.camera_period_s, config_.stale_camera_timeout_s);
  if (fault == HaltReason::None && in.frame_age_s > stale_limit_s) {
    fault = HaltReason::StaleCamera;
    why = in.frame_age_s > 1e6 ? std::string("camera stale: no frame received yet")
                               : format("camera stale: no new frame for %.0f ms (limit %.0f ms)",
                                        in.frame_age_s * 1e3, stale_limit_s * 1e3);
  }
  if (fault == HaltReason::None && in.dt_s > config_.max_cycle_gap_periods * in.cycle_period_s) {
    fault = HaltReason::CycleOverrun;
    why = format("engine cycle overrun: %.1f ms since the previous cycle (limit %.1f ms)", in.dt_s * 1e3,
                 config_.max_cycle_gap_periods * in.cycle_period_s * 1e3);
  }
  // The target is always checked, so the last valid pose and the step reference stay current.
  std::string target_why;
  const HaltReason target_fault = checkTarget(in, &target_why);
  out.target_rejected = target_fault == HaltReason::NonFinitePose || target_fault == HaltReason::NonOrthonormalPose ||
                        target_fault == HaltReason::StepTooLarge || target_fault == HaltReason::OutsideWorkspace;
  if (fault == HaltReason::None && target_fault != HaltReason::None) {
    fault = target_fault;
    why = target_why;
  }
  if (fault != HaltReason::None) {
    last_fault_time_ = in.now;
    had_fault_ = true;
  } else if (had_fault_ && std::chrono::duration<double>(in.now - last_fault_time_).count() < config_.resume_holdoff_s) {
    fault = HaltReason::Holdoff;
    why = format("waiting %.1f s without faults before moving again", config_.resume_holdoff_s);
  }
  const bool counts = in.demand == MotionDemand::Track || fault == HaltReason::StopCommand ||
                      fault == HaltReason::ArmDisconnected || fault == HaltReason::OperatorLost ||
                      out.target_rejected;
  if (fault != HaltReason::None && fault != HaltReason::Holdoff && fault != last_reason_ && counts) {
    out.new_fault = true;
    ++counts_[static_cast<int>(fault)];
  }
  last_reason_ = fault;

  if (in.demand == MotionDemand::Track && fault == HaltReason::None) track(last_valid_target_, in.dt_s);
  else decelerate(in.now, in.dt_s);
  integrate(in.dt_s);

  out.pose = commanded_;
  out.linear_velocity_m_s = v_;
  out.angular_velocity_rad_s = w_;
  out.mode = mode_;
  out.reason = fault;
  out.message = why;
  return out;
}

void SafetyFilter::track(const Pose& target, double dt_s) {
  mode_ = SafetyMode::Tracking;
  if (!(dt_s > 0.0)) return;
  const double tau = std::max(config_.tracking_time_constant_s, dt_s);
  const Eigen::Vector3d error = target.position - commanded_.position;
  Eigen::Vector3d v_des = error / tau;
  // Never faster than the surface cap, and slow enough to stop at the target with max_accel.
  clampNorm(&v_des, std::min(speed_cap_m_s_, std::sqrt(2.0 * config_.max_accel_m_s2 * error.norm())));
  Eigen::Vector3d dv = v_des - v_;
  clampNorm(&dv, config_.max_accel_m_s2 * dt_s);
  v_ += dv;
  clampNorm(&v_, speed_cap_m_s_);

  Eigen::Quaterniond q_err = target.orientation * commanded_.orientation.conjugate();
  if (q_err.w() < 0.0) q_err.coeffs() = -q_err.coeffs();  // shortest way round
  const Eigen::AngleAxisd aa(q_err.normalized());
  Eigen::Vector3d w_des = aa.angle() > 1e-12 ? Eigen::Vector3d(aa.axis() * aa.angle() / tau) : Eigen::Vector3d::Zero();
  clampNorm(&w_des, std::min(config_.max_angular_speed_rad_s,
                             std::sqrt(2.0 * config_.max_angular_accel_rad_s2 * aa.angle())));
  Eigen::Vector3d dw = w_des - w_;
  clampNorm(&dw, config_.max_angular_accel_rad_s2 * dt_s);
  w_ += dw;
}

void SafetyFilter::decelerate(Clock::time_point now, double /*dt_s*/) {
  if (mode_ == SafetyMode::Tracking) {
    mode_ = SafetyMode::Decelerating;
    decel_start_ = now;
    decel_v0_ = v_;
    decel_w0_ = w_;
  }
  if (mode_ == SafetyMode::Decelerating) {
    // Linear ramp from the velocity at the halt to exactly zero at stop_time_s.
    const double frac = 1.0 - std::chrono::duration<double>(now - decel_start_).count() / config_.stop_time_s;
    if (frac <= 0.0) {
      mode_ = SafetyMode::Held;
    } else {
      v_ = decel_v0_ * frac;
      w_ = decel_w0_ * frac;
      return;
    }
  }
  v_.setZero();
  w_.setZero();
}

void SafetyFilter::integrate(double dt_s) {
  if (!(dt_s > 0.0)) return;
  commanded_.position += v_ * dt_s;
  const double w_norm = w_.norm();
  if (w_norm > 0.0) {
    commanded_.orientation = (Eigen::AngleAxisd(w_norm * dt_s, w_ / w_norm) * commanded_.orientation).normalized();
  }
  // The commanded position itself never leaves the workspace, whatever the velocity said.
  for (int i = 0; i < 3; ++i) {
    if (commanded_.position[i] < config_.workspace.min_m[i]) {
      commanded_.position[i] = config_.workspace.min_m[i];
      v_[i] = std::max(0.0, v_[i]);
    } else if (commanded_.position[i] > config_.workspace.max_m[i]) {
      commanded_.position[i] = config_.workspace.max_m[i];
      v_[i] = std::min(0.0, v_[i]);
    }
  }
}

}  // namespace bath
