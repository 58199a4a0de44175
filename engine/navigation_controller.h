// The behavioural motion controller of the paper (Section IV, restated in docs/method.md): a navigation
// function phi = gamma / (gamma^kappa + beta)^(1/kappa) towards a moving canonical target, obstacles as
// inflated disks and ellipses, the workspace boundary of [0,1]^2, and the control law u = -grad phi_tau.
// A step(dt) API with no threads: the streaming engine calls it once per cycle.
#pragma once

#include "engine/obstacle.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace bath {

struct NavigationParams {
  double kappa = 2.0;
  // Goal-ball radius r (canonical units). It is also the r of f(|a|^2, r^2) and r^2 g(b) g(|a|^2).
  double goal_radius = 0.02;
  // Speed cap on q, canonical units per second (a 0.5 m region and 0.1 m/s carer default give 0.2).
  double max_speed_per_s = 0.25;
  // The workspace is [m, 1-m]^2; its boundary function is zero on that square's edges.
  double workspace_margin = 0.0;
  // r1 of the paper's near-saddle set R = {lambda_min < 0 < lambda_max, |v_min . grad phi| < r1}.
  double saddle_gradient_threshold = 1e-2;
  // Speed of the push along the negative-curvature direction inside R (see NavigationController::step).
  double saddle_push_speed_per_s = 0.01;
  // Fixed Euler sub-steps per step(dt). Close to the target the feed-forward term b*a/f(.) has an effective
  // gain of about |q_d'| / |q - q_d| (hundreds per second at 1 mm lag): one Euler step per 10 ms cycle would
  // chatter; ten 1 ms sub-steps keep the gain-step product well below one.
  int substeps = 10;
  // No sub-step moves q by more than this fraction of its clearance to the nearest inflated obstacle or
  // workspace edge: phi is stiff there (beta -> 0) and a longer explicit step would overshoot.
  double clearance_step_fraction = 0.25;
};

// phi and its derivatives at one point, for one target state.
struct NavigationField {
  double phi = 1.0;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // a = grad_q phi
  double time_derivative = 0.0;                        // b = d phi / d t (through the moving target)
  double gamma = 0.0;                                  // |q - q_d|^2
  double beta = 0.0;                                   // boundary function times obstacle functions
};

struct NavigationStep {
  Eigen::Vector2d q_from = Eigen::Vector2d::Zero();  // q at the start of the step (where phi and u were taken)
  Eigen::Vector2d q = Eigen::Vector2d::Zero();       // q after the step
  Eigen::Vector2d u = Eigen::Vector2d::Zero();       // mean velocity over the step, (q - q_from) / dt
  double phi = 1.0;                                  // phi(q_from, t)
  double phi_dot_bound = 0.0;  // b + u.a with the first sub-step's u: the Lyapunov derivative at q_from
  bool speed_capped = false;   // |-grad phi_tau| exceeded the cap and was scaled down
  bool saddle_push = false;    // q was in the near-saddle set and got the documented push
  bool step_shortened = false;  // a sub-step was shortened near an obstacle or edge (clearance limit or exit)
};

class NavigationController {
 public:
  explicit NavigationController(const NavigationParams& params = {});

  // Replaces the obstacles. false and a one-line *error when one is malformed, its centre lies outside
  // [0,1]^2, or two of them overlap once inflated (their product would turn positive inside both).
  bool setObstacles(std::vector<Obstacle> obstacles, std::string* error);
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const NavigationParams& params() const { return params_; }

  // Places q at q0, moved to the nearest free point when q0 lies inside an inflated obstacle or outside the
  // workspace. Returns the q actually used.
  Eigen::Vector2d reset(const Eigen::Vector2d& q0);
  const Eigen::Vector2d& q() const { return q_; }

  // One step of q' = u towards `target` moving at `target_velocity_per_s`, integrated with `substeps` fixed
  // Euler sub-steps (the target moves on linearly in between); |u| is capped in each. phi is reported at the
  // starting q. A sub-step that would end outside free space is halved until it does not (q never enters an
  // inflated obstacle nor leaves the workspace). The flags are set when any sub-step needed them.
  NavigationStep step(const Eigen::Vector2d& target, const Eigen::Vector2d& target_velocity_per_s, double dt_s);

  // phi, grad phi and d phi/dt at q (analytic).
  NavigationField evaluate(const Eigen::Vector2d& q, const Eigen::Vector2d& target,
                           const Eigen::Vector2d& target_velocity_per_s) const;
  // The paper's control law u = -grad phi_tau, before the speed cap.
  Eigen::Vector2d controlLaw(const NavigationField& field) const;
  // True when q is strictly inside the workspace and outside every inflated obstacle.
  bool isFree(const Eigen::Vector2d& q) const;
  // beta = boundary * product of obstacle functions, with its gradient.
  double beta(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) const;
  // Distance from q to the nearest inflated obstacle border or workspace edge (first order for ellipses).
  double clearance(const Eigen::Vector2d& q) const;
  // The workspace boundary function: 16 x'(1-x') y'(1-y') in the margin-shrunk square, 1 at its centre.
  double boundary(const Eigen::Vector2d& q, Eigen::Vector2d* gradient) const;

 private:
  // One Euler sub-step of length h from q_; returns the velocity used and sets out's flags.
  Eigen::Vector2d substep(const Eigen::Vector2d& target, const Eigen::Vector2d& target_velocity_per_s, double h_s,
                          NavigationStep* out, double* phi_dot_bound);

  NavigationParams params_;
  std::vector<Obstacle> obstacles_;
  Eigen::Vector2d q_ = Eigen::Vector2d::Constant(0.5);
};

}  // namespace bath
