// The method's MotionSource: the routine's path timed by PathTiming and followed by the
// navigation-function controller (RoutinePlanner), so the commanded canonical point keeps the
// carer's timing where it can and goes around the routine's obstacles where it must.
// Surface speed: a routine given in m/s is converted to canonical units with the mapper's
// metres-per-unit on every step (the region may grow or shrink as the body moves).
#pragma once

#include "engine/motion_source.h"
#include "engine/navigation_controller.h"
#include "engine/routine.h"
#include "engine/routine_planner.h"

#include <memory>
#include <cstdint>
#include <optional>
#include <string>

namespace bath {

struct PlannerMotionConfig {
  // Smooth start and end of each timed pass, and the time to reach full pace again after a hold.
  double ramp_s = 1.0;
  // The speed-paced plan is built for this region size; the pace is rescaled to the real one.
  double nominal_metres_per_unit = 0.4;
  NavigationParams navigation;
};

class PlannerMotion final : public MotionSource {
 public:
  explicit PlannerMotion(const Routine& routine, PlannerMotionConfig config = {});

  // Empty when the plan was built; otherwise why it could not be (bad obstacles, empty path), and
  // the source stays Idle at the routine's start point instead of ignoring the obstacles.
  const std::string& error() const { return error_; }

  void reset() override;
  void hold() override { resume_elapsed_s_ = 0.0; }
  MotionSample step(const MotionStepInput& input) override;
  MotionSample current() const override;
  std::vector<Eigen::Vector2d> preview(int max_points) const override;
  // A stretch of the path ahead that the camera cannot see: a short one becomes a temporary
  // obstacle (a disk around the unmappable preview points), so the controller steers round it as
  // round an injury, removed once the target is past it and the way from q to the target is clear;
  // a long one (or one that cannot be gone round) is skipped: when the target reaches the last
  // mappable point before it, the routine clock moves on to the first mappable point after it (q
  // follows under the controller's speed cap), or the pass ends there (the next back-and-forth
  // pass resumes at the same point; after the last pass the routine has finished).
  std::string avoidUnmappable(const std::vector<Eigen::Vector2d>& points, const std::vector<bool>& mappable,
                              double metres_per_unit) override;
  // Temporary obstacles around unseen stretches now in place.
  std::size_t unseenObstacles() const { return unseen_.size(); }

  // The planner's newest sample (target, q, phi), for tests and diagnostics; null when Idle.
  const PlanSample* planSample() const { return planner_ ? &planner_->current() : nullptr; }

 private:
  // One pass's share of the routine clock.
  double passDuration_s() const;
  // The fraction of the routine's path length (all passes) the timed target has covered at `clock_s`.
  double pathFraction(double clock_s) const;
  // Books the path covered by the target since `from` (a path fraction) as washed, or as left out
  // (the arm was not following, or the target crossed a sensitive area, or an unseen patch the
  // commanded point went round farther than the sponge reaches).
  void tallyStep(double from, double to, bool arm_following, const Eigen::Vector2d& target, const Eigen::Vector2d& q,
                 double metres_per_unit);
  // Forward direction of the path's chord around arc fraction `along`.
  Eigen::Vector2d chord(double along) const;
  struct Unseen {
    Obstacle disk;
    double until_s = 0.0;  // routine clock by which the target is past it
  };
  // The routine's obstacles plus `unseen`; false (nothing changed) when the controller refuses them.
  bool applyObstacles(std::vector<Unseen> unseen);

  Routine routine_;
  PlannerMotionConfig config_;
  std::optional<RoutinePlanner> planner_;
  std::string error_;
  bool speed_paced_ = false;      // true: the routine gives m/s, rescaled by metres-per-unit
  double resume_elapsed_s_ = 0.0;  // since the last hold; >= ramp_s means full pace
  double heading_rad_ = 0.0;       // tool heading in canonical space, rate-limited
  Eigen::Vector2d direction_ = Eigen::Vector2d::UnitX();  // unit direction the commanded point last moved
  mutable std::vector<double> preview_times_s_;  // routine clock of each point of the last preview()
  std::vector<Unseen> unseen_;                   // around stretches the camera cannot see
  struct Skip {
    double from_s = 0.0;  // routine clock of the last mappable point before the stretch
    double to_s = 0.0;    // where the clock resumes
    bool finish = false;  // the stretch runs to the end of the routine
    Eigen::Vector2d where = Eigen::Vector2d::Constant(0.5);  // middle of the unseen stretch
  };
  std::optional<Skip> skip_;
  std::optional<Eigen::Vector2d> last_skip_q_;  // where q was when the last skip was taken
  // The routine clock jumps at a skip: a preview taken before it has times that no longer hold.
  std::uint64_t plan_generation_ = 0;
  mutable std::uint64_t preview_generation_ = 0;
  // Routine clock the plan has moved on alone (the arm not following) since the arm last followed.
  double unfollowed_s_ = 0.0;
  bool finished_early_ = false;  // the rest of the routine could not be seen
  WashTally tally_;
};

}  // namespace bath
