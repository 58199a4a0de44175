// Properties of the navigation-function controller, shown on simulated runs: analytic gradients, phi as a
// Lyapunov function, free space never left, convergence to the goal ball, detours round obstacles, bounded
// speed when the target jumps, and escape from saddle points.
#include "engine/navigation_controller.h"
#include "engine/path_library.h"
#include "engine/routine_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace bath {
namespace {

constexpr double kDt = 0.01;  // the streaming engine's 100 Hz cycle

RoutinePlanner sinusoidPlanner(double pass_s, const std::vector<Obstacle>& obstacles, const NavigationParams& p = {}) {
  std::string error;
  auto path = makeLibraryPath("sinusoid", &error);
  TimingSpec spec;
  spec.pass_duration_s = pass_s;
  auto timing = PathTiming::create(*path, spec, &error);
  RoutinePlanner planner(*timing, p);
  EXPECT_TRUE(planner.setObstacles(obstacles, &error)) << error;
  return planner;
}

TEST(NavigationController, analytic_gradient_and_time_derivative_match_finite_differences) {
  NavigationController c;
  std::string error;
  ASSERT_TRUE(c.setObstacles({Obstacle::disk({0.3, 0.6}, 0.08, 0.02),
                              Obstacle::ellipse({0.7, 0.35}, 0.15, 0.05, 0.6, 0.01)},
                             &error))
      << error;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.02, 0.98);
  std::uniform_real_distribution<double> vel(-0.3, 0.3);
  int checked = 0;
  double worst_rel = 0.0;
  for (int k = 0; k < 2000 && checked < 300; ++k) {
    const Eigen::Vector2d q(uni(rng), uni(rng));
    const Eigen::Vector2d target(uni(rng), uni(rng));
    const Eigen::Vector2d v(vel(rng), vel(rng));
    if (!c.isFree(q)) continue;
    for (const double kappa : {1.0, 2.0, 3.5}) {
      NavigationParams p;
      p.kappa = kappa;
      NavigationController ck(p);
      ASSERT_TRUE(ck.setObstacles(c.obstacles(), &error));
      const NavigationField f = ck.evaluate(q, target, v);
      const double h = 1e-6;
      Eigen::Vector2d fd;
      for (int i = 0; i < 2; ++i) {
        Eigen::Vector2d dq = Eigen::Vector2d::Zero();
        dq[i] = h;
        fd[i] = (ck.evaluate(q + dq, target, v).phi - ck.evaluate(q - dq, target, v).phi) / (2 * h);
      }
      // d phi/dt through the target moving at v: phi(q, q_d + v h).
      const double fd_t = (ck.evaluate(q, target + v * h, v).phi - ck.evaluate(q, target - v * h, v).phi) / (2 * h);
      const double scale = 1e-3 + f.gradient.norm();
      worst_rel = std::max(worst_rel, (fd - f.gradient).norm() / scale);
      EXPECT_LT((fd - f.gradient).norm(), 1e-5 * scale) << "q=" << q.transpose() << " kappa=" << kappa;
      EXPECT_NEAR(fd_t, f.time_derivative, 1e-5 * (1e-3 + std::abs(f.time_derivative)));
      Eigen::Vector2d grad_beta;
      ck.beta(q, &grad_beta);
      Eigen::Vector2d fd_beta;
      for (int i = 0; i < 2; ++i) {
        Eigen::Vector2d dq = Eigen::Vector2d::Zero();
        dq[i] = h;
        fd_beta[i] = (ck.beta(q + dq, nullptr) - ck.beta(q - dq, nullptr)) / (2 * h);
      }
      EXPECT_LT((fd_beta - grad_beta).norm(), 1e-6 * (1.0 + grad_beta.norm()));
    }
    ++checked;
  }
  EXPECT_EQ(checked, 300);
  std::printf("[ measured ] worst relative gradient error vs finite differences: %.2e\n", worst_rel);
}

TEST(NavigationController, phi_never_increases_towards_a_static_target_behind_an_obstacle) {
  NavigationController c;
  std::string error;
  ASSERT_TRUE(c.setObstacles({Obstacle::disk({0.5, 0.5}, 0.12, 0.03)}, &error));
  const Eigen::Vector2d target(0.52, 0.85);
  c.reset({0.45, 0.15});
  double prev = 1.0;
  double worst_increase = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const NavigationStep s = c.step(target, Eigen::Vector2d::Zero(), kDt);
    worst_increase = std::max(worst_increase, s.phi - prev);
    EXPECT_LE(s.phi, prev + 1e-9) << "step " << k;
    EXPECT_LE(s.phi_dot_bound, 1e-12);
    prev = s.phi;
  }
  EXPECT_LT((c.q() - target).norm(), c.params().goal_radius);
  std::printf("[ measured ] static target: largest phi increase over one step %.2e\n", worst_increase);
}

