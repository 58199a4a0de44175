// PlannerMotion: the navigation-function planner behind the engine's MotionSource seam.
#include "engine/planner_motion.h"

#include "engine/routine.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bath {
namespace {

Routine straightRoutine(double duration_s = 0.0) {
  Routine r;
  r.path_name = "straight";
  r.path = CanonicalPath("straight", {{0.1, 0.5}, {0.9, 0.5}});
  r.speed_m_s = 0.05;
  r.duration_s = duration_s;
  return r;
}

double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
}

TEST(PlannerMotion, GoesAroundAnObstacleOnThePathAndFinishesAtTheEnd) {
  Routine r = straightRoutine();
  r.obstacles = {Obstacle::disk({0.5, 0.5}, 0.08)};
  PlannerMotion motion(r);
  ASSERT_TRUE(motion.error().empty()) << motion.error();
  MotionSample s = motion.current();
  EXPECT_NEAR((s.point - Eigen::Vector2d(0.1, 0.5)).norm(), 0.0, 1e-9);
  double max_off_line = 0.0;
  int steps = 0;
  for (; steps < 10000 && s.status != MotionStatus::Finished; ++steps) {
    const Eigen::Vector2d heading_before = s.tangent;
    s = motion.step({0.01, 0.4});
    ASSERT_FALSE(r.obstacles[0].contains(s.point)) << "q entered the obstacle at step " << steps;
    EXPECT_LE(angleBetween(heading_before, s.tangent), 1.0 * 0.01 + 1e-9) << "heading turned faster than 1 rad/s";
    max_off_line = std::max(max_off_line, std::abs(s.point.y() - 0.5));
  }
  EXPECT_EQ(s.status, MotionStatus::Finished);
  EXPECT_GT(max_off_line, 0.08) << "q should have gone round the disk";
  EXPECT_LT((s.point - Eigen::Vector2d(0.9, 0.5)).norm(), 0.03);
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
  // 0.8 units of path at 0.05 m/s on a 0.4 m/unit surface: 6.4 s cruising plus ramps and the detour.
  EXPECT_GT(steps * 0.01, 6.4);
  EXPECT_LT(steps * 0.01, 12.0);
}

TEST(PlannerMotion, SurfaceSpeedFollowsTheRegionSize) {
  // Twice the metres per unit: half the canonical pace once both cruise.
  PlannerMotion small(straightRoutine()), large(straightRoutine());
  for (int i = 0; i < 400; ++i) {
    small.step({0.01, 0.4});
    large.step({0.01, 0.8});
  }
  const double v_small = small.planSample()->target_velocity_per_s.norm();
  const double v_large = large.planSample()->target_velocity_per_s.norm();
  EXPECT_NEAR(v_small, 0.05 / 0.4, 1e-6) << "0.05 m/s on a 0.4 m/unit region";
  EXPECT_NEAR(v_large, 0.05 / 0.8, 1e-6);
}

TEST(PlannerMotion, DoesNotMoveWhileTheRegionSizeIsUnknown) {
  PlannerMotion motion(straightRoutine());
  for (int i = 0; i < 100; ++i) motion.step({0.01, 0.0});
  EXPECT_NEAR(motion.current().point.x(), 0.1, 1e-12);
}

TEST(PlannerMotion, ADurationPacedRoutineTakesItsDuration) {
  PlannerMotion motion(straightRoutine(4.0));
  int steps = 0;
  while (motion.current().status != MotionStatus::Finished && steps < 2000) {
    motion.step({0.01, 0.0});  // duration pacing needs no region size
    ++steps;
  }
  EXPECT_EQ(motion.current().status, MotionStatus::Finished);
  EXPECT_NEAR(steps * 0.01, 4.0, 0.5);
}

TEST(PlannerMotion, ResumesSmoothlyAfterAHold) {
  PlannerMotion motion(straightRoutine());
  for (int i = 0; i < 300; ++i) motion.step({0.01, 0.4});
  const double cruising_target_speed = motion.planSample()->target_velocity_per_s.norm();
  motion.hold();
  motion.step({0.01, 0.4});
  EXPECT_LT(motion.planSample()->target_velocity_per_s.norm(), 0.05 * cruising_target_speed)
      << "the target should crawl right after a hold";
  double previous = 0.0;
  for (int i = 0; i < 100; ++i) {
    motion.step({0.01, 0.4});
    const double v = motion.planSample()->target_velocity_per_s.norm();
    EXPECT_GE(v, previous - 1e-12) << "the pace only rises during the resume ramp";
    previous = v;
  }
  EXPECT_NEAR(previous, cruising_target_speed, 1e-6);
}

TEST(PlannerMotion, OverlappingObstaclesLeaveItIdleWithAReason) {
  Routine r = straightRoutine();
  r.obstacles = {Obstacle::disk({0.5, 0.5}, 0.1), Obstacle::disk({0.55, 0.5}, 0.1)};
  PlannerMotion motion(r);
  EXPECT_FALSE(motion.error().empty());
  for (int i = 0; i < 100; ++i) motion.step({0.01, 0.4});
  EXPECT_EQ(motion.current().status, MotionStatus::Idle);
  EXPECT_NEAR(motion.current().point.x(), 0.1, 1e-12);
  EXPECT_TRUE(motion.preview(10).empty());
}

