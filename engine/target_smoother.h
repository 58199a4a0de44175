// A low-pass on the mapped target, between the SurfaceMapper and the safety filter: the surface
// point and the orientation each through a critically damped second-order tracker (a position and
// a velocity state), the orientation's turn limited, and the tool put back at the stand-off along
// the filtered normal.
// Why: the tool stands off the skin (about 0.2 m), so a normal that wobbles by 3 degrees from frame
// to frame, or flips for a few frames where a window straddles an arm and the torso, moves the
// target by centimetres in one cycle: a jittery arm, and the safety filter's step limit. Why second
// order: a first-order filter of time constant tau follows a steadily turning surface (a person who
// turns, the moving box) tau behind, i.e. tau times the turn rate of orientation error; the velocity
// state follows a constant rate with no steady-state lag. Its natural frequency is 0.4 / tau, which
// gives the same noise bandwidth as the first-order filter of time constant tau (tests/unit/
// target_smoother_test.cpp measures both). Surface points that jump beyond a gate are passed through
// unfiltered (and the velocities forgotten), so the safety filter still sees (and halts on) a target
// that really jumps; invalid targets are never smoothed into valid ones.
#pragma once

#include "engine/surface_mapper.h"

namespace bath {

struct TargetSmootherConfig {
  double time_constant_s = 0.0;  // 0 = pass every target through unchanged
  double gate_m = 0.05;          // a larger jump of the surface point is not noise: pass it through
  double gate_rad = 1.5;         // likewise for a change of orientation (no surface turns that fast)
  double max_turn_rad_s = 2.0;   // the filtered orientation turns no faster than this
  double max_speed_m_s = 0.5;    // the surface point's velocity estimate is capped at this
  double max_lead_s = 0.1;       // filter(..., lead_s): the most the output is predicted ahead
};

class TargetSmoother {
 public:
  explicit TargetSmoother(TargetSmootherConfig config = {}) : config_(config) {}

  // Forget the state: the next valid target is taken as it is.
  void reset() {
    have_ = false;
    velocity_.setZero();
    angular_velocity_.setZero();
  }
  // Filters a valid target (tool at `standoff_m` along the normal) over a cycle of dt; invalid
  // targets pass unchanged and keep the state. `lead_s` (the age of the data the target was mapped
  // from, at most max_lead_s) predicts the output that far ahead along the estimated velocities;
  // never on the cycle of a gate jump, and never into the state.
  MappedPose filter(const MappedPose& raw, double standoff_m, double dt_s, double lead_s = 0.0);

 private:
  TargetSmootherConfig config_;
  bool have_ = false;
  Eigen::Vector3d surface_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();          // of the surface point, m/s
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();  // base frame, rad/s
};

}  // namespace bath
