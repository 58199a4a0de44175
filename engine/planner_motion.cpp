#include "engine/planner_motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
// Temporary obstacles around unseen stretches: clearance beyond the unmappable points (canonical
// units, at least this, or 60 % of the preview's point spacing) and the largest radius tried.
constexpr double kUnseenClearance = 0.03;
constexpr double kUnseenMaxRadius = 0.2;
// An unseen stretch ends where this many mappable preview points follow in a row.
constexpr std::size_t kStableAfter = 3;
constexpr double kMinTravelBetweenSkips = 0.05;  // canonical units q must cover between two skips
// Longer unseen stretches (canonical units) are skipped rather than gone round.
constexpr double kUnseenMaxDetourLength = 0.25;
// How far from a path point the sponge still washes it (half a washing sponge's width): the tally
// counts a detour round an unseen patch as washed where the commanded point stays this close.
constexpr double kSpongeReach_m = 0.03;
// New unmappable points this close to an existing temporary obstacle grow it instead.
constexpr double kUnseenMergeDistance = 0.1;

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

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
  if (!unseen_.empty()) applyObstacles({});
  skip_.reset();
  last_skip_q_.reset();
  ++plan_generation_;
  unfollowed_s_ = 0.0;
  finished_early_ = false;
  tally_ = {};
  planner_->setSpeedFactor(1.0);
  const PlanSample s = planner_->start();
  heading_rad_ = angleOf(chord(s.along));
  direction_ = Eigen::Vector2d(std::cos(heading_rad_), std::sin(heading_rad_));
}

MotionSample PlannerMotion::step(const MotionStepInput& input) {
  if (!planner_ || planner_->finished() || finished_early_ || !(input.dt_s > 0.0)) return current();
  // m/s -> canonical units/s: the plan was timed for the nominal region size.
  double pace = 1.0;
  if (speed_paced_) {
    if (!(input.metres_per_unit > 0.0)) return current();  // region size unknown: cannot time it
    // The tool's metres per unit in the direction the point moves: round a limb the tool, at its
    // stand-off, travels farther than the skin point (SurfaceMapper::toolMetresPerUnit).
    double metres = input.metres_per_unit;
    const Eigen::Vector2d& tool = input.tool_metres_per_unit;
    if (tool.allFinite() && tool.minCoeff() > 0.0) metres = std::max(metres, tool.cwiseProduct(direction_).norm());
    pace = config_.nominal_metres_per_unit / metres;
  }
  // After a hold the target resumes smoothly (smoothstep) rather than at full speed at once.
  resume_elapsed_s_ += input.dt_s;
  if (config_.ramp_s > 0.0 && resume_elapsed_s_ < config_.ramp_s) {
    const double x = resume_elapsed_s_ / config_.ramp_s;
    pace *= std::max(kMinPace, x * x * (3.0 - 2.0 * x));
  }
  planner_->setSpeedFactor(pace);
  const double clock_before = planner_->routineClock_s();
  const double covered_before = pathFraction(clock_before);
  const PlanSample s = planner_->step(input.dt_s);
  if (s.u.norm() > 1e-9) direction_ = s.u.normalized();
  else if (s.target_velocity_per_s.norm() > 1e-9) direction_ = s.target_velocity_per_s.normalized();
  tallyStep(covered_before, pathFraction(planner_->routineClock_s()), input.arm_following, s.target, s.q,
            input.metres_per_unit);
  // A whole pass gone by with the arm never able to follow: the passes repeat the same ground, so
  // nothing of the rest can be seen either. End here rather than hold the arm for the rest.
  unfollowed_s_ = input.arm_following ? 0.0 : unfollowed_s_ + (planner_->routineClock_s() - clock_before);
  if (unfollowed_s_ >= passDuration_s() && !planner_->finished()) {
    finished_early_ = true;
    skip_.reset();
    tally_.addLost(WashLoss::Unseen, 1.0 - pathFraction(planner_->routineClock_s()), s.target);
  }
  // The unseen stretch is behind: drop its obstacle once q can head straight for the target.
  std::vector<Unseen> kept;
  for (const Unseen& u : unseen_)
    if (planner_->routineClock_s() <= u.until_s ||
        distanceToSegment(u.disk.centre, s.q, s.target) <= u.disk.inflatedSemiAxes().maxCoeff())
      kept.push_back(u);
  if (kept.size() != unseen_.size()) applyObstacles(std::move(kept));
  if (skip_ && !finished_early_ && planner_->routineClock_s() >= skip_->from_s) {
    ++plan_generation_;
    const double covered = pathFraction(planner_->routineClock_s());
    if (skip_->finish) {
      finished_early_ = true;
      tally_.addLost(WashLoss::Unseen, 1.0 - covered, skip_->where);
    } else {
      planner_->skipClockTo(skip_->to_s);
      tally_.addLost(WashLoss::Unseen, pathFraction(planner_->routineClock_s()) - covered, skip_->where);
    }
    skip_.reset();
    last_skip_q_ = s.q;
  }
  const double wanted = angleOf(chord(s.along));
  const double turn = std::remainder(wanted - heading_rad_, 2.0 * std::numbers::pi);
  const double max_turn = kMaxHeadingRate_rad_s * input.dt_s;
  heading_rad_ += std::clamp(turn, -max_turn, max_turn);
  return current();
}

