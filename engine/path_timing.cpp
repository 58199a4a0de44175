#include "engine/path_timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {

std::optional<PathTiming> PathTiming::create(const CanonicalPath& path, const TimingSpec& spec, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<PathTiming> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (path.empty() || path.length() <= 0.0) return fail("timing: path \"" + path.name() + "\" is empty");
  if (spec.repetitions < 1) return fail("timing: repetitions must be at least 1");
  if (!(spec.ramp_s >= 0.0) || !std::isfinite(spec.ramp_s)) return fail("timing: ramp must be a non-negative time");
  if (spec.pace == PaceMode::DurationPerPass && !(spec.pass_duration_s > 0.0 && std::isfinite(spec.pass_duration_s))) {
    return fail("timing: duration per pass must be positive");
  }
  if (spec.pace == PaceMode::Speed && !(spec.speed_per_s > 0.0 && std::isfinite(spec.speed_per_s))) {
    return fail("timing: speed must be positive");
  }
  PathTiming t;
  t.path_ = path;
  t.spec_ = spec;
  t.order_ = path.isClosed() ? RepetitionOrder::Forward : RepetitionOrder::BackAndForth;
  const int legs = t.order_ == RepetitionOrder::Forward ? 1 : spec.repetitions;
  const double passes_per_leg = static_cast<double>(spec.repetitions) / legs;
  double clock_s = 0.0;
  for (int i = 0; i < legs; ++i) {
    Leg leg;
    leg.start_s = clock_s;
    leg.start_passes = passes_per_leg * i;
    leg.length_passes = passes_per_leg;
    if (spec.pace == PaceMode::DurationPerPass) {
      // The leg takes exactly its share of the duration; the cruise speed absorbs the ramps.
      leg.duration_s = spec.pass_duration_s * passes_per_leg;
      leg.ramp_s = std::min(spec.ramp_s, 0.5 * leg.duration_s);
      leg.cruise_passes_per_s = leg.length_passes / (leg.duration_s - leg.ramp_s);
    } else {
      leg.cruise_passes_per_s = spec.speed_per_s / path.length();
      const double cruise_only_s = leg.length_passes / leg.cruise_passes_per_s;
      leg.ramp_s = std::min(spec.ramp_s, cruise_only_s);
      // Each raised-cosine ramp covers half the distance cruising would in the same time.
      leg.duration_s = cruise_only_s + leg.ramp_s;
    }
    clock_s += leg.duration_s;
    t.legs_.push_back(leg);
  }
  t.total_s_ = clock_s;
  return t;
}

void PathTiming::legProfile(const Leg& leg, double tau_s, double* passes, double* passes_per_s) {
  const double v = leg.cruise_passes_per_s;
  const double tr = leg.ramp_s;
  const double tau = std::clamp(tau_s, 0.0, leg.duration_s);
  // Raised-cosine speed ramp: speed and acceleration both start at zero.
  const auto ramp = [&](double x, double* d, double* rate) {
    *rate = 0.5 * v * (1.0 - std::cos(std::numbers::pi * x / tr));
    *d = 0.5 * v * (x - tr / std::numbers::pi * std::sin(std::numbers::pi * x / tr));
  };
  if (tr > 0.0 && tau < tr) {
    ramp(tau, passes, passes_per_s);
  } else if (tr > 0.0 && tau > leg.duration_s - tr) {
    double d = 0.0;
    ramp(leg.duration_s - tau, &d, passes_per_s);
    *passes = leg.length_passes - d;
  } else {
    *passes = 0.5 * v * tr + v * (tau - tr);
    *passes_per_s = v;
  }
  *passes = std::clamp(*passes, 0.0, leg.length_passes);
}

TimedTarget PathTiming::at(double t_s) const {
  TimedTarget out;
  if (legs_.empty()) return out;
  const double t = std::clamp(t_s, 0.0, total_s_);
  std::size_t i = 0;
  while (i + 1 < legs_.size() && t >= legs_[i + 1].start_s) ++i;
  const Leg& leg = legs_[i];
  double passes = 0.0;
  double rate = 0.0;
  legProfile(leg, t - leg.start_s, &passes, &rate);
  const double sigma = leg.start_passes + passes;  // passes travelled since the start of the routine
  const int reps = spec_.repetitions;
  const int pass = std::clamp(static_cast<int>(std::floor(sigma)), 0, reps - 1);
  const double frac = std::clamp(sigma - pass, 0.0, 1.0);
  const bool backwards = order_ == RepetitionOrder::BackAndForth && pass % 2 == 1;
  const double s = backwards ? 1.0 - frac : frac;
  out.position = path_.at(s);
  out.velocity_per_s = (backwards ? -1.0 : 1.0) * rate * path_.length() * path_.tangentAt(s);
  out.pass = pass;
  out.along = s;
  out.progress = total_s_ > 0.0 ? t / total_s_ : 1.0;
  return out;
}

}  // namespace bath
