// A hole in the depth image on the path ahead (a place the camera cannot see): the method engine
// plans round it before the target gets there, so the routine gets past it without a halt and
// the arm only ever receives finite, orthonormal poses. The current target turning invalid without
// warning still halts (tests/fault/method_engine_test.cpp).
#include "devices/box_scene.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "engine/engine_factory.h"
#include "engine/fitter_mapper.h"
#include "engine/planner_motion.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace bath {
namespace {

// Frames of the static box with every pixel within `radius_px` of `centre_px` without a return.
class HoledCamera {
 public:
  HoledCamera() : camera_(std::make_unique<BoxScene>(BoxMotion::Static), 30.0, 5, NoiseMode::KinectV2) {}
  DepthFramePtr frame(std::uint64_t sequence, Clock::time_point stamp) {
    auto f = std::const_pointer_cast<DepthFrame>(camera_.renderFrame(sequence));
    if (radius_px > 0.0) {
      for (int v = 0; v < f->height(); ++v)
        for (int u = 0; u < f->width(); ++u)
          if (std::hypot(u - centre_px.x(), v - centre_px.y()) <= radius_px)
            f->depth_m[static_cast<std::size_t>(v) * f->width() + u] = DepthFrame::kNoReturn;
    }
    f->sequence = sequence;
    f->stamp = stamp;
    return f;
  }
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double radius_px = 0.0;

 private:
  SimulatedCamera camera_;
};

// A hole on the path ahead: the planner goes round or skips what the preview saw. Where a detour
// still crosses pixels without depth (the preview samples the path, not the detour), the safety rule
// holds the arm and halts; the plan then moves on alone past the unseen spot and the arm follows once
// the path is visible again. Never an invalid pose to the arm, never a wait at the spot.
TEST(UnseenStretch, AHoleOnThePathAheadIsGoneRoundOrPassedAndTheArmNeverGetsAnInvalidPose) {
  std::string error;
  auto routine = routineForPath("sinusoid", &error);
  ASSERT_TRUE(routine) << error;
  routine->duration_s = 25.0;
  HoledCamera camera;
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::hours(1);

  // The box face as a drawn rectangle (the back preset would read a hole as the gap between arms).
  FitterMapper probe;
  ASSERT_TRUE(probe.configure(*routine, &error)) << error;
  probe.update(camera.frame(0, t0));
  const PixelBox box = probe.fitter().segmentation().bbox;
  routine->region_spec = "rect:" + std::to_string(box.u_min - 5) + "," + std::to_string(box.v_min - 5) + "," +
                         std::to_string(box.u_max + 5) + "," + std::to_string(box.v_max + 5);
  // Where a point a third of the way along the path lies in the image, and a window's size there.
  ASSERT_TRUE(probe.configure(*routine, &error)) << error;
  probe.update(camera.frame(0, t0));
  const Eigen::Vector2d hole_canonical = routine->path.at(0.33);
  ASSERT_TRUE(probe.map(hole_canonical, {1.0, 0.0}, 0.0).ok());
  camera.centre_px = probe.fitter().map().toImage(hole_canonical);
  const double window_px = 0.03 * Intrinsics::kinectV2().fx / 0.8;
  camera.radius_px = 1.5 * window_px;
  probe.update(camera.frame(1, t0));
  ASSERT_FALSE(probe.map(hole_canonical, {1.0, 0.0}, 0.0).ok()) << "the hole must make the path unmappable there";

  DepthFramePtr frame;
  SimulatedArmConfig arm_config;
  arm_config.initial_pose.position = Eigen::Vector3d(0.0, -0.05, 0.8);
  arm_config.surface = [&frame] { return frame; };
  SimulatedArm arm(arm_config);
  ASSERT_TRUE(arm.start(&error)) << error;
  auto engine = makeMethodEngine(EngineConfig{}, [&frame] { return frame; }, &arm);
  engine->loadRoutine(*routine);
  engine->start();

  int halts = 0, unseen_events = 0, moved_on = 0;
  bool other_halt = false;
  std::string halt_text;
  bool finished = false;
  Clock::time_point now = t0;
  for (int cycle = 0; cycle < 100 * 90 && !finished; ++cycle) {
    now += std::chrono::milliseconds(10);
    if (cycle % 3 == 0) frame = camera.frame(static_cast<std::uint64_t>(cycle / 3 + 2), now);
    engine->runCycle(now);
    const ArmCommand c = arm.lastCommand();
    ASSERT_TRUE(c.pose.position.allFinite()) << "cycle " << cycle;
    ASSERT_NEAR(c.pose.orientation.norm(), 1.0, 1e-6) << "cycle " << cycle;
    while (auto ev = engine->popEvent()) {
      if (ev->kind == EngineEventKind::Halt || ev->kind == EngineEventKind::Rejected) {
        ++halts;
        halt_text += ev->message + "; ";
        if (ev->message.find("too few valid pixels") == std::string::npos) other_halt = true;
      }
      if (ev->message.rfind("moving on past", 0) == 0) {
        ++moved_on;
      } else if (ev->message.find("the camera cannot see") != std::string::npos) {
        ++unseen_events;
        halt_text += "(" + ev->message + ") ";
      }
    }
    // Well past the hole (a third of the way along) is enough.
    EngineSnapshot snap;
    finished = engine->snapshot(&snap) && snap.progress > 0.45;
  }
  EXPECT_TRUE(finished) << "the routine did not get past the hole: " << halt_text;
  EXPECT_FALSE(other_halt) << halt_text;
  if (halts > 0) {
    EXPECT_GE(moved_on, 1) << "halted at an unseen spot without moving on: " << halt_text;
  }
  EXPECT_GE(unseen_events, 1) << "the unseen stretch was not reported";
  EXPECT_EQ(engine->unmappableAvoided(), static_cast<std::uint64_t>(unseen_events));
  EXPECT_EQ(engine->safety().rejectedTargets(), 0u);
}

TEST(UnseenStretch, ThePlannerSkipsAStretchTooLongToGoRound) {
  std::string error;
  auto routine = routineForPath("sinusoid", &error);
  ASSERT_TRUE(routine) << error;
  routine->duration_s = 20.0;
  PlannerMotion motion(*routine);
  const std::vector<Eigen::Vector2d> points = motion.preview(40);
  ASSERT_EQ(points.size(), 40u);
  // Everything from the 30th preview point on is unseen: the pass ends before it.
  std::vector<bool> mappable(points.size(), true);
  for (std::size_t i = 30; i < mappable.size(); ++i) mappable[i] = false;
  const std::string said = motion.avoidUnmappable(points, mappable, 0.5);
  EXPECT_NE(said.find("the camera cannot see"), std::string::npos) << said;
  EXPECT_NE(said.find("ends early"), std::string::npos) << said;
  EXPECT_EQ(motion.unseenObstacles(), 0u);
  MotionSample s;
  for (int i = 0; i < 100 * 40 && s.status != MotionStatus::Finished; ++i) {
    s = motion.step({0.01, 0.4});
    // The target never reaches the unseen part.
    for (std::size_t k = 31; k < points.size(); ++k) ASSERT_GT((s.point - points[k]).norm(), 0.01) << i;
  }
  EXPECT_EQ(s.status, MotionStatus::Finished);
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
  EXPECT_TRUE(motion.avoidUnmappable(points, mappable, 0.5).empty()) << "a finished routine plans nothing";
}

}  // namespace
}  // namespace bath