double PlannerMotion::passDuration_s() const {
  const PathTiming& timing = planner_->timing();
  return timing.totalDuration_s() / std::max(1, timing.spec().repetitions);
}

double PlannerMotion::pathFraction(double clock_s) const {
  const PathTiming& timing = planner_->timing();
  const TimedTarget t = timing.at(clock_s);
  const int reps = std::max(1, timing.spec().repetitions);
  const bool backwards = timing.order() == RepetitionOrder::BackAndForth && t.pass % 2 == 1;
  return std::clamp((t.pass + (backwards ? 1.0 - t.along : t.along)) / reps, 0.0, 1.0);
}

void PlannerMotion::tallyStep(double from, double to, bool arm_following, const Eigen::Vector2d& target,
                              const Eigen::Vector2d& q, double metres_per_unit) {
  const double covered = to - from;
  if (!(covered > 0.0)) return;
  if (!arm_following) {
    tally_.addLost(WashLoss::Unseen, covered, target);
    return;
  }
  // The timed target inside an obstacle: the commanded point is going round it, not washing there.
  for (const Obstacle& o : routine_.obstacles)
    if (o.contains(target)) {
      tally_.addLost(WashLoss::Sensitive, covered, target);
      return;
    }
  // Round an unseen patch the sponge still passes over the path wherever the commanded point stays
  // within its reach of the target; the rest of the detour (the patch itself) is not washed.
  const bool within_reach = metres_per_unit > 0.0 && (q - target).norm() * metres_per_unit <= kSpongeReach_m;
  for (const Unseen& u : unseen_)
    if (u.disk.contains(target) && !within_reach) {
      tally_.addLost(WashLoss::UnseenDetour, covered, target);
      return;
    }
  tally_.addWashed(covered);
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
  // Progress is how far through the routine it is (an early end is the end); what was washed of it
  // is the tally.
  sample.progress = finished_early_ ? 1.0 : std::clamp(s.progress, 0.0, 1.0);
  sample.tally = tally_;
  sample.status = s.state == PlanState::Finished || finished_early_ ? MotionStatus::Finished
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
  const double pass_s = passDuration_s();
  double end_s = now_s + pass_s;
  if (timing.order() == RepetitionOrder::BackAndForth && pass_s > 0.0)
    end_s = std::min(end_s, (std::floor(now_s / pass_s + 1e-9) + 1.0) * pass_s);
  end_s = std::min(end_s, total_s);
  points.reserve(static_cast<std::size_t>(max_points));
  points.push_back(planner_->current().q);
  preview_times_s_.assign(1, now_s);
  preview_generation_ = plan_generation_;
  const auto& obstacles = planner_->controller().obstacles();
  for (int i = 1; i < max_points; ++i) {
    Eigen::Vector2d p = timing.at(now_s + (end_s - now_s) * i / (max_points - 1)).position;
    // Where the target crosses an obstacle, the commanded point goes round it: show it outside.
    for (const Obstacle& o : obstacles)
      if (o.contains(p)) p = o.pushedOutside(p, 0.05);
    // The commanded point stays in the square (its boundary bounds the navigation function), so a
    // point pushed past an edge is looked at on the edge, not off the region where it maps as unseen.
    p = p.cwiseMax(0.0).cwiseMin(1.0);
    points.push_back(p);
    preview_times_s_.push_back(now_s + (end_s - now_s) * i / (max_points - 1));
  }
  return points;
}

bool PlannerMotion::applyObstacles(std::vector<Unseen> unseen) {
  std::vector<Obstacle> all = routine_.obstacles;
  for (const Unseen& u : unseen) all.push_back(u.disk);
  std::string why;
  if (!planner_->setObstacles(std::move(all), &why)) return false;
  unseen_ = std::move(unseen);
  return true;
}