TEST(NavigationController, phi_never_increases_along_a_moving_target_beyond_integration_error) {
  // V' = b + u.a <= 0 holds wherever |a| >= r with the uncapped law; inside that threshold V may grow while q
  // lags within the ball (the ball the proof converges to). A high cap keeps the approach from far off and the
  // detour round the disk uncapped. Each 10 ms step is re-integrated from the same state with 400 sub-steps
  // (the target moving on at its velocity): that refined flow must not raise phi, and the gap to the coarse
  // step is the integration error.
  NavigationParams p;
  p.substeps = 10;
  p.max_speed_per_s = 5.0;
  RoutinePlanner planner = sinusoidPlanner(40.0, {Obstacle::disk({0.5, 0.5}, 0.1)}, p);
  NavigationParams fine_params = p;
  fine_params.substeps = 400;
  NavigationController c(p);
  NavigationController fine(fine_params);
  std::string error;
  ASSERT_TRUE(c.setObstacles(planner.controller().obstacles(), &error));
  ASSERT_TRUE(fine.setObstacles(planner.controller().obstacles(), &error));
  const PathTiming& timing = planner.timing();
  c.reset(timing.at(0.0).position + Eigen::Vector2d(0.3, 0.1));
  int guaranteed = 0;
  int total = 0;
  double worst_refined = -1.0;
  double worst_coarse = -1.0;
  double worst_gap = 0.0;
  for (double t = 0.0; t < timing.totalDuration_s(); t += kDt) {
    const TimedTarget now = timing.at(t);
    const Eigen::Vector2d moved_target = now.position + now.velocity_per_s * kDt;
    fine.reset(c.q());
    const NavigationStep s = c.step(now.position, now.velocity_per_s, kDt);
    const NavigationStep f = fine.step(now.position, now.velocity_per_s, kDt);
    ++total;
    const NavigationField start = c.evaluate(s.q_from, now.position, now.velocity_per_s);
    const NavigationField end = fine.evaluate(fine.q(), moved_target, now.velocity_per_s);
    if (start.gradient.norm() < p.goal_radius || end.gradient.norm() < p.goal_radius || f.speed_capped ||
        f.step_shortened || f.saddle_push) {
      continue;
    }
    ++guaranteed;
    EXPECT_LE(s.phi_dot_bound, 1e-9) << "t=" << t;  // the law itself: V' <= 0 at the start of the step
    const double refined_change = end.phi - s.phi;
    const double coarse_change = c.evaluate(c.q(), moved_target, now.velocity_per_s).phi - s.phi;
    worst_refined = std::max(worst_refined, refined_change);
    worst_coarse = std::max(worst_coarse, coarse_change);
    worst_gap = std::max(worst_gap, std::abs(coarse_change - refined_change));
    EXPECT_LE(refined_change, 1e-9) << "t=" << t << " phi=" << s.phi;
  }
  EXPECT_GT(guaranteed, 100);
  std::printf("[ measured ] moving target: %d of %d steps in the guaranteed regime; largest phi change over a"
              " step %.2e refined, %.2e at 10 x 1 ms (integration error up to %.2e)\n",
              guaranteed, total, worst_refined, worst_coarse, worst_gap);
}

TEST(NavigationController, q_never_enters_an_inflated_obstacle_nor_leaves_the_square) {
  const std::vector<std::vector<Obstacle>> scenes = {
      {Obstacle::disk({0.5, 0.5}, 0.1, 0.02)},
      {Obstacle::disk({0.3, 0.3}, 0.08, 0.02), Obstacle::disk({0.7, 0.7}, 0.08, 0.02)},
      {Obstacle::ellipse({0.5, 0.45}, 0.3, 0.05, 0.0, 0.02)},  // an elongated injury across the path
      {Obstacle::ellipse({0.4, 0.6}, 0.2, 0.04, 0.8, 0.01), Obstacle::disk({0.8, 0.2}, 0.06)},
  };
  int rows = 0;
  for (const auto& info : libraryPaths()) {
    for (const auto& scene : scenes) {
      std::string error;
      auto path = makeLibraryPath(info.name, &error);
      TimingSpec spec;
      spec.pass_duration_s = 20.0;
      spec.repetitions = 2;
      auto timing = PathTiming::create(*path, spec, &error);
      RoutinePlanner planner(*timing);
      ASSERT_TRUE(planner.setObstacles(scene, &error)) << error;
      PlanSample s = planner.start();
      while (s.state != PlanState::Finished) {
        ASSERT_TRUE(planner.controller().isFree(s.q)) << info.name << " t=" << s.t_s << " q=" << s.q.transpose();
        for (const auto& o : scene) ASSERT_GT(o.value(s.q), 0.0);
        ASSERT_GT(s.q.minCoeff(), 0.0);
        ASSERT_LT(s.q.maxCoeff(), 1.0);
        ASSERT_TRUE(std::isfinite(s.phi));
        s = planner.step(kDt);
        ++rows;
      }
    }
  }
  EXPECT_GT(rows, 10000);
}

