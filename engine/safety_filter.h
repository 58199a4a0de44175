// The safety filter: every rule that stands between a computed target and the arm, in one module.
// Each engine cycle it receives the raw facts (camera freshness, the mapped target, the arm's
// connection, the stop latch) and produces the command the arm gets: tracking within the limits,
// or a controlled halt that ramps the velocity to exactly zero and holds.
#pragma once

#include "engine/arm_port.h"
#include "engine/pose.h"
#include "engine/safety_config.h"
#include "engine/surface_mapper.h"

#include <cstdint>
#include <string>

namespace bath {

// Why the arm is not tracking. None = tracking (or nothing asked yet).
enum class HaltReason : int {
  None = 0,
  StopCommand,       // latched until reset()
  ArmDisconnected,   // latched until acknowledge() (a new Start)
  StaleCamera,
  CycleOverrun,      // the engine missed its deadline by more than the allowed gap
  RegionLost,        // the mapper found no region (or had no frame)
  InvalidPose,       // the mapper could not give a pose (too few pixels, ...)
  NonFinitePose,
  NonOrthonormalPose,
  StepTooLarge,
  OutsideWorkspace,
  Holdoff,           // a transient fault cleared, waiting resume_holdoff_s
  OperatorLost,      // the operator's screen stopped answering (latched until acknowledge())
  kCount
};
const char* haltReasonName(HaltReason reason);

// Zero value = held (at rest), never moving.
enum class SafetyMode : int { Held = 0, Decelerating, Tracking };

// What the engine wants this cycle.
enum class MotionDemand : int { Hold = 0, Track };

struct SafetyInput {
  Clock::time_point now{};
  double dt_s = 0.0;            // since the previous cycle
  double cycle_period_s = 0.01; // nominal
  MotionDemand demand = MotionDemand::Hold;
  // Camera freshness: time since the engine last saw a new frame (infinite before the first one).
  double frame_age_s = 1e9;
  double camera_period_s = 1.0 / 30.0;
  // The target the mapper produced this cycle (status says whether it is usable).
  MappedPose target;
  ArmConnection arm = ArmConnection::Disconnected;
  std::string arm_message;
  // Time since the operator's screen last showed it is alive (0 when nobody watches).
  double operator_silence_s = 0.0;
};

struct SafetyOutput {
  Pose pose;  // commanded
  Eigen::Vector3d linear_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  SafetyMode mode = SafetyMode::Held;
  HaltReason reason = HaltReason::None;  // the active fault or latch, None when clear
  bool target_rejected = false;          // this cycle's target failed a check
  bool new_fault = false;                // `reason` started this cycle (log it)
  std::string message;                   // one line: why, when reason != None
};

class SafetyFilter {
 public:
  explicit SafetyFilter(SafetyConfig config = {});

  // Starts the commanded pose at the arm's executed pose, at rest.
  void resetTo(const Pose& pose);
  // The surface speed cap follows the routine's body region.
  void setRegion(const std::string& region);
  double speedCap_m_s() const { return speed_cap_m_s_; }

  SafetyOutput step(const SafetyInput& in);

  // Latches a controlled halt; nothing moves until reset().
  void latchStop();
  bool stopLatched() const { return stop_latched_; }
  // Clears the stop latch, only when the commanded motion is at rest. Returns whether it did.
  bool reset();
  // A new Start acknowledges a latched arm or operator fault (it re-trips at once if it persists).
  void acknowledge();

  const Pose& commanded() const { return commanded_; }
  const Pose& lastValidTarget() const { return last_valid_target_; }
  bool hasValidTarget() const { return has_valid_target_; }
  const SafetyConfig& config() const { return config_; }
  // How many times each reason started, for the run summary.
  std::uint64_t faultCount(HaltReason reason) const { return counts_[static_cast<int>(reason)]; }
  std::uint64_t rejectedTargets() const { return rejected_; }

 private:
  // Checks a mapped target; returns None when it may be tracked.
  HaltReason checkTarget(const SafetyInput& in, std::string* why);
  void track(const Pose& target, double dt_s);
  void decelerate(Clock::time_point now, double dt_s);
  void integrate(double dt_s);

  SafetyConfig config_;
  double speed_cap_m_s_;
  Pose commanded_;
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero();
  SafetyMode mode_ = SafetyMode::Held;
  // Deceleration ramp start.
  Clock::time_point decel_start_{};
  Eigen::Vector3d decel_v0_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d decel_w0_ = Eigen::Vector3d::Zero();
  bool stop_latched_ = false;
  bool arm_latched_ = false;
  bool operator_latched_ = false;
  std::string operator_latch_message_;
  std::string arm_latch_message_;
  HaltReason last_reason_ = HaltReason::None;
  Clock::time_point last_fault_time_{};
  bool had_fault_ = false;
  Pose last_valid_target_;
  bool has_valid_target_ = false;
  // Reference for the step check: the last accepted target and when it was accepted.
  Pose step_reference_;
  Clock::time_point step_reference_time_{};
  bool step_reference_valid_ = false;
  std::uint64_t counts_[static_cast<int>(HaltReason::kCount)] = {};
  std::uint64_t rejected_ = 0;
};

}  // namespace bath
