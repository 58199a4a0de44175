#include "engine/navigation_controller.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

double fSwitch(double c, double s) { return c >= s ? c : s; }
double gSquash(double c) { return c / (1.0 + std::abs(c)); }

// Two inflated obstacles overlap when a point of one border lies inside the other (checked both ways on a
// fine sampling of the borders; exact for disks through the centre distance).
bool overlap(const Obstacle& a, const Obstacle& b) {
  if (a.shape == ObstacleShape::Disk && b.shape == ObstacleShape::Disk) {
    return (a.centre - b.centre).norm() < a.inflatedSemiAxes().x() + b.inflatedSemiAxes().x();
  }
  const auto borderInside = [](const Obstacle& p, const Obstacle& q) {
    const Eigen::Vector2d ab = p.inflatedSemiAxes();
    const double c = std::cos(p.angle_rad);
    const double s = std::sin(p.angle_rad);
    for (int k = 0; k < 256; ++k) {
      const double t = 2.0 * std::numbers::pi * k / 256.0;
      const Eigen::Vector2d local(ab.x() * std::cos(t), ab.y() * std::sin(t));
      const Eigen::Vector2d pt = p.centre + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
      if (q.contains(pt)) return true;
    }
    return q.contains(p.centre);
  };
  return borderInside(a, b) || borderInside(b, a);
}

}  // namespace

NavigationController::NavigationController(const NavigationParams& params) : params_(params) {}

bool NavigationController::setObstacles(std::vector<Obstacle> obstacles, std::string* error) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    std::string why = o.validate();
    if (why.empty() && (o.centre.x() < 0.0 || o.centre.x() > 1.0 || o.centre.y() < 0.0 || o.centre.y() > 1.0)) {
      why = "obstacle centre lies outside the canonical square [0,1]^2";
    }
    for (std::size_t j = 0; why.empty() && j < i; ++j) {
      if (overlap(obstacles[j], o)) why = "overlaps obstacle " + std::to_string(j + 1) + " once inflated; merge them";
    }
    if (!why.empty()) {
      if (error) *error = "obstacle " + std::to_string(i + 1) + ": " + why;
      return false;
    }
  }
  obstacles_ = std::move(obstacles);
  return true;
}

Eigen::Vector2d NavigationController::reset(const Eigen::Vector2d& q0) {
  const double lo = params_.workspace_margin + 1e-6;
  const double hi = 1.0 - params_.workspace_margin - 1e-6;
  Eigen::Vector2d q = q0.allFinite() ? q0 : Eigen::Vector2d::Constant(0.5);
  q = q.cwiseMax(lo).cwiseMin(hi);
  // Obstacles are disjoint, so one push per obstacle suffices unless the push crosses the workspace edge.
  for (const auto& o : obstacles_) q = o.pushedOutside(q, 1e-3).cwiseMax(lo).cwiseMin(hi);
  q_ = q;
  return q_;
}

double NavigationController::boundary(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) const {
  const double m = params_.workspace_margin;
  const double w = 1.0 - 2.0 * m;
  // Normalised coordinates in [0,1] across the workspace; 16 x(1-x) y(1-y) is 1 at the centre.
  const double x = (q.x() - m) / w;
  const double y = (q.y() - m) / w;
  const double px = x * (1.0 - x);
  const double py = y * (1.0 - y);
  if (gradient) *gradient = Eigen::Vector2d(16.0 * (1.0 - 2.0 * x) * py / w, 16.0 * px * (1.0 - 2.0 * y) / w);
  return 16.0 * px * py;
}

double NavigationController::beta(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) const {
  // Product rule over all factors: grad(prod) = sum_k grad(f_k) * prod_{j != k} f_j.
  std::vector<double> values;
  std::vector<Eigen::Vector2d> grads;
  values.reserve(obstacles_.size() + 1);
  grads.reserve(obstacles_.size() + 1);
  Eigen::Vector2d g;
  values.push_back(boundary(q, &g));
  grads.push_back(g);
  for (const auto& o : obstacles_) {
    values.push_back(o.value(q, &g));
    grads.push_back(g);
  }
  double product = 1.0;
  for (double v : values) product *= v;
  if (gradient) {
    gradient->setZero();
    for (std::size_t k = 0; k < values.size(); ++k) {
      double others = 1.0;
      for (std::size_t j = 0; j < values.size(); ++j) {
        if (j != k) others *= values[j];
      }
      *gradient += others * grads[k];
    }
  }
  return product;
}

bool NavigationController::isFree(const Eigen::Vector2d& q) const {
  if (!q.allFinite()) return false;
  const double lo = params_.workspace_margin;
  const double hi = 1.0 - params_.workspace_margin;
  if (q.x() <= lo || q.x() >= hi || q.y() <= lo || q.y() >= hi) return false;
  return std::none_of(obstacles_.begin(), obstacles_.end(), [&](const Obstacle& o) { return o.contains(q); });
}

double NavigationController::clearance(const Eigen::Vector2d& q) const {
  const double lo = params_.workspace_margin;
  const double hi = 1.0 - params_.workspace_margin;
  double c = std::min({q.x() - lo, hi - q.x(), q.y() - lo, hi - q.y()});
  for (const auto& o : obstacles_) {
    Eigen::Vector2d g;
    const double v = o.value(q, &g);
    // beta_i / |grad beta_i|: exact distance to first order, and (d^2 - rho^2)/(2d) <= d - rho for a disk.
    c = std::min(c, g.norm() > 1e-12 ? v / g.norm() : v);
  }
  return c;
}

