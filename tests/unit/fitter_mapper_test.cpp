// FitterMapper on the simulated box, and the method engine (makeMethodEngine: PlannerMotion +
// FitterMapper) running a routine with an obstacle over it, cycle by cycle with synthetic time.
#include "engine/fitter_mapper.h"

#include "devices/box_scene.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "engine/engine_factory.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

// The front face's normal towards the camera (devices/box_scene.h).
Eigen::Vector3d trueNormal(const DepthFrame& frame) {
  return -frame.truth->object_pose->rotation().col(2);
}

std::unique_ptr<SimulatedCamera> boxCamera(BoxMotion motion) {
  return std::make_unique<SimulatedCamera>(std::make_unique<BoxScene>(motion), 30.0, 3, NoiseMode::KinectV2);
}

Routine boxRoutine() {
  std::string error;
  auto r = routineForPath("sinusoid", &error);
  EXPECT_TRUE(r) << error;
  r->duration_s = 8.0;
  r->region_spec = "preset:back";
  return *r;
}

// Deferred segmentation (the streaming engine): before finishFrame() the pose is fitted on the new
// frame's depth inside the previous segmentation, so a hole that appears in the new frame is seen
// at once, and finishFrame() then segments the new frame.
TEST(FitterMapper, DeferredSegmentationFitsTheNewDepthBeforeSegmenting) {
  auto cam = boxCamera(BoxMotion::Static);
  FitterMapperConfig config;
  config.defer_segmentation = true;
  FitterMapper mapper(config);
  std::string error;
  // The box face as a drawn rectangle (the back preset would read a hole as the gap between arms).
  Routine routine = boxRoutine();
  ASSERT_TRUE(mapper.configure(routine, &error)) << error;
  ASSERT_TRUE(mapper.update(cam->renderFrame(0)).ok());
  const PixelBox box = mapper.fitter().segmentation().bbox;
  routine.region_spec = "rect:" + std::to_string(box.u_min - 5) + "," + std::to_string(box.v_min - 5) + "," +
                        std::to_string(box.u_max + 5) + "," + std::to_string(box.v_max + 5);
  ASSERT_TRUE(mapper.configure(routine, &error)) << error;
  ASSERT_TRUE(mapper.update(cam->renderFrame(0)).ok());  // the first frame is segmented at once
  EXPECT_FALSE(mapper.finishFrame());
  const MappedPose before = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  ASSERT_TRUE(before.ok()) << before.reason;

  // The next frame with a hole under canonical (0.5, 0.5).
  auto holed = std::const_pointer_cast<DepthFrame>(cam->renderFrame(1));
  const Eigen::Vector2d centre = mapper.fitter().map().toImage({0.5, 0.5});
  for (int v = 0; v < holed->height(); ++v)
    for (int u = 0; u < holed->width(); ++u)
      if (std::hypot(u - centre.x(), v - centre.y()) < 30.0)
        holed->depth_m[static_cast<std::size_t>(v) * holed->width() + u] = DepthFrame::kNoReturn;
  ASSERT_TRUE(mapper.update(holed).ok());
  const MappedPose in_hole = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  EXPECT_FALSE(in_hole.ok()) << "the pose must come from the new depth";
  EXPECT_EQ(in_hole.status, MapStatus::TooFewPixels) << in_hole.reason;
  const MappedPose beside = mapper.map({0.2, 0.5}, {1.0, 0.0}, 0.2);
  ASSERT_TRUE(beside.ok()) << beside.reason;
  const auto finished = mapper.finishFrame();
  ASSERT_TRUE(finished);
  EXPECT_TRUE(finished->ok()) << finished->reason;
  EXPECT_FALSE(mapper.finishFrame()) << "one segmentation per frame";
  EXPECT_FALSE(mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2).ok());
  // Both ways give the same pose where the depth is the same.
  const MappedPose after = mapper.map({0.2, 0.5}, {1.0, 0.0}, 0.2);
  ASSERT_TRUE(after.ok()) << after.reason;
  EXPECT_LT((after.pose.position - beside.pose.position).norm(), 1e-3);
}

