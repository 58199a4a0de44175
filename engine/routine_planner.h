// One washing routine in canonical space: a path, its timing and the navigation controller together, stepped
// by the streaming engine (or the CLI) with step(dt). It yields the commanded point q(t), the target q_d(t),
// progress 0..1 and whether the routine has finished.
#pragma once

#include "engine/canonical_path.h"
#include "engine/navigation_controller.h"
#include "engine/path_timing.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace bath {

// Zero is "not started". Settling: the timed target has ended and q is closing on the final point.
enum class PlanState : int { Idle = 0, Running, Settling, Finished };

struct PlanSample {
  double t_s = 0.0;  // routine wall time since start()
  Eigen::Vector2d target = Eigen::Vector2d::Constant(0.5);
  Eigen::Vector2d target_velocity_per_s = Eigen::Vector2d::Zero();
  Eigen::Vector2d q = Eigen::Vector2d::Constant(0.5);  // the commanded point at t_s
  Eigen::Vector2d u = Eigen::Vector2d::Zero();         // velocity applied over the step that led here
  double phi = 1.0;
  double progress = 0.0;  // 0..1 along the timed path
  double along = 0.0;     // arc-length fraction of the target along the path (TimedTarget::along)
  PlanState state = PlanState::Idle;
  bool speed_capped = false;
  bool saddle_push = false;
};

class RoutinePlanner {
 public:
  RoutinePlanner(PathTiming timing, const NavigationParams& params = {});

  bool setObstacles(std::vector<Obstacle> obstacles, std::string* error) {
    return controller_.setObstacles(std::move(obstacles), error);
  }
  // Scales the pace of the routine clock (1 = as timed; 2 = twice as fast). The target stays continuous; its
  // velocity jumps, and the controller's speed cap absorbs that. Non-positive or non-finite values are ignored.
  void setSpeedFactor(double factor);
  double speedFactor() const { return speed_factor_; }
  // How long the planner keeps closing on the final point after the timed path ends.
  void setSettleTimeout(double seconds) { settle_timeout_s_ = seconds; }

  // Moves the routine clock forward to `clock_s` (a stretch of the timed path is left out); q then
  // closes on the new target under the controller's speed cap. Earlier times are ignored.
  void skipClockTo(double clock_s);
  // Starts at the path's first point (moved out of any obstacle). Returns the first sample (t = 0).
  PlanSample start();
  // Advances by dt and returns the sample at the new time. Finished once the timed path has ended and q is
  // within the goal radius of its end, or the settle timeout has passed.
  PlanSample step(double dt_s);
  const PlanSample& current() const { return current_; }
  PlanState state() const { return current_.state; }
  bool finished() const { return current_.state == PlanState::Finished; }
  // Time along the timed path (scaled by the speed factor); timing().at() of it is the current target.
  double routineClock_s() const { return routine_clock_s_; }
  const PathTiming& timing() const { return timing_; }
  const NavigationController& controller() const { return controller_; }

 private:
  PlanSample sampleNow();

  PathTiming timing_;
  NavigationController controller_;
  PlanSample current_;
  double routine_clock_s_ = 0.0;  // time along the timed path (scaled by the speed factor)
  double wall_s_ = 0.0;
  double settle_started_s_ = 0.0;
  double settle_timeout_s_ = 10.0;
  double speed_factor_ = 1.0;
};

}  // namespace bath