TEST(PlannerMotion, PreviewStartsAtTheCommandedPointAndStaysOutOfObstacles) {
  Routine r = straightRoutine();
  r.obstacles = {Obstacle::disk({0.5, 0.5}, 0.08)};
  PlannerMotion motion(r);
  for (int i = 0; i < 200; ++i) motion.step({0.01, 0.4});
  const auto preview = motion.preview(32);
  ASSERT_EQ(preview.size(), 32u);
  EXPECT_NEAR((preview.front() - motion.current().point).norm(), 0.0, 1e-12);
  for (const auto& p : preview) EXPECT_FALSE(r.obstacles[0].contains(p));
  EXPECT_NEAR(preview.back().x(), 0.9, 1e-6);
}

TEST(RoutineJson, ReadsObstaclesAndTheRegionSpec) {
  std::string error;
  auto r = parseRoutineJson(R"({"path": "sinusoid", "region_spec": "rect:10,20,300,400",
      "obstacles": [{"cx": 0.5, "cy": 0.5, "r": 0.1}, {"cx": 0.2, "cy": 0.8, "rx": 0.1, "ry": 0.05, "angle_rad": 0.3}]})",
                            "r.json", &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->region_spec, "rect:10,20,300,400");
  ASSERT_EQ(r->obstacles.size(), 2u);
  EXPECT_EQ(r->obstacles[0].shape, ObstacleShape::Disk);
  EXPECT_DOUBLE_EQ(r->obstacles[0].semi_axes.x(), 0.1);
  EXPECT_EQ(r->obstacles[1].shape, ObstacleShape::Ellipse);
  EXPECT_DOUBLE_EQ(r->obstacles[1].angle_rad, 0.3);
  auto plain = parseRoutineJson(R"({"path": "sinusoid"})", "r.json", &error);
  ASSERT_TRUE(plain) << error;
  EXPECT_EQ(plain->region_spec, "preset:back");
  EXPECT_TRUE(plain->obstacles.empty());
}

TEST(RoutineJson, BadObstaclesAndRegionSpecsGiveOneLineNamingTheFile) {
  const char* cases[][2] = {
      {R"({"path": "sinusoid", "obstacles": [{"cx": 0.5, "r": 0.1}]})", "\"cx\" and \"cy\""},
      {R"({"path": "sinusoid", "obstacles": [{"cx": 0.5, "cy": 0.5, "r": -0.1}]})", "radius"},
      {R"({"path": "sinusoid", "obstacles": [{"cx": 1.5, "cy": 0.5, "r": 0.1}]})", "outside"},
      {R"({"path": "sinusoid", "obstacles": [{"cx": 0.5, "cy": 0.5, "r": 0.1, "z": 1}]})", "unknown key \"z\""},
      {R"({"path": "sinusoid", "obstacles": [{"cx": 0.5, "cy": 0.5, "r": 0.1}, {"cx": 0.52, "cy": 0.5, "r": 0.1}]})",
       "overlap"},
      {R"({"path": "sinusoid", "obstacles": 3})", "array"},
      {R"({"path": "sinusoid", "obstacles": [{"cx": 0.5 "cy": 0.5}]})", "line 1"},
      {R"({"path": "sinusoid", "region_spec": "blob:1"})", "region_spec"},
  };
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parseRoutineJson(c[0], "r.json", &error)) << c[0];
    EXPECT_EQ(error.rfind("r.json: ", 0), 0u) << error;
    EXPECT_NE(error.find(c[1]), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(PlannerMotion, ASpeedIsTheToolsWhereTheToolTravelsFartherThanTheSkin) {
  // Round a limb the tool, at its stand-off, travels (r + stand-off) / r farther across (canonical x)
  // than the skin under it, and as far along (y): a plan across slows by that, one along does not.
  MotionStepInput skin_in{0.01, 0.4};
  MotionStepInput limb_in = skin_in;
  limb_in.tool_metres_per_unit = {1.6, 0.4};
  PlannerMotion skin(straightRoutine()), limb(straightRoutine());
  Routine along = straightRoutine();
  along.path = CanonicalPath("along", {{0.5, 0.1}, {0.5, 0.9}});
  PlannerMotion down(along);
  for (int i = 0; i < 400; ++i) {
    skin.step(skin_in);
    limb.step(limb_in);
    down.step(limb_in);
  }
  EXPECT_NEAR(skin.planSample()->target_velocity_per_s.norm(), 0.05 / 0.4, 1e-6);
  EXPECT_NEAR(limb.planSample()->target_velocity_per_s.norm(), 0.05 / 1.6, 1e-6) << "0.05 m/s of the tool across the limb";
  EXPECT_NEAR(down.planSample()->target_velocity_per_s.norm(), 0.05 / 0.4, 1e-6) << "along the limb the tool goes as the skin";
}

}  // namespace
}  // namespace bath
