// The simulated arm (the default arm): velocity- and acceleration-limited first-order tracking of the
// commanded pose, a watchdog that brakes when commands stop arriving, and a simulated range finder
// along the tool axis that ray-casts into the newest depth frame (the paper's ultrasonic sensor).
#pragma once

#include "devices/arm.h"
#include "engine/pose_history.h"

#include <Eigen/Geometry>

#include <functional>
#include <mutex>
#include <random>

namespace bath {

struct SimulatedArmConfig {
  double lag_s = 0.05;                 // first-order time constant of the tracking
  double max_speed_m_s = 0.25;
  double max_accel_m_s2 = 2.0;
  double max_angular_speed_rad_s = 1.0;
  double command_timeout_s = 0.1;      // no command for this long -> the arm brakes on its own
  Pose initial_pose;                   // where the arm starts (base frame)
  // Surface for the range finder: the newest depth frame and where its camera sits in the base frame.
  std::function<DepthFramePtr()> surface;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  // The range finder is an HC-SR04 (the paper's): it reads 2-400 cm, about 0.3 cm accurate
  // (Gaussian noise of that standard deviation, from `range_seed`; 0 = exact). It sees the true
  // surface when the frame carries it (an ultrasonic ranger does not share the camera's noise).
  double range_min_m = 0.02;
  double range_max_m = 4.0;
  double range_noise_std_m = 0.003;
  unsigned range_seed = 1;
};

class SimulatedArm final : public Arm {
 public:
  explicit SimulatedArm(SimulatedArmConfig config = {});
  ~SimulatedArm() override;

  std::string description() const override { return "simulated arm"; }
  bool start(std::string* error) override;
  void stop() override;
  void command(const ArmCommand& cmd) override;
  ArmFeedback feedback(Clock::time_point now) override;
  ArmCommand lastCommand() const override;

  // Fault injection for tests: a cut cable. While cut, commands are dropped and the arm reports
  // Disconnected; the simulated joints brake as the watchdog would.
  void setCableCut(bool cut);

  // The executed pose (base frame) at `stamp`, from the poses the simulation stepped through
  // (the last 2 s or so); false before the arm has moved at all or for a stamp older than that.
  // A stamp past the newest step gives the newest pose (the arm is stepped at least every cycle).
  bool executedAt(Clock::time_point stamp, Pose* pose) const;

 private:
  void advanceLocked(Clock::time_point now);
  double rangeLocked();

  SimulatedArmConfig config_;
  mutable std::mutex mutex_;  // engine thread and test/monitor threads; held for microseconds
  bool started_ = false;
  bool cable_cut_ = false;
  ArmCommand last_command_;
  bool have_command_ = false;
  Clock::time_point last_command_time_{};
  Clock::time_point sim_time_{};
  Pose executed_;
  PoseHistory history_{256};
  Eigen::Vector3d velocity_m_s_ = Eigen::Vector3d::Zero();
  std::mt19937 range_rng_;
};

}  // namespace bath