TEST(NavigationController, without_an_obstacle_q_falls_within_the_goal_radius_and_stays) {
  for (const std::string name : {"sinusoid", "spiral", "circles", "raster"}) {
    std::string error;
    auto path = makeLibraryPath(name, &error);
    TimingSpec spec;
    spec.pass_duration_s = 40.0;
    auto timing = PathTiming::create(*path, spec, &error);
    NavigationController c;
    c.reset(timing->at(0.0).position + Eigen::Vector2d(0.15, -0.05));  // start well off the path
    double entered_s = -1.0;
    double worst_after = 0.0;
    double worst_settled = 0.0;  // from one second after entering: the steady tracking error
    for (double t = 0.0; t < timing->totalDuration_s(); t += kDt) {
      const TimedTarget now = timing->at(t);
      const double err = (c.q() - now.position).norm();
      if (entered_s < 0.0 && err < c.params().goal_radius) entered_s = t;
      if (entered_s >= 0.0) worst_after = std::max(worst_after, err);
      if (entered_s >= 0.0 && t > entered_s + 1.0) worst_settled = std::max(worst_settled, err);
      c.step(now.position, now.velocity_per_s, kDt);
    }
    ASSERT_GE(entered_s, 0.0) << name;
    EXPECT_LT(entered_s, 3.0) << name;
    EXPECT_LT(worst_after, c.params().goal_radius) << name;
    std::printf("[ measured ] %s: inside r=%.3f after %.2f s, worst error afterwards %.4f (%.4f from 1 s later)\n",
                name.c_str(), c.params().goal_radius, entered_s, worst_after, worst_settled);
  }
}

TEST(NavigationController, with_an_obstacle_across_the_sinusoid_q_goes_round_it_and_rejoins_the_target) {
  const Obstacle disk = Obstacle::disk({0.5, 0.5}, 0.1, 0.02);
  RoutinePlanner planner = sinusoidPlanner(30.0, {disk});
  PlanSample s = planner.start();
  double last_target_inside_s = -1.0;
  double max_err = 0.0;
  double min_clearance = 1.0;
  std::vector<PlanSample> samples;
  while (s.state != PlanState::Finished) {
    samples.push_back(s);
    if (disk.contains(s.target)) last_target_inside_s = s.t_s;
    max_err = std::max(max_err, (s.q - s.target).norm());
    min_clearance = std::min(min_clearance, (s.q - disk.centre).norm() - 0.12);
    s = planner.step(kDt);
  }
  ASSERT_GT(last_target_inside_s, 0.0) << "the sinusoid must cross the disk for this test to mean anything";
  EXPECT_GT(max_err, 0.1);         // it really left the target to go round
  EXPECT_GT(min_clearance, 0.0);   // and never touched the inflated disk
  double rejoined_s = -1.0;
  double worst_after = 0.0;
  for (const auto& p : samples) {
    if (p.t_s <= last_target_inside_s) continue;
    const double err = (p.q - p.target).norm();
    if (rejoined_s < 0.0 && err < planner.controller().params().goal_radius) rejoined_s = p.t_s;
    if (rejoined_s >= 0.0) worst_after = std::max(worst_after, err);
  }
  ASSERT_GT(rejoined_s, 0.0);
  EXPECT_LT(rejoined_s - last_target_inside_s, 3.0);
  EXPECT_LT(worst_after, planner.controller().params().goal_radius);
  std::printf("[ measured ] obstacle across sinusoid: max detour %.3f, min clearance %.4f, rejoined %.2f s after"
              " the target left the disk, worst error afterwards %.4f\n",
              max_err, min_clearance, rejoined_s - last_target_inside_s, worst_after);
}