NavigationField NavigationController::evaluate(const Eigen::Vector2d& q, const Eigen::Vector2d& target,
                                               const Eigen::Vector2d& target_velocity_per_s) const {
  NavigationField out;
  const Eigen::Vector2d e = q - target;
  out.gamma = e.squaredNorm();
  Eigen::Vector2d grad_beta;
  out.beta = beta(q, &grad_beta);
  const double kappa = params_.kappa;
  const double d = std::pow(out.gamma, kappa) + out.beta;
  if (!(d > 0.0) || out.beta <= 0.0) {
    // On or beyond the border of free space phi is 1 by continuity; no trustworthy gradient there.
    out.phi = 1.0;
    return out;
  }
  out.phi = out.gamma * std::pow(d, -1.0 / kappa);
  // grad phi = D^(-1/k - 1) (beta grad gamma - (gamma/k) grad beta), D = gamma^k + beta; beta does not
  // depend on t, so d phi/dt has the same form with d gamma/dt = -2 e . q_d'.
  const double common = std::pow(d, -1.0 / kappa - 1.0);
  const Eigen::Vector2d grad_gamma = 2.0 * e;
  out.gradient = common * (out.beta * grad_gamma - (out.gamma / kappa) * grad_beta);
  out.time_derivative = common * out.beta * (-2.0 * e.dot(target_velocity_per_s));
  return out;
}

Eigen::Vector2d NavigationController::controlLaw(const NavigationField& field) const {
  const Eigen::Vector2d& a = field.gradient;
  const double b = field.time_derivative;
  const double a2 = a.squaredNorm();
  const double r2 = params_.goal_radius * params_.goal_radius;
  // f(.) >= r^2 and |g(b) g(|a|^2)| < 1, so the denominator stays positive (method.md).
  const double den = fSwitch(a2, r2) - r2 * gSquash(b) * gSquash(a2);
  return -(a + b * a / den);
}

NavigationStep NavigationController::step(const Eigen::Vector2d& target, const Eigen::Vector2d& target_velocity_per_s,
                                          double dt_s) {
  NavigationStep out;
  out.q_from = q_;
  out.phi = evaluate(q_, target, target_velocity_per_s).phi;
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    out.q = q_;
    return out;
  }
  const int n = std::max(1, params_.substeps);
  const double h = dt_s / n;
  for (int k = 0; k < n; ++k) {
    double phi_dot = 0.0;
    substep(target + target_velocity_per_s * (k * h), target_velocity_per_s, h, &out, &phi_dot);
    if (k == 0) out.phi_dot_bound = phi_dot;
  }
  out.q = q_;
  out.u = (out.q - out.q_from) / dt_s;
  return out;
}

Eigen::Vector2d NavigationController::substep(const Eigen::Vector2d& target, const Eigen::Vector2d& target_velocity_per_s,
                                              double h_s, NavigationStep* out, double* phi_dot_bound) {
  const NavigationField field = evaluate(q_, target, target_velocity_per_s);
  Eigen::Vector2d u = controlLaw(field);

  // Near-saddle set R of the paper: indefinite Hessian and a gradient almost orthogonal to the direction of
  // negative curvature. There the flow can crawl along the saddle's stable manifold, so we add a small push
  // along that direction, signed to go downhill (v.a <= 0): phi then decreases to first and second order.
  // Skipped inside the goal ball, where phi has its minimum and no saddle.
  if (std::sqrt(field.gamma) >= params_.goal_radius && field.beta > 0.0 && params_.saddle_push_speed_per_s > 0.0) {
    constexpr double h = 1e-5;
    Eigen::Matrix2d hessian;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq[k] = h;
      // Central differences of the analytic gradient, symmetrised below.
      hessian.col(k) = (evaluate(q_ + dq, target, target_velocity_per_s).gradient -
                        evaluate(q_ - dq, target, target_velocity_per_s).gradient) / (2.0 * h);
    }
    hessian = 0.5 * (hessian + hessian.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hessian);
    const Eigen::Vector2d lambda = eig.eigenvalues();  // ascending
    if (eig.info() == Eigen::Success && lambda.x() < 0.0 && lambda.y() > 0.0) {
      Eigen::Vector2d v = eig.eigenvectors().col(0);
      if (std::abs(v.dot(field.gradient)) < params_.saddle_gradient_threshold) {
        // Deterministic side when v.a is exactly zero: to the left of the way to the target.
        const Eigen::Vector2d to_target = target - q_;
        const double side = v.dot(field.gradient) != 0.0 ? -v.dot(field.gradient)
                                                         : v.dot(Eigen::Vector2d(-to_target.y(), to_target.x()));
        if (side < 0.0) v = -v;
        u += params_.saddle_push_speed_per_s * v;
        out->saddle_push = true;
      }
    }
  }

  const double speed = u.norm();
  if (speed > params_.max_speed_per_s) {
    u *= params_.max_speed_per_s / speed;
    out->speed_capped = true;
  }
  if (!u.allFinite()) u.setZero();
  *phi_dot_bound = field.time_derivative + u.dot(field.gradient);

  double fraction = 1.0;
  const double room = params_.clearance_step_fraction * clearance(q_);
  const double travel = u.norm() * h_s;
  if (params_.clearance_step_fraction > 0.0 && travel > room && room > 0.0) {
    fraction = room / travel;
    out->step_shortened = true;
  }
  Eigen::Vector2d next = q_ + fraction * u * h_s;
  for (int halvings = 0; halvings < 30 && !isFree(next); ++halvings) {
    fraction *= 0.5;
    next = q_ + fraction * u * h_s;
    out->step_shortened = true;
  }
  if (isFree(next)) q_ = next;
  return u;
}

}  // namespace bath