TEST(FitterMapper, MapsTheBoxFaceWithItsTrueNormalAndTheStandoff) {
  auto cam = boxCamera(BoxMotion::Static);
  FitterMapper mapper;
  std::string error;
  ASSERT_TRUE(mapper.configure(boxRoutine(), &error)) << error;
  const DepthFramePtr frame = cam->renderFrame(0);
  ASSERT_TRUE(mapper.update(frame).ok());
  const MappedPose p = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  ASSERT_TRUE(p.ok()) << p.reason;
  const Eigen::Vector3d n = trueNormal(*frame);
  EXPECT_LT(angleDeg(-p.pose.rotation().col(2), n), 2.0);
  // 0.2 m in front of the face, along its normal.
  const Eigen::Vector3d surface = p.pose.position + 0.2 * p.pose.rotation().col(2);
  EXPECT_NEAR(n.dot(surface - frame->truth->object_pose->translation()), 0.0, 0.005);
  EXPECT_GT(p.pose.rotation().col(0).x(), 0.9) << "tool x follows the canonical +x tangent";
  // The front face is 0.4 m x 0.3 m, less a 3 cm window radius on every side on the engine's Rows map:
  // 0.34 m x 0.24 m, about 0.29 m per canonical unit.
  EXPECT_GT(mapper.metresPerUnit(), 0.25);
  EXPECT_LT(mapper.metresPerUnit(), 0.33);
}

TEST(FitterMapper, AppliesTheCameraToBaseExtrinsics) {
  auto cam = boxCamera(BoxMotion::Static);
  FitterMapperConfig config;
  config.camera_to_base = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  FitterMapper moved(config), plain;
  const DepthFramePtr frame = cam->renderFrame(0);
  ASSERT_TRUE(moved.update(frame).ok());
  ASSERT_TRUE(plain.update(frame).ok());
  const MappedPose a = moved.map({0.4, 0.6}, {1.0, 0.0}, 0.1);
  const MappedPose b = plain.map({0.4, 0.6}, {1.0, 0.0}, 0.1);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT((a.pose.position - config.camera_to_base * b.pose.position).norm(), 1e-9);
  EXPECT_LT(a.pose.orientation.angularDistance(Eigen::Quaterniond(config.camera_to_base.linear()) * b.pose.orientation),
            1e-9);
}

TEST(FitterMapper, SaysWhyWhenThereIsNoRegionOrNoFrame) {
  FitterMapper mapper;
  EXPECT_EQ(mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2).status, MapStatus::NoFrame);
  auto empty = std::make_shared<DepthFrame>();
  empty->intrinsics = Intrinsics::kinectV2();
  empty->depth_m.assign(static_cast<std::size_t>(512) * 424, DepthFrame::kNoReturn);
  const MapResult r = mapper.update(empty);
  EXPECT_EQ(r.status, MapStatus::RegionLost);
  EXPECT_FALSE(r.reason.empty());
  const MappedPose p = mapper.map({0.5, 0.5}, {1.0, 0.0}, 0.2);
  EXPECT_EQ(p.status, MapStatus::RegionLost);
  EXPECT_EQ(mapper.update(nullptr).status, MapStatus::NoFrame);
}

TEST(FitterMapper, RefusesARoutineWithAnUnreadableRegionSpec) {
  FitterMapper mapper;
  Routine r = boxRoutine();
  r.region_spec = "rect:1,2";
  std::string error;
  EXPECT_FALSE(mapper.configure(r, &error));
  EXPECT_NE(error.find("rect:1,2"), std::string::npos) << error;
}

