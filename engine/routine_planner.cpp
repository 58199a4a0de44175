#include "engine/routine_planner.h"

#include <cmath>

namespace bath {

RoutinePlanner::RoutinePlanner(PathTiming timing, const NavigationParams& params)
    : timing_(std::move(timing)), controller_(params) {}

void RoutinePlanner::setSpeedFactor(double factor) {
  if (factor > 0.0 && std::isfinite(factor)) speed_factor_ = factor;
}

PlanSample RoutinePlanner::start() {
  routine_clock_s_ = 0.0;
  wall_s_ = 0.0;
  settle_started_s_ = 0.0;
  controller_.reset(timing_.at(0.0).position);
  current_ = sampleNow();
  current_.state = PlanState::Running;
  return current_;
}

PlanSample RoutinePlanner::sampleNow() {
  const TimedTarget target = timing_.at(routine_clock_s_);
  PlanSample s;
  s.t_s = wall_s_;
  s.target = target.position;
  const bool timed_path_over = routine_clock_s_ >= timing_.totalDuration_s();
  s.target_velocity_per_s = timed_path_over ? Eigen::Vector2d::Zero() : Eigen::Vector2d(speed_factor_ * target.velocity_per_s);
  s.q = controller_.q();
  const NavigationField field = controller_.evaluate(s.q, s.target, s.target_velocity_per_s);
  s.phi = field.phi;
  s.progress = target.progress;
  s.along = target.along;
  s.state = current_.state;
  return s;
}

void RoutinePlanner::skipClockTo(double clock_s) {
  if (current_.state != PlanState::Running || !(clock_s > routine_clock_s_)) return;
  routine_clock_s_ = std::min(clock_s, timing_.totalDuration_s());
  const PlanSample previous = current_;
  current_ = sampleNow();
  current_.u = previous.u;
  current_.state = previous.state;
}

PlanSample RoutinePlanner::step(double dt_s) {
  if (current_.state == PlanState::Idle || current_.state == PlanState::Finished || !(dt_s > 0.0)) return current_;
  const NavigationStep st = controller_.step(current_.target, current_.target_velocity_per_s, dt_s);
  wall_s_ += dt_s;
  routine_clock_s_ = std::min(routine_clock_s_ + speed_factor_ * dt_s, timing_.totalDuration_s());
  const PlanState previous = current_.state;
  current_ = sampleNow();
  current_.u = st.u;
  current_.speed_capped = st.speed_capped;
  current_.saddle_push = st.saddle_push;
  current_.state = previous;
  if (routine_clock_s_ >= timing_.totalDuration_s()) {
    if (previous == PlanState::Running) {
      current_.state = PlanState::Settling;
      settle_started_s_ = wall_s_;
    }
    const bool arrived = (current_.q - current_.target).norm() < controller_.params().goal_radius;
    if (arrived || wall_s_ - settle_started_s_ >= settle_timeout_s_) current_.state = PlanState::Finished;
  }
  return current_;
}

}  // namespace bath