TEST(NavigationController, a_target_that_jumps_is_followed_without_a_speed_spike_above_the_cap) {
  NavigationController c;
  c.reset({0.2, 0.2});
  const double cap = c.params().max_speed_per_s;
  Eigen::Vector2d target(0.2, 0.2);
  double max_speed = 0.0;
  for (int k = 0; k < 1500; ++k) {
    if (k == 100) target = {0.8, 0.7};  // a carer drags the routine ahead
    const NavigationStep s = c.step(target, Eigen::Vector2d::Zero(), kDt);
    max_speed = std::max(max_speed, (s.q - s.q_from).norm() / kDt);
    EXPECT_LE(s.u.norm(), cap * (1 + 1e-12));
  }
  EXPECT_LE(max_speed, cap * (1 + 1e-9));
  EXPECT_LT((c.q() - target).norm(), c.params().goal_radius);

  // The carer triples the pace mid-routine: the target velocity jumps, q's speed stays capped.
  RoutinePlanner planner = sinusoidPlanner(60.0, {});
  PlanSample s = planner.start();
  double max_q_speed = 0.0;
  while (s.state != PlanState::Finished) {
    if (s.t_s > 10.0 && planner.speedFactor() == 1.0) planner.setSpeedFactor(3.0);
    const Eigen::Vector2d before = s.q;
    s = planner.step(kDt);
    max_q_speed = std::max(max_q_speed, (s.q - before).norm() / kDt);
  }
  EXPECT_LE(max_q_speed, cap * (1 + 1e-9));
  std::printf("[ measured ] jump: peak |q'| %.4f (cap %.2f); pace x3: peak |q'| %.4f\n", max_speed, cap, max_q_speed);
}

TEST(NavigationController, a_start_on_a_saddle_is_pushed_off_and_still_reaches_the_target) {
  // Target straight behind a disk, q on the far side on the same line: by symmetry the gradient flow would
  // slide to the saddle behind the disk and stop there.
  NavigationController c;
  std::string error;
  ASSERT_TRUE(c.setObstacles({Obstacle::disk({0.5, 0.5}, 0.15)}, &error));
  const Eigen::Vector2d target(0.5, 0.85);
  c.reset({0.5, 0.15});
  int pushes = 0;
  for (int k = 0; k < 12000 && (c.q() - target).norm() >= c.params().goal_radius; ++k) {
    if (c.step(target, Eigen::Vector2d::Zero(), kDt).saddle_push) ++pushes;
  }
  EXPECT_GT(pushes, 0);
  EXPECT_LT((c.q() - target).norm(), c.params().goal_radius);

  // Without the push the same start stays on the symmetry line and never arrives.
  NavigationParams no_push;
  no_push.saddle_push_speed_per_s = 0.0;
  NavigationController stuck(no_push);
  ASSERT_TRUE(stuck.setObstacles({Obstacle::disk({0.5, 0.5}, 0.15)}, &error));
  stuck.reset({0.5, 0.15});
  for (int k = 0; k < 12000; ++k) stuck.step(target, Eigen::Vector2d::Zero(), kDt);
  EXPECT_GT((stuck.q() - target).norm(), 0.3);
  std::printf("[ measured ] saddle: %d pushes; without them q stalls at (%.3f, %.3f)\n", pushes, stuck.q().x(),
              stuck.q().y());
}

TEST(NavigationController, bad_obstacles_are_refused_and_a_start_inside_one_is_moved_out) {
  NavigationController c;
  std::string error;
  EXPECT_FALSE(c.setObstacles({Obstacle::disk({1.2, 0.5}, 0.1)}, &error));
  EXPECT_NE(error.find("outside"), std::string::npos) << error;
  EXPECT_FALSE(c.setObstacles({Obstacle::disk({0.5, 0.5}, -0.1)}, &error));
  EXPECT_NE(error.find("radius"), std::string::npos) << error;
  EXPECT_FALSE(c.setObstacles({Obstacle::disk({0.4, 0.5}, 0.1), Obstacle::disk({0.55, 0.5}, 0.1)}, &error));
  EXPECT_NE(error.find("overlaps"), std::string::npos) << error;
  EXPECT_FALSE(c.setObstacles({Obstacle::disk({0.4, 0.5}, 0.05), Obstacle::ellipse({0.6, 0.5}, 0.2, 0.03, 0.0)},
                              &error));
  ASSERT_TRUE(c.setObstacles({Obstacle::ellipse({0.5, 0.5}, 0.2, 0.05, 0.3, 0.02)}, &error)) << error;
  const Eigen::Vector2d q = c.reset({0.52, 0.5});
  EXPECT_TRUE(c.isFree(q));
  EXPECT_LT((q - Eigen::Vector2d(0.52, 0.5)).norm(), 0.3);
}

}  // namespace
}  // namespace bath