std::string PlannerMotion::avoidUnmappable(const std::vector<Eigen::Vector2d>& points,
                                           const std::vector<bool>& mappable, double metres_per_unit) {
  const std::size_t n = points.size();
  if (!planner_ || planner_->finished() || finished_early_ || n < 3 || mappable.size() != n ||
      preview_times_s_.size() != n || preview_generation_ != plan_generation_)
    return {};
  // The first unmappable run ahead of the commanded point (index 0). A mappable point or two
  // between unmappable ones is taken for a flicker of the fit, not a way through.
  std::size_t first = 1;
  while (first < n && mappable[first]) ++first;
  if (first >= n) return {};
  // The stretch ends where kStableAfter mappable points follow in a row (or at the end).
  std::size_t after = first;  // first mappable point after the run, or n
  const auto stable = [&](std::size_t i) {
    for (std::size_t k = i; k < std::min(n, i + kStableAfter); ++k)
      if (!mappable[k]) return false;
    return true;
  };
  while (after < n && !stable(after)) ++after;
  // The stretch's extent and length up to `stop` (the first point kept after it, or n).
  Eigen::Vector2d lo, hi;
  double spacing = 0.0, length = 0.0;
  const auto measure = [&](std::size_t stop) {
    lo = hi = points[first];
    spacing = (points[first] - points[first - 1]).norm();
    length = 0.5 * spacing;
    for (std::size_t i = first; i < stop; ++i) {
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
      if (i > first) length += (points[i] - points[i - 1]).norm();
    }
    if (stop < n) {
      spacing = std::max(spacing, (points[stop] - points[stop - 1]).norm());
      length += 0.5 * (points[stop] - points[stop - 1]).norm();
    }
  };
  measure(after);
  const auto say = [&](const char* what, const Eigen::Vector2d& where) {
    char text[200];
    if (metres_per_unit > 0.0)
      std::snprintf(text, sizeof text, "%s %.0f cm of the path the camera cannot see (near canonical (%.2f, %.2f))", what,
                    std::max(1.0, 100.0 * length * metres_per_unit), where.x(), where.y());
    else
      std::snprintf(text, sizeof text, "%s a stretch of the path the camera cannot see (near canonical (%.2f, %.2f))",
                    what, where.x(), where.y());
    return std::string(text);
  };
  if (skip_) {
    // Already skipping: only an earlier start of the unseen stretch changes the plan.
    skip_->from_s = std::min(skip_->from_s, preview_times_s_[first - 1]);
    return {};
  }
  const Eigen::Vector2d q = planner_->current().q;
  if (after < n && length <= kUnseenMaxDetourLength) {
    // Unseen points on the detour round an earlier temporary obstacle grow that one.
    std::vector<Unseen> next = unseen_;
    std::size_t index = next.size();
    for (std::size_t k = 0; k < next.size(); ++k) {
      const double reach = next[k].disk.inflatedSemiAxes().maxCoeff() + kUnseenMergeDistance;
      if ((lo - next[k].disk.centre).norm() <= reach && (hi - next[k].disk.centre).norm() <= reach) index = k;
    }
    const bool grew = index < next.size();
    if (grew) {
      const Eigen::Vector2d r = Eigen::Vector2d::Constant(next[index].disk.inflatedSemiAxes().maxCoeff());
      lo = lo.cwiseMin(next[index].disk.centre - r);
      hi = hi.cwiseMax(next[index].disk.centre + r);
    }
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    double radius = 0.0;
    for (std::size_t i = first; i < after; ++i) radius = std::max(radius, (points[i] - centre).norm());
    if (grew) radius = std::max(radius, 0.5 * (hi - lo).maxCoeff());
    radius += std::max(kUnseenClearance, 0.6 * spacing);
    // Not too large, inside the square, clear of q and of the other obstacles.
    if (radius <= kUnseenMaxRadius && centre.minCoeff() >= 0.0 && centre.maxCoeff() <= 1.0 &&
        (q - centre).norm() > radius + 0.01) {
      const Unseen u{Obstacle::disk(centre, radius), std::max(grew ? next[index].until_s : 0.0, preview_times_s_[after])};
      if (grew) next[index] = u;
      else next.push_back(u);
      if (applyObstacles(std::move(next))) return grew ? std::string() : say("going round", centre);
    }
    if (grew) return {};
  }
  // Skip it: from the last mappable point before the stretch to the first one after it.
  Skip skip;
  skip.from_s = preview_times_s_[first - 1];
  // Seen ground after the stretch: the clock moves on to it. A far one is crossed the way a plan
  // moving on alone crosses unseen ground (the arm holds until the target maps again); ending the
  // pass instead would throw away the seen rest of it, all of the routine's rest on its last pass.
  if (after < n) {
    skip.to_s = preview_times_s_[after];
  } else {
    // No seen ground in the rest of this pass: the stretch runs to its end.
    measure(n);
    const PathTiming& timing = planner_->timing();
    const double total_s = timing.totalDuration_s();
    const double pass_s = passDuration_s();
    const double pass_end_s = pass_s > 0.0 ? (std::floor(skip.from_s / pass_s + 1e-9) + 1.0) * pass_s : total_s;
    if (pass_end_s >= total_s - 1e-9) skip.finish = true;
    // A back-and-forth pass retraces this one: the same point comes back at the mirrored time.
    else if (timing.order() == RepetitionOrder::BackAndForth) skip.to_s = 2.0 * pass_end_s - skip.from_s;
    else skip.to_s = pass_end_s;
  }
  // A skip right after the last one (the tool has not got anywhere since) would race the clock
  // through the passes with the arm standing still. Plan nothing: the target walks into the unseen
  // stretch at the routine's pace and the engine moves the plan on alone, with the arm held, until
  // it maps again (or, after a whole pass of nothing seen, the routine ends: see step()).
  if (last_skip_q_ && (q - *last_skip_q_).norm() < kMinTravelBetweenSkips) return {};
  skip.where = 0.5 * (lo + hi);
  skip_ = skip;
  return say(skip.finish ? "the routine ends early: skipping the last" : "skipping", 0.5 * (lo + hi));
}

}  // namespace bath
