// The default MotionSource: follows a CanonicalPath at constant surface speed with a smooth start
// and a smooth end, back and forth for the routine's repetitions. The navigation-function planner
// replaces it at integration behind the same interface.
#pragma once

#include "engine/canonical_path.h"
#include "engine/motion_source.h"
#include "engine/routine.h"

namespace bath {

class ConstantSpeedMotion final : public MotionSource {
 public:
  // ramp_s: time to reach full speed after a start or a hold, and the braking time at the end.
  explicit ConstantSpeedMotion(const Routine& routine, double ramp_s = 1.0);

  void reset() override;
  void hold() override { ramp_elapsed_s_ = 0.0; }
  MotionSample step(const MotionStepInput& input) override;
  MotionSample current() const override;
  std::vector<Eigen::Vector2d> preview(int max_points) const override;

 private:
  // Arc-length fraction per second at full speed; 0 when it cannot be known yet.
  double fullRate(double metres_per_unit) const;
  // Direction of the path's chord around arc fraction `along` (forward direction of the path).
  Eigen::Vector2d chord(double along) const;

  CanonicalPath path_;
  double speed_m_s_;
  double duration_s_;
  int repetitions_;
  double ramp_s_;
  int pass_ = 0;        // 0-based repetition; odd passes run backwards
  double s_ = 0.0;      // arc-length fraction along the current pass, 0..1
  double ramp_elapsed_s_ = 0.0;
  bool finished_ = false;
  double heading_rad_ = 0.0;  // tool heading in canonical space, rate-limited
  WashTally tally_;
};

}  // namespace bath
