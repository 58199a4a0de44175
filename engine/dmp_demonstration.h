// Helpers shared by the discrete and rhythmic DMP learners: checking a demonstration (a drawing's
// timestamped points) and resampling it uniformly in time with finite-difference derivatives.
#pragma once

#include "engine/dmp_parameters.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace bath {

struct UniformDemonstration {
  double dt_s = 0.0;
  std::vector<double> t_s;  // from 0
  std::vector<Eigen::Vector2d> y, yd, ydd;
};

// Empty when usable; otherwise one line: too few points, non-finite values, or times not strictly increasing.
std::string checkDemonstration(const std::vector<TimedPoint>& demo, std::size_t min_points);

// Linear interpolation onto `samples` equally spaced times. Periodic: the samples cover [t0, tN) and the
// derivatives wrap around (for whole periods); otherwise [t0, tN] with one-sided differences at the ends.
enum class DemoBoundary : int { Open = 0, Periodic };
UniformDemonstration resampleDemonstration(const std::vector<TimedPoint>& demo, int samples, DemoBoundary boundary);

}  // namespace bath
