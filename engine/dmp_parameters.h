// The plain, serialisable content of a 2-D Dynamic Movement Primitive (discrete or rhythmic): gains, time
// constant, start/goal, basis functions and learned weights (one weight vector per axis, shared phase).
// Routine files store it (see engine/dmp_json.h); DiscreteDmp and RhythmicDmp replay it.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace bath {

// Zero is "invalid" so that a default-constructed parameter set is never replayed by mistake.
enum class DmpKind : int { Invalid = 0, Discrete, Rhythmic };

// How an axis's forcing term scales with a new start/goal. Ijspeert's (g - y0) factor is degenerate when the
// demonstration starts and ends at the same coordinate (a drawn loop), so such an axis keeps the learned
// amplitude instead of collapsing to a straight line.
enum class ForcingScale : int { Unscaled = 0, GoalDistance };

// One point of a demonstration, e.g. a carer's drawing on the GUI canvas, in canonical units.
struct TimedPoint {
  double t_s = 0.0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct DmpParameters {
  DmpKind kind = DmpKind::Invalid;
  double alpha_z = 25.0;
  double beta_z = 25.0 / 4.0;   // critically damped transformation system
  double alpha_x = 25.0 / 3.0;  // discrete phase decay: x(tau) = exp(-alpha_x) ~ 2.4e-4
  // Discrete: duration of the demonstration. Rhythmic: period / (2 pi).
  double tau_s = 1.0;
  // Discrete: y0 and g of the demonstration. Rhythmic: goal is the anchor (centre of oscillation).
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  std::array<ForcingScale, 2> scaling{ForcingScale::GoalDistance, ForcingScale::GoalDistance};
  // Basis functions: discrete psi_i(x) = exp(-h_i (x - c_i)^2); rhythmic psi_i(phi) = exp(h_i (cos(phi - c_i) - 1)).
  std::vector<double> centres;
  std::vector<double> widths;
  std::array<std::vector<double>, 2> weights;
};

}  // namespace bath
