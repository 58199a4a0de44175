#include "engine/dmp_rhythmic.h"

#include "engine/dmp_demonstration.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxSubstep_s = 1e-3;

bool consistent(const DmpParameters& p) {
  const std::size_t n = p.centres.size();
  return p.kind == DmpKind::Rhythmic && n > 0 && p.widths.size() == n && p.weights[0].size() == n &&
         p.weights[1].size() == n && p.tau_s > 0.0 && p.alpha_z > 0.0 && std::isfinite(p.tau_s);
}

}  // namespace

RhythmicDmp::RhythmicDmp(DmpParameters params) : params_(std::move(params)), valid_(consistent(params_)) {
  tau_s_ = params_.tau_s > 0.0 ? params_.tau_s : 1.0;
  anchor_ = params_.goal;
  reset(params_.goal);
}

std::optional<RhythmicDmp> RhythmicDmp::learnFromDemonstration(const std::vector<TimedPoint>& demo, double period_s,
                                                               int basis_count, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<RhythmicDmp> {
    if (error) *error = "rhythmic DMP: " + why;
    return std::nullopt;
  };
  if (const std::string why = checkDemonstration(demo, 8); !why.empty()) return fail(why);
  if (basis_count < 3 || basis_count > 500) return fail("basis count must be between 3 and 500");
  const double span = demo.back().t_s - demo.front().t_s;
  const double period = period_s > 0.0 ? period_s : span;
  if (!std::isfinite(period)) return fail("period is not finite");
  const double periods = span / period;
  if (periods < 1.0 - 1e-6 || std::abs(periods - std::round(periods)) > 1e-3) {
    return fail("demonstration must cover a whole number of periods (it covers " + std::to_string(periods) + ")");
  }

  DmpParameters p;
  p.kind = DmpKind::Rhythmic;
  p.tau_s = period / kTwoPi;
  p.scaling = {ForcingScale::Unscaled, ForcingScale::Unscaled};
  for (int i = 0; i < basis_count; ++i) p.centres.push_back(kTwoPi * i / basis_count);
  // Von Mises width: neighbours (2 pi / N apart) meet at about exp(-2 pi^2 * 2 / N) ~ e^-1 for N = 40.
  p.widths.assign(basis_count, 2.0 * basis_count);
  const UniformDemonstration u =
      resampleDemonstration(demo, std::max<int>(400, static_cast<int>(demo.size())), DemoBoundary::Periodic);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& y : u.y) mean += y;
  mean /= static_cast<double>(u.y.size());
  p.goal = mean;
  p.start = u.y.front();
  const double tau = p.tau_s;
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> num(basis_count, 0.0);
    std::vector<double> den(basis_count, 0.0);
    for (std::size_t k = 0; k < u.y.size(); ++k) {
      const double phase = std::fmod(u.t_s[k] / tau, kTwoPi);
      const double f = tau * tau * u.ydd[k][axis] -
                       p.alpha_z * (p.beta_z * (p.goal[axis] - u.y[k][axis]) - tau * u.yd[k][axis]);
      for (int i = 0; i < basis_count; ++i) {
        const double psi = std::exp(p.widths[i] * (std::cos(phase - p.centres[i]) - 1.0));
        num[i] += psi * f;
        den[i] += psi;
      }
    }
    p.weights[axis].resize(basis_count);
    for (int i = 0; i < basis_count; ++i) p.weights[axis][i] = den[i] > 1e-300 ? num[i] / den[i] : 0.0;
  }
  return RhythmicDmp(std::move(p));
}

double RhythmicDmp::period_s() const { return kTwoPi * tau_s_; }

void RhythmicDmp::setTau(double tau_s) {
  if (tau_s > 0.0 && std::isfinite(tau_s)) tau_s_ = tau_s;
}

void RhythmicDmp::reset(const Eigen::Vector2d& y0, double phase_rad) {
  z_.setZero();
  state_ = DmpState{};
  state_.y = y0;
  state_.phase = phase_rad;
}

Eigen::Vector2d RhythmicDmp::forcing(double phase) const {
  if (!valid_) return Eigen::Vector2d::Zero();
  double sum = 0.0;
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < params_.centres.size(); ++i) {
    const double psi = std::exp(params_.widths[i] * (std::cos(phase - params_.centres[i]) - 1.0));
    sum += psi;
    weighted += psi * Eigen::Vector2d(params_.weights[0][i], params_.weights[1][i]);
  }
  return sum > 1e-300 ? Eigen::Vector2d(amplitude_ * weighted / sum) : Eigen::Vector2d::Zero();
}

void RhythmicDmp::integrate(double h_s) {
  const Eigen::Vector2d zd =
      (params_.alpha_z * (params_.beta_z * (anchor_ - state_.y) - z_) + forcing(state_.phase)) / tau_s_;
  z_ += zd * h_s;
  state_.y += z_ / tau_s_ * h_s;
  state_.yd = z_ / tau_s_;
  state_.ydd = zd / tau_s_;
  // Keep the phase in [0, 2 pi) so long replays do not lose precision.
  state_.phase = std::fmod(state_.phase + h_s / tau_s_, kTwoPi);
  state_.t_s += h_s;
}

const DmpState& RhythmicDmp::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return state_;
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstep_s)));
  for (int k = 0; k < n; ++k) integrate(dt_s / n);
  return state_;
}

std::vector<TimedPoint> RhythmicDmp::rollout(double dt_s, double duration_s) {
  std::vector<TimedPoint> out;
  if (!(dt_s > 0.0)) return out;
  const long steps = static_cast<long>(std::floor(duration_s / dt_s + 1e-9));
  out.push_back({state_.t_s, state_.y});
  for (long k = 1; k <= steps; ++k) {
    step(dt_s);
    out.push_back({state_.t_s, state_.y});
  }
  return out;
}

}  // namespace bath
