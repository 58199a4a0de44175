// Time parametrisation of a canonical path: q_d(t) and its velocity from a speed or a duration per pass,
// a number of repetitions, and a smooth (raised-cosine) start and stop so the target never jumps in velocity.
#pragma once

#include "engine/canonical_path.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace bath {

enum class PaceMode : int { DurationPerPass = 0, Speed };

struct TimingSpec {
  PaceMode pace = PaceMode::DurationPerPass;
  double pass_duration_s = 30.0;  // used with DurationPerPass: one pass, ramps included
  double speed_per_s = 0.05;      // used with Speed: canonical units per second while cruising
  int repetitions = 1;            // passes over the path
  // Length of the smooth speed-up and slow-down. Shortened automatically when a leg is too short.
  double ramp_s = 1.0;
};

// An open path is repeated back and forth (it would otherwise jump from its end to its start), so every pass
// starts and ends at rest. A closed path is repeated forwards without stopping between passes.
enum class RepetitionOrder : int { BackAndForth = 0, Forward };

struct TimedTarget {
  Eigen::Vector2d position = Eigen::Vector2d::Constant(0.5);
  Eigen::Vector2d velocity_per_s = Eigen::Vector2d::Zero();
  double progress = 0.0;  // 0..1 over the whole routine
  int pass = 0;           // 0-based pass index
  double along = 0.0;     // arc-length fraction of `position` along the path (0..1, backwards passes run 1 -> 0)
};

class PathTiming {
 public:
  PathTiming() = default;
  // nullopt and a one-line *error for an empty path, a non-positive duration or speed, fewer than one
  // repetition or a negative ramp.
  static std::optional<PathTiming> create(const CanonicalPath& path, const TimingSpec& spec, std::string* error);

  double totalDuration_s() const { return total_s_; }
  RepetitionOrder order() const { return order_; }
  const CanonicalPath& path() const { return path_; }
  const TimingSpec& spec() const { return spec_; }
  // The target at routine time t (clamped to [0, total]).
  TimedTarget at(double t_s) const;

 private:
  struct Leg {
    double start_s = 0.0;
    double duration_s = 0.0;
    double length_passes = 0.0;  // path traversals covered by this leg
    double ramp_s = 0.0;
    double cruise_passes_per_s = 0.0;
    double start_passes = 0.0;
  };
  // Distance (in passes) and its rate at time tau into a leg.
  static void legProfile(const Leg& leg, double tau_s, double* passes, double* passes_per_s);

  CanonicalPath path_;
  TimingSpec spec_;
  RepetitionOrder order_ = RepetitionOrder::BackAndForth;
  std::vector<Leg> legs_;
  double total_s_ = 0.0;
};

}  // namespace bath