// Drives the method engine over a simulated box with synthetic time: 100 Hz cycles, 30 Hz frames.
class MethodEngineRig {
 public:
  explicit MethodEngineRig(BoxMotion motion) : camera_(boxCamera(motion)), arm_(armConfig()) {
    std::string error;
    EXPECT_TRUE(arm_.start(&error)) << error;
    engine_ = makeMethodEngine(EngineConfig{}, [this] { return frame_; }, &arm_);
  }
  SimulatedArmConfig armConfig() {
    SimulatedArmConfig c;
    c.initial_pose.position = Eigen::Vector3d(0.0, -0.05, 0.8);
    c.surface = [this] { return frame_; };
    return c;
  }
  void cycle() {
    now_ += std::chrono::milliseconds(10);
    if (cycles_++ % 3 == 0) {
      auto f = std::const_pointer_cast<DepthFrame>(camera_->renderFrame(sequence_++));
      f->stamp = now_;
      frame_ = f;
    }
    engine_->runCycle(now_);
  }
  Engine& engine() { return *engine_; }
  SimulatedArm& arm() { return arm_; }
  const DepthFramePtr& frame() const { return frame_; }

 private:
  std::unique_ptr<SimulatedCamera> camera_;
  SimulatedArm arm_;
  std::unique_ptr<Engine> engine_;
  DepthFramePtr frame_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  std::uint64_t sequence_ = 0;
  std::uint64_t cycles_ = 0;
};

void runRoutineAroundAnObstacle(BoxMotion motion, double max_normal_error_deg) {
  MethodEngineRig rig(motion);
  Routine routine = boxRoutine();
  // The sinusoid crosses the centre line at (0.5, 0.5).
  const Obstacle disk = Obstacle::disk({0.5, 0.5}, 0.08);
  routine.obstacles = {disk};
  rig.engine().loadRoutine(routine);
  rig.engine().start();
  EngineSnapshot s;
  int valid = 0, running = 0;
  double worst_deg = 0.0, mean_deg = 0.0;
  bool finished = false;
  for (int i = 0; i < 4000 && !finished; ++i) {
    rig.cycle();
    ASSERT_TRUE(rig.engine().snapshot(&s));
    ASSERT_FALSE(disk.contains(s.canonical_target)) << "canonical q inside the obstacle at cycle " << i;
    ASSERT_NE(s.state, EngineState::Faulted) << s.message;
    if (s.state == EngineState::Running && s.approached && s.target_valid) {
      ++running;
      const double err = angleDeg(-s.target.rotation().col(2), trueNormal(*rig.frame()));
      worst_deg = std::max(worst_deg, err);
      mean_deg += err;
      ++valid;
    }
    finished = s.state == EngineState::Finished;
  }
  EXPECT_TRUE(finished) << "state " << engineStateName(s.state) << ", progress " << s.progress;
  EXPECT_GT(running, 600) << "the plan should run for most of its 8 s";
  EXPECT_LT(worst_deg, max_normal_error_deg);
  EXPECT_LT(mean_deg / std::max(1, valid), 1.5);
  EXPECT_EQ(rig.engine().safety().rejectedTargets(), 0u);
  // The finished routine holds the arm still.
  for (int i = 0; i < 50; ++i) rig.cycle();
  const ArmCommand last = rig.arm().lastCommand();
  EXPECT_EQ(last.linear_velocity_m_s.norm(), 0.0);
  EXPECT_EQ(last.angular_velocity_rad_s.norm(), 0.0);
}

TEST(MethodEngine, RunsARoutineOverTheStaticBoxAroundAnObstacleWithTrueNormals) {
  runRoutineAroundAnObstacle(BoxMotion::Static, 3.0);
}

TEST(MethodEngine, RunsARoutineOverTheMovingBoxAroundAnObstacleWithTrueNormals) {
  runRoutineAroundAnObstacle(BoxMotion::Moving, 4.0);
}

TEST(MethodEngine, ARoutineWithABadRegionSpecIsRefusedWithAnEvent) {
  MethodEngineRig rig(BoxMotion::Static);
  Routine routine = boxRoutine();
  routine.region_spec = "preset:front";
  rig.engine().loadRoutine(routine);
  rig.cycle();
  bool refused = false;
  while (auto ev = rig.engine().popEvent())
    refused = refused || (ev->kind == EngineEventKind::CommandRefused && ev->message.find("preset:front") != std::string::npos);
  EXPECT_TRUE(refused);
  rig.engine().start();
  rig.cycle();
  EXPECT_EQ(rig.engine().state(), EngineState::Stopped) << "nothing loaded, nothing runs";
}

}  // namespace
}  // namespace bath
