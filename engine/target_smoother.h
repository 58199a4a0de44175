// A low-pass on the mapped target, between the SurfaceMapper and the safety filter: the surface
// point through a first-order filter, the orientation through the same filter plus a turn-rate limit,
// and the tool put back at the stand-off along the filtered normal.
// Why: the tool stands off the skin (about 0.2 m), so a normal that wobbles by 3 degrees from frame
// to frame, or flips for a few frames where a window straddles an arm and the torso, moves the
// target by centimetres in one cycle: a jittery arm, and the safety filter's step limit. Surface
// points that jump beyond a gate are passed through unfiltered, so the safety filter still sees
// (and halts on) a target that really jumps; invalid targets are never smoothed into valid ones.
#pragma once

#include "engine/surface_mapper.h"

namespace bath {

struct TargetSmootherConfig {
  double time_constant_s = 0.0;  // 0 = pass every target through unchanged
  double gate_m = 0.05;          // a larger jump of the surface point is not noise: pass it through
  double gate_rad = 1.5;         // likewise for a change of orientation (no surface turns that fast)
  double max_turn_rad_s = 2.0;   // the filtered orientation turns no faster than this
};

class TargetSmoother {
 public:
  explicit TargetSmoother(TargetSmootherConfig config = {}) : config_(config) {}

  // Forget the state: the next valid target is taken as it is.
  void reset() { have_ = false; }
  // Filters a valid target (tool at `standoff_m` along the normal) over a cycle of dt; invalid
  // targets pass unchanged and keep the state.
  MappedPose filter(const MappedPose& raw, double standoff_m, double dt_s);

 private:
  TargetSmootherConfig config_;
  bool have_ = false;
  Eigen::Vector3d surface_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
};

}  // namespace bath
