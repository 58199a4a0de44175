// A 2-D discrete Dynamic Movement Primitive (Ijspeert et al. 2013): learned from one demonstration by locally
// weighted regression, replayed step by step with temporal scaling (tau) and a new start and goal.
#pragma once

#include "engine/dmp_parameters.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace bath {

struct DmpState {
  double t_s = 0.0;
  double phase = 1.0;  // discrete: x in (0, 1]; rhythmic: phi in radians
  Eigen::Vector2d y = Eigen::Vector2d::Zero();
  Eigen::Vector2d yd = Eigen::Vector2d::Zero();   // dy/dt
  Eigen::Vector2d ydd = Eigen::Vector2d::Zero();  // d2y/dt2
};

class DiscreteDmp {
 public:
  // kind must be Discrete and the basis/weight sizes consistent; otherwise the DMP replays a plain spring to
  // the goal (no forcing) and isValid() is false.
  explicit DiscreteDmp(DmpParameters params);

  // Learns from timestamped points (at least 5, strictly increasing times, finite). The demonstration is
  // resampled uniformly in time; nullopt and a one-line *error otherwise.
  static std::optional<DiscreteDmp> learnFromDemonstration(const std::vector<TimedPoint>& demo, int basis_count,
                                                           std::string* error);

  bool isValid() const { return valid_; }
  const DmpParameters& parameters() const { return params_; }
  // Temporal scaling: tau = 2 * demonstration tau replays the same curve in twice the time.
  void setTau(double tau_s);
  double tau() const { return tau_s_; }
  // Starts a replay at rest at `start` towards `goal` (the demonstration's own when omitted).
  void reset();
  void reset(const Eigen::Vector2d& start, const Eigen::Vector2d& goal);
  // Advances by dt (integrated with fixed sub-steps of at most 1 ms).
  const DmpState& step(double dt_s);
  const DmpState& state() const { return state_; }
  // Replays from the last reset's start and goal for `duration_s`, one point per dt (the first at t = 0).
  std::vector<TimedPoint> rollout(double dt_s, double duration_s);

 private:
  Eigen::Vector2d forcing(double x) const;
  void integrate(double h_s);

  DmpParameters params_;
  bool valid_ = false;
  double tau_s_ = 1.0;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();  // scaled velocity tau * dy/dt
  DmpState state_;
};

}  // namespace bath
