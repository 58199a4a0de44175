// The seam between the engine and whatever plans motion in canonical space [0,1]^2.
// The default implementation is ConstantSpeedMotion; the navigation-function planner plugs in here.
#pragma once

#include "engine/wash_tally.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace bath {

// Zero value = nothing to do, never "moving".
enum class MotionStatus : int { Idle = 0, Moving, Finished };

struct MotionStepInput {
  double dt_s = 0.0;
  // How many metres one canonical unit spans on the current surface (from the SurfaceMapper),
  // so that a speed given in m/s becomes a canonical rate. Zero when unknown.
  double metres_per_unit = 0.0;
  // True when the arm follows the plan (it was tracking the last target); false when the plan moves
  // on alone while the arm holds (past a spot the camera cannot see): that stretch is not washed.
  bool arm_following = true;
  // How far the tool travels per canonical unit along x and along y (SurfaceMapper::toolMetresPerUnit):
  // a speed-paced plan keeps the tool, not only the skin point under it, within its speed. Zero =
  // metres_per_unit both ways.
  Eigen::Vector2d tool_metres_per_unit = Eigen::Vector2d::Zero();
};

struct MotionSample {
  Eigen::Vector2d point = Eigen::Vector2d::Constant(0.5);    // canonical target q
  // Unit tool heading in canonical space (the tool x axis): a smoothed path direction, which a
  // source may keep unchanged when it runs a path backwards.
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
  double progress = 0.0;                                     // 0..1 over the whole routine
  MotionStatus status = MotionStatus::Idle;
  // What of the path was washed so far, and what was left out and why (fractions of the routine).
  WashTally tally;
};

class MotionSource {
 public:
  virtual ~MotionSource() = default;
  // Back to the start of the routine.
  virtual void reset() = 0;
  // Advances the plan by dt and returns the new canonical target.
  virtual MotionSample step(const MotionStepInput& input) = 0;
  // The engine stopped advancing the plan (pause or halt): the next step() starts smoothly again.
  virtual void hold() = 0;
  // The current target without advancing (what a paused or halted engine holds).
  virtual MotionSample current() const = 0;
  // The remaining planned path in canonical space, for the GUI preview (a few dozen points).
  virtual std::vector<Eigen::Vector2d> preview(int max_points) const = 0;
  // The engine mapped the newest preview() on the newest frame; mappable[i] is false where no pose
  // could be fitted (a hole, too few valid pixels, an edge). A source may plan around such a
  // stretch before the target gets there. Returns one line for the carer when it changed its plan,
  // empty otherwise. Called on the engine thread after the cycle's command went to the arm.
  virtual std::string avoidUnmappable(const std::vector<Eigen::Vector2d>& /*points*/,
                                      const std::vector<bool>& /*mappable*/, double /*metres_per_unit*/) {
    return {};
  }
};

}  // namespace bath
