#include "engine/constant_speed_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

// Half the stretch of path (canonical units) whose chord gives the tool heading.
constexpr double kHeadingHalfSpan = 0.06;
// The heading turns towards that chord no faster than this: the tool must not spin round at the
// tight turns of a zig-zag, whatever the speed.
constexpr double kMaxHeadingRate_rad_s = 1.0;

double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

ConstantSpeedMotion::ConstantSpeedMotion(const Routine& routine, double ramp_s)
    : path_(routine.path),
      speed_m_s_(routine.speed_m_s),
      duration_s_(routine.duration_s),
      repetitions_(std::max(1, routine.repetitions)),
      ramp_s_(std::max(0.0, ramp_s)) {
  reset();
}

void ConstantSpeedMotion::reset() {
  pass_ = 0;
  s_ = 0.0;
  ramp_elapsed_s_ = 0.0;
  finished_ = false;
  tally_ = {};
  heading_rad_ = path_.empty() ? 0.0 : angleOf(chord(0.0));
}

double ConstantSpeedMotion::fullRate(double metres_per_unit) const {
  if (path_.empty()) return 0.0;
  if (duration_s_ > 0.0) return 1.0 / duration_s_;
  const double length_m = path_.length() * metres_per_unit;
  return length_m > 1e-9 ? speed_m_s_ / length_m : 0.0;
}

MotionSample ConstantSpeedMotion::step(const MotionStepInput& input) {
  if (finished_ || path_.empty() || !(input.dt_s > 0.0)) return current();
  const double rate = fullRate(input.metres_per_unit);
  if (rate <= 0.0) return current();
  ramp_elapsed_s_ += input.dt_s;
  const double progress_before = current().progress;
  // Smooth start: smoothstep of the time since start (or since the last hold).
  double factor = 1.0;
  if (ramp_s_ > 0.0 && ramp_elapsed_s_ < ramp_s_) {
    const double x = ramp_elapsed_s_ / ramp_s_;
    factor = x * x * (3.0 - 2.0 * x);
  }
  // Smooth end of the last pass: constant deceleration over the braking distance of one ramp,
  // with a floor so the path is always completed.
  if (pass_ == repetitions_ - 1 && ramp_s_ > 0.0) {
    const double braking = 0.5 * rate * ramp_s_;
    const double remaining = 1.0 - s_;
    if (remaining < braking) factor = std::min(factor, std::max(0.05, std::sqrt(remaining / braking)));
  }
  s_ += factor * rate * input.dt_s;
  const double pass_fraction = std::min(s_, 1.0);
  const double wanted = angleOf(chord(pass_ % 2 == 1 ? 1.0 - pass_fraction : pass_fraction));
  const double turn = std::remainder(wanted - heading_rad_, 2.0 * std::numbers::pi);
  const double max_turn = kMaxHeadingRate_rad_s * input.dt_s;
  heading_rad_ += std::clamp(turn, -max_turn, max_turn);
  if (s_ >= 1.0) {
    if (pass_ + 1 < repetitions_) {
      ++pass_;
      s_ -= 1.0;
      s_ = std::min(s_, 1.0);
    } else {
      s_ = 1.0;
      finished_ = true;
    }
  }
  MotionSample now = current();
  // Arc length is what the progress measures here: all of it washed while the arm follows.
  if (input.arm_following) tally_.addWashed(now.progress - progress_before);
  else tally_.addLost(WashLoss::Unseen, now.progress - progress_before, now.point);
  now.tally = tally_;
  return now;
}

Eigen::Vector2d ConstantSpeedMotion::chord(double along) const {
  // The chord over a stretch of the path, not the instantaneous tangent: a zig-zag's tangent turns
  // half a revolution at every peak, and the tool should not spin with it. The forward direction
  // is kept on backward passes too, so the heading is continuous where a pass reverses.
  const double h = path_.length() > 0.0 ? kHeadingHalfSpan / path_.length() : 0.0;
  const Eigen::Vector2d chord = path_.at(std::min(1.0, along + h)) - path_.at(std::max(0.0, along - h));
  return chord.norm() > 1e-9 ? Eigen::Vector2d(chord.normalized()) : path_.tangentAt(along);
}

MotionSample ConstantSpeedMotion::current() const {
  MotionSample sample;
  const bool backwards = pass_ % 2 == 1;
  const double along = backwards ? 1.0 - s_ : s_;
  sample.point = path_.at(along);
  sample.tangent = Eigen::Vector2d(std::cos(heading_rad_), std::sin(heading_rad_));
  sample.progress = std::clamp((pass_ + s_) / repetitions_, 0.0, 1.0);
  sample.status = finished_ ? MotionStatus::Finished : path_.empty() ? MotionStatus::Idle : MotionStatus::Moving;
  sample.tally = tally_;
  return sample;
}

std::vector<Eigen::Vector2d> ConstantSpeedMotion::preview(int max_points) const {
  std::vector<Eigen::Vector2d> points;
  if (path_.empty() || max_points < 2) return points;
  const bool backwards = pass_ % 2 == 1;
  points.reserve(static_cast<std::size_t>(max_points));
  for (int i = 0; i < max_points; ++i) {
    const double s = s_ + (1.0 - s_) * i / (max_points - 1);
    points.push_back(path_.at(backwards ? 1.0 - s : s));
  }
  return points;
}

}  // namespace bath
