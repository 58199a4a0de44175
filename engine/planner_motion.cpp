#include "engine/planner_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

// The same heading rules as ConstantSpeedMotion: the chord over a stretch of path, turned at no
// more than 1 rad/s, so the tool neither spins at a zig-zag's peaks nor trips the safety filter's
// turn-rate rule.
constexpr double kHeadingHalfSpan = 0.06;
constexpr double kMaxHeadingRate_rad_s = 1.0;
// RoutinePlanner ignores non-positive speed factors; the resume ramp starts from this crawl.
constexpr double kMinPace = 0.02;

double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

PlannerMotion::PlannerMotion(const Routine& routine, PlannerMotionConfig config)
    : routine_(routine), config_(config) {
  config_.ramp_s = std::max(0.0, config_.ramp_s);
  if (!(config_.nominal_metres_per_unit > 0.0)) config_.nominal_metres_per_unit = 0.4;
  TimingSpec spec;
  spec.repetitions = std::max(1, routine_.repetitions);
  spec.ramp_s = config_.ramp_s;
  speed_paced_ = !(routine_.duration_s > 0.0);
  if (speed_paced_) {
    spec.pace = PaceMode::Speed;
    spec.speed_per_s = routine_.speed_m_s / config_.nominal_metres_per_unit;
  } else {
    spec.pace = PaceMode::DurationPerPass;
    spec.pass_duration_s = routine_.duration_s;
  }
  auto timing = PathTiming::create(routine_.path, spec, &error_);
  if (!timing) return;
  RoutinePlanner planner(std::move(*timing), config_.navigation);
  if (!planner.setObstacles(routine_.obstacles, &error_)) return;
  planner_.emplace(std::move(planner));
  reset();
}

void PlannerMotion::reset() {
  resume_elapsed_s_ = config_.ramp_s;  // the timed path ramps up by itself at the start
  if (!planner_) return;
  planner_->setSpeedFactor(1.0);
  const PlanSample s = planner_->start();
  heading_rad_ = angleOf(chord(s.along));
}

MotionSample PlannerMotion::step(const MotionStepInput& input) {
  if (!planner_ || planner_->finished() || !(input.dt_s > 0.0)) return current();
  // m/s -> canonical units/s: the plan was timed for the nominal region size.
  double pace = 1.0;
  if (speed_paced_) {
    if (!(input.metres_per_unit > 0.0)) return current();  // region size unknown: cannot time it
    pace = config_.nominal_metres_per_unit / input.metres_per_unit;
  }
  // After a hold the target resumes smoothly (smoothstep) rather than at full speed at once.
  resume_elapsed_s_ += input.dt_s;
  if (config_.ramp_s > 0.0 && resume_elapsed_s_ < config_.ramp_s) {
    const double x = resume_elapsed_s_ / config_.ramp_s;
    pace *= std::max(kMinPace, x * x * (3.0 - 2.0 * x));
  }
  planner_->setSpeedFactor(pace);
  const PlanSample s = planner_->step(input.dt_s);
  const double wanted = angleOf(chord(s.along));
  const double turn = std::remainder(wanted - heading_rad_, 2.0 * std::numbers::pi);
  const double max_turn = kMaxHeadingRate_rad_s * input.dt_s;
  heading_rad_ += std::clamp(turn, -max_turn, max_turn);
  return current();
}

Eigen::Vector2d PlannerMotion::chord(double along) const {
  const CanonicalPath& path = routine_.path;
  const double h = path.length() > 0.0 ? kHeadingHalfSpan / path.length() : 0.0;
  const Eigen::Vector2d c = path.at(std::min(1.0, along + h)) - path.at(std::max(0.0, along - h));
  return c.norm() > 1e-9 ? Eigen::Vector2d(c.normalized()) : path.tangentAt(along);
}

MotionSample PlannerMotion::current() const {
  MotionSample sample;
  sample.tangent = Eigen::Vector2d(std::cos(heading_rad_), std::sin(heading_rad_));
  if (!planner_) {
    sample.point = routine_.path.empty() ? Eigen::Vector2d::Constant(0.5) : routine_.path.at(0.0);
    sample.status = MotionStatus::Idle;
    return sample;
  }
  const PlanSample& s = planner_->current();
  sample.point = s.q;
  sample.progress = std::clamp(s.progress, 0.0, 1.0);
  sample.status = s.state == PlanState::Finished ? MotionStatus::Finished
                  : s.state == PlanState::Idle   ? MotionStatus::Idle
                                                 : MotionStatus::Moving;
  return sample;
}

std::vector<Eigen::Vector2d> PlannerMotion::preview(int max_points) const {
  std::vector<Eigen::Vector2d> points;
  if (!planner_ || max_points < 2) return points;
  const PathTiming& timing = planner_->timing();
  const double total_s = timing.totalDuration_s();
  const double now_s = planner_->routineClock_s();
  // The rest of the current pass (one pass ahead for a closed path run forwards): the whole
  // remaining routine would draw every repetition on top of each other.
  const int reps = std::max(1, timing.spec().repetitions);
  const double pass_s = total_s / reps;
  double end_s = now_s + pass_s;
  if (timing.order() == RepetitionOrder::BackAndForth && pass_s > 0.0)
    end_s = std::min(end_s, (std::floor(now_s / pass_s + 1e-9) + 1.0) * pass_s);
  end_s = std::min(end_s, total_s);
  points.reserve(static_cast<std::size_t>(max_points));
  points.push_back(planner_->current().q);
  const auto& obstacles = planner_->controller().obstacles();
  for (int i = 1; i < max_points; ++i) {
    Eigen::Vector2d p = timing.at(now_s + (end_s - now_s) * i / (max_points - 1)).position;
    // Where the target crosses an obstacle, the commanded point goes round it: show it outside.
    for (const Obstacle& o : obstacles)
      if (o.contains(p)) p = o.pushedOutside(p, 0.05);
    points.push_back(p);
  }
  return points;
}

}  // namespace bath
