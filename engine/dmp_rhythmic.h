// A 2-D rhythmic Dynamic Movement Primitive for periodic scrubbing: phase tau phi' = 1, von Mises basis
// functions, learned from a demonstration of whole periods, converging to its limit cycle from any start.
#pragma once

#include "engine/dmp_discrete.h"
#include "engine/dmp_parameters.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace bath {

class RhythmicDmp {
 public:
  explicit RhythmicDmp(DmpParameters params);

  // Learns from timestamped points covering whole periods of length period_s (<= 0: the demonstration is
  // exactly one period). The anchor is the mean position. nullopt and a one-line *error on bad input.
  static std::optional<RhythmicDmp> learnFromDemonstration(const std::vector<TimedPoint>& demo, double period_s,
                                                           int basis_count, std::string* error);

  bool isValid() const { return valid_; }
  const DmpParameters& parameters() const { return params_; }
  double period_s() const;
  // Temporal scaling: the period becomes 2 pi tau.
  void setTau(double tau_s);
  double tau() const { return tau_s_; }
  // Moves the centre of oscillation; amplitude scales the forcing term (1 = as demonstrated).
  void setAnchor(const Eigen::Vector2d& anchor) { anchor_ = anchor; }
  void setAmplitude(double amplitude) { amplitude_ = amplitude; }
  // Starts at y0 at rest with phase phi0.
  void reset(const Eigen::Vector2d& y0, double phase_rad = 0.0);
  const DmpState& step(double dt_s);
  const DmpState& state() const { return state_; }
  // Continues from the current state for `duration_s`, one point per dt (the current point first).
  std::vector<TimedPoint> rollout(double dt_s, double duration_s);

 private:
  Eigen::Vector2d forcing(double phase) const;
  void integrate(double h_s);

  DmpParameters params_;
  bool valid_ = false;
  double tau_s_ = 1.0;
  double amplitude_ = 1.0;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();
  DmpState state_;
};

}  // namespace bath
