#include "engine/dmp_discrete.h"

#include "engine/dmp_demonstration.h"

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

// Below this |g - y0| (canonical units) an axis is treated as returning to its start (see ForcingScale).
constexpr double kDegenerateAmplitude = 1e-2;
constexpr double kMaxSubstep_s = 1e-3;

bool consistent(const DmpParameters& p) {
  const std::size_t n = p.centres.size();
  return p.kind == DmpKind::Discrete && n > 0 && p.widths.size() == n && p.weights[0].size() == n &&
         p.weights[1].size() == n && p.tau_s > 0.0 && p.alpha_x > 0.0 && p.alpha_z > 0.0 && std::isfinite(p.tau_s);
}

}  // namespace

DiscreteDmp::DiscreteDmp(DmpParameters params) : params_(std::move(params)), valid_(consistent(params_)) {
  tau_s_ = params_.tau_s > 0.0 ? params_.tau_s : 1.0;
  reset();
}

std::optional<DiscreteDmp> DiscreteDmp::learnFromDemonstration(const std::vector<TimedPoint>& demo, int basis_count,
                                                               std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<DiscreteDmp> {
    if (error) *error = "discrete DMP: " + why;
    return std::nullopt;
  };
  if (const std::string why = checkDemonstration(demo, 5); !why.empty()) return fail(why);
  if (basis_count < 2 || basis_count > 500) return fail("basis count must be between 2 and 500");

  DmpParameters p;
  p.kind = DmpKind::Discrete;
  p.tau_s = demo.back().t_s - demo.front().t_s;
  p.start = demo.front().p;
  p.goal = demo.back().p;
  // Centres equally spaced in time along the decaying phase; each width reaches the neighbouring centre at e^-2.
  for (int i = 0; i < basis_count; ++i) p.centres.push_back(std::exp(-p.alpha_x * i / (basis_count - 1)));
  for (int i = 0; i < basis_count; ++i) {
    const double gap = i + 1 < basis_count ? p.centres[i] - p.centres[i + 1] : p.centres[i - 1] - p.centres[i];
    p.widths.push_back(2.0 / (gap * gap));
  }
  const UniformDemonstration u = resampleDemonstration(demo, std::max<int>(400, static_cast<int>(demo.size())),
                                                       DemoBoundary::Open);
  const double tau = p.tau_s;
  for (int axis = 0; axis < 2; ++axis) {
    const double amplitude = p.goal[axis] - p.start[axis];
    p.scaling[axis] = std::abs(amplitude) >= kDegenerateAmplitude ? ForcingScale::GoalDistance : ForcingScale::Unscaled;
    const double scale = p.scaling[axis] == ForcingScale::GoalDistance ? amplitude : 1.0;
    std::vector<double> num(basis_count, 0.0);
    std::vector<double> den(basis_count, 0.0);
    for (std::size_t k = 0; k < u.y.size(); ++k) {
      const double x = std::exp(-p.alpha_x * u.t_s[k] / tau);
      // Target forcing from tau z' = alpha_z (beta_z (g - y) - z) + f with z = tau y'.
      const double f = tau * tau * u.ydd[k][axis] -
                       p.alpha_z * (p.beta_z * (p.goal[axis] - u.y[k][axis]) - tau * u.yd[k][axis]);
      const double s = x * scale;
      for (int i = 0; i < basis_count; ++i) {
        const double psi = std::exp(-p.widths[i] * (x - p.centres[i]) * (x - p.centres[i]));
        num[i] += s * psi * f;
        den[i] += s * s * psi;
      }
    }
    p.weights[axis].resize(basis_count);
    for (int i = 0; i < basis_count; ++i) p.weights[axis][i] = den[i] > 1e-300 ? num[i] / (den[i] + 1e-12) : 0.0;
  }
  return DiscreteDmp(std::move(p));
}

void DiscreteDmp::setTau(double tau_s) {
  if (tau_s > 0.0 && std::isfinite(tau_s)) tau_s_ = tau_s;
}

void DiscreteDmp::reset() { reset(params_.start, params_.goal); }

void DiscreteDmp::reset(const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  start_ = start;
  goal_ = goal;
  z_.setZero();
  state_ = DmpState{};
  state_.y = start;
  state_.phase = 1.0;
}

Eigen::Vector2d DiscreteDmp::forcing(double x) const {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (!valid_) return f;
  double sum = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < params_.centres.size(); ++i) {
    const double psi = std::exp(-params_.widths[i] * (x - params_.centres[i]) * (x - params_.centres[i]));
    sum += psi;
    weighted += psi * Eigen::Vector2d(params_.weights[0][i], params_.weights[1][i]);
  }
  if (sum <= 1e-300) return f;
  for (int axis = 0; axis < 2; ++axis) {
    const double scale = params_.scaling[axis] == ForcingScale::GoalDistance ? goal_[axis] - start_[axis] : 1.0;
    f[axis] = weighted[axis] / sum * x * scale;
  }
  return f;
}

void DiscreteDmp::integrate(double h_s) {
  const double x = state_.phase;
  const Eigen::Vector2d zd = (params_.alpha_z * (params_.beta_z * (goal_ - state_.y) - z_) + forcing(x)) / tau_s_;
  // Semi-implicit Euler: velocity first, then position with the new velocity (stable for the stiff spring).
  z_ += zd * h_s;
  state_.y += z_ / tau_s_ * h_s;
  state_.yd = z_ / tau_s_;
  state_.ydd = zd / tau_s_;
  state_.phase = x * std::exp(-params_.alpha_x * h_s / tau_s_);  // exact phase decay
  state_.t_s += h_s;
}

const DmpState& DiscreteDmp::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return state_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstep_s)));
  for (int k = 0; k < n; ++k) integrate(dt_s / n);
  return state_;
}

std::vector<TimedPoint> DiscreteDmp::rollout(double dt_s, double duration_s) {
  reset(start_, goal_);
  std::vector<TimedPoint> out;
  if (!(dt_s > 0.0)) return out;
  const long steps = static_cast<long>(std::floor(duration_s / dt_s + 1e-9));
  out.push_back({0.0, state_.y});
  for (long k = 1; k <= steps; ++k) {
    step(dt_s);
    out.push_back({k * dt_s, state_.y});
  }
  return out;
}

}  // namespace bath
