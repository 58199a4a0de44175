// A wash of several steps: the engine runs them in order with a safe transfer between them
// (engine/step_transfer.h), checked against the live depth every cycle.
#include "devices/simulated_arm.h"
#include "engine/engine.h"
#include "engine/step_transfer.h"
#include "engine/surface_clearance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace bath {
namespace {

constexpr double kPlaneZ = 1.0;

// Moves q from (0.2, 0.5) to (0.8, 0.5) at a fixed canonical rate.
class LineMotion final : public MotionSource {
 public:
  void reset() override { x_ = 0.2; }
  void hold() override {}
  MotionSample step(const MotionStepInput& in) override {
    x_ = std::min(0.8, x_ + 0.3 * in.dt_s);
    return current();
  }
  MotionSample current() const override {
    MotionSample s;
    s.point = {x_, 0.5};
    s.progress = (x_ - 0.2) / 0.6;
    s.status = x_ >= 0.8 ? MotionStatus::Finished : MotionStatus::Moving;
    if (x_ > 0.2) s.tally.addWashed(s.progress);
    return s;
  }
  std::vector<Eigen::Vector2d> preview(int) const override { return {}; }

 private:
  double x_ = 0.2;
};

// Two halves of a plane facing the camera at z = 1 m: a region spec with "right" is the half at
// x > 0, any other the half at x < 0. Like the real mapper, a new region maps nothing until the
// next frame.
class HalvesMapper final : public SurfaceMapper {
 public:
  bool configure(const Routine& routine, std::string* error) override {
    if (routine.region_spec == "bad") {
      *error = "region spec \"bad\": unknown";
      return false;
    }
    offset_ = routine.region_spec.find("right") != std::string::npos ? 0.2 : -0.2;
    seen_ = false;
    return true;
  }
  MapResult update(const DepthFramePtr&) override {
    seen_ = true;
    return {MapStatus::Ok, {}};
  }
  MappedPose map(const Eigen::Vector2d& q, const Eigen::Vector2d&, double standoff_m) const override {
    MappedPose out;
    if (!seen_) {
      out.status = MapStatus::NoFrame;
      out.reason = "test: no frame since the region changed";
      return out;
    }
    const Eigen::Vector3d normal(0.0, 0.0, -1.0);
    out.status = MapStatus::Ok;
    out.pose.position = Eigen::Vector3d(offset_ + (q.x() - 0.5) * 0.2, (q.y() - 0.5) * 0.3, kPlaneZ) + standoff_m * normal;
    out.pose.orientation = Eigen::Quaterniond(toolFrame(normal, Eigen::Vector3d::UnitX()));
    return out;
  }
  double metresPerUnit() const override { return 0.25; }

 private:
  double offset_ = -0.2;
  bool seen_ = false;
};

Routine half(const std::string& side) {
  Routine r;
  r.path_name = "line";
  r.path = CanonicalPath("line", {{0.2, 0.5}, {0.8, 0.5}});
  r.region_spec = side;
  r.step_name = side + " half";
  return r;
}

WashPlan twoHalves(double transfer_m = 0.30) {
  WashPlan plan;
  plan.steps = {half("left"), half("right")};
  plan.transfer_distance_m = transfer_m;
  return plan;
}

class StepsRig {
 public:
  StepsRig() : arm_(armConfig()) {
    std::string error;
    arm_.start(&error);
    engine_ = std::make_unique<Engine>(
        EngineConfig{}, [this] { return frame_; }, std::make_unique<HalvesMapper>(), &arm_,
        [](const Routine&) { return std::make_unique<LineMotion>(); });
  }
  static SimulatedArmConfig armConfig() {
    SimulatedArmConfig c;
    c.initial_pose.position = Eigen::Vector3d(-0.26, 0.0, kPlaneZ - 0.2);
    c.initial_pose.orientation = Eigen::Quaterniond(toolFrame(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitX()));
    c.range_noise_std_m = 0.0;
    return c;
  }
  // The plane's depth; `raised_m` brings the whole surface that much nearer the camera.
  void cycle() {
    now_ += std::chrono::milliseconds(10);
    if (now_ - last_frame_ >= std::chrono::microseconds(33333)) {
      auto f = std::make_shared<DepthFrame>();
      f->intrinsics = {128, 128, 80.0, 80.0, 64.0, 64.0};
      f->depth_m.assign(128 * 128, static_cast<float>(kPlaneZ - raised_m));
      f->stamp = now_;
      f->sequence = ++sequence_;
      frame_ = f;
      last_frame_ = now_;
    }
    engine_->runCycle(now_);
    EngineSnapshot s;
    if (engine_->snapshot(&s) && s.transfer_phase != TransferPhase::None && s.executed_valid)
      min_transfer_z_gap_ = std::min(min_transfer_z_gap_, kPlaneZ - s.executed.position.z());
  }
  // Cycles until `done` or `seconds` pass; true when done.
  template <class Done>
  bool runUntil(double seconds, Done done) {
    for (int i = 0; i < static_cast<int>(seconds * 100.0); ++i) {
      cycle();
      if (done(snap())) return true;
    }
    return false;
  }
  EngineSnapshot snap() {
    EngineSnapshot s;
    engine_->snapshot(&s);
    return s;
  }
  double commandedSpeed() const { return arm_.lastCommand().linear_velocity_m_s.norm(); }
  std::optional<EngineEvent> event(EngineEventKind kind, const std::string& part) {
    while (auto e = engine_->popEvent()) events_.push_back(*e);
    for (const EngineEvent& e : events_)
      if (e.kind == kind && e.message.find(part) != std::string::npos) return e;
    return std::nullopt;
  }

  Engine& engine() { return *engine_; }
  double raised_m = 0.0;
  double min_transfer_z_gap_ = std::numeric_limits<double>::infinity();

 private:
  SimulatedArm arm_;
  std::unique_ptr<Engine> engine_;
  DepthFramePtr frame_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  Clock::time_point last_frame_{};
  std::uint64_t sequence_ = 0;
  std::vector<EngineEvent> events_;
};

TEST(SurfaceClearance, NearestPointOfAPlane) {
  std::vector<float> depth(64 * 64, 1.0f);
  depth[0] = std::numeric_limits<float>::quiet_NaN();
  SurfaceClearance c;
  EXPECT_TRUE(std::isinf(c.distance(Eigen::Vector3d::Zero())));
  c.build(depth, {64, 64, 40.0, 40.0, 32.0, 32.0}, Eigen::Isometry3d::Identity(), 2);
  EXPECT_FALSE(c.empty());
  EXPECT_NEAR(c.distance({0.0, 0.0, 0.7}), 0.3, 1e-6);
  EXPECT_NEAR(c.distance({0.1, -0.2, 0.9}), 0.1, 1e-6);
  // Off the plane's edge (its last grid column is at x = 0.75 m), the distance is to its border.
  EXPECT_NEAR(c.distance({1.1, 0.0, 1.0}), 0.35, 1e-6);
}

// A plane facing the camera at z = `z` m, as the live depth a transfer is checked against.
SurfaceClearance planeAt(double z) {
  SurfaceClearance c;
  c.build(std::vector<float>(64 * 64, static_cast<float>(z)), {64, 64, 40.0, 40.0, 32.0, 32.0}, Eigen::Isometry3d::Identity(), 2);
  return c;
}

Pose facingThePlane(double x, double z) {
  Pose p;
  p.position = {x, 0.0, z};
  p.orientation = Eigen::Quaterniond(toolFrame(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitX()));
  return p;
}

TEST(StepTransfer, ARetreatThatBeginsNearerThanTheStandOffBacksAwayAndOnlyComingNearerHalts) {
  // The finished step left the tool 0.15 m from the nearest surface (a stool's edge below a back's
  // last row), nearer than its 0.20 m stand-off: backing away from there is allowed.
  const SurfaceClearance plane = planeAt(1.0);
  const Pose from = facingThePlane(0.0, 0.85);
  StepTransfer t;
  t.begin(from, 0.20, 0.20, 0.30);
  Eigen::Vector3d commanded = from.position;
  for (int i = 0; i < 500 && t.phase() == TransferPhase::Retreat; ++i) {
    const MappedPose m = t.target({}, {}, plane, Eigen::Vector3d::Zero(), commanded, 0.01);
    ASSERT_TRUE(m.ok()) << m.reason;
    commanded = m.pose.position;
    t.advance(0.01, commanded);
  }
  EXPECT_EQ(t.phase(), TransferPhase::Traverse);
  EXPECT_NEAR(commanded.z(), 0.75, 1e-3) << "backed away to the transfer distance from the skin it left";
  // Something coming nearer than where the retreat began halts it.
  StepTransfer u;
  u.begin(from, 0.20, 0.20, 0.30);
  ASSERT_TRUE(u.target({}, {}, plane, Eigen::Vector3d::Zero(), from.position, 0.01).ok());
  const MappedPose nearer = u.target({}, {}, planeAt(0.97), Eigen::Vector3d::Zero(), from.position, 0.01);
  EXPECT_FALSE(nearer.ok());
  EXPECT_NE(nearer.reason.find("transfer halted (retreat)"), std::string::npos) << nearer.reason;
}

TEST(StepTransfer, ANextStartThatFlickersOutOfViewHoldsTheApproachAndItGoesOnOnceSeen) {
  const SurfaceClearance plane = planeAt(1.0);
  StepTransfer t;
  t.begin(facingThePlane(-0.1, 0.8), 0.20, 0.20, 0.30);
  MappedPose far, near;
  far.status = near.status = MapStatus::Ok;
  far.pose = facingThePlane(0.1, 0.7);
  near.pose = facingThePlane(0.1, 0.8);
  Eigen::Vector3d commanded(-0.1, 0.0, 0.8);
  auto run = [&](const MappedPose& f, const MappedPose& n, int cycles) {
    for (int i = 0; i < cycles && t.active(); ++i) {
      const MappedPose m = t.target(f, n, plane, Eigen::Vector3d::Zero(), commanded, 0.01);
      if (!m.ok()) return m;
      commanded = m.pose.position;
      t.advance(0.01, commanded);
    }
    return MappedPose{};
  };
  for (int i = 0; i < 2000 && t.phase() != TransferPhase::Approach; ++i) run(far, near, 1);
  ASSERT_EQ(t.phase(), TransferPhase::Approach);
  EXPECT_TRUE(t.nextStartSeen());
  run(far, near, 20);  // part of the way in
  const Eigen::Vector3d before = commanded;
  const MappedPose lost = run({}, {}, 50);
  EXPECT_TRUE(lost.reason.empty()) << "a start not mapped for half a second holds, not halts: " << lost.reason;
  EXPECT_TRUE(t.waiting());
  EXPECT_LT((commanded - before).norm(), 1e-9) << "the approach held where it was";
  EXPECT_EQ(t.phase(), TransferPhase::Approach);
  run(far, near, 500);
  EXPECT_FALSE(t.active()) << "seen again, the approach ended at the next start";
  EXPECT_NEAR(commanded.z(), 0.8, 0.011);
}

TEST(EngineSteps, TwoStepsRunInOrderWithATransferAtTheTransferDistance) {
  StepsRig rig;
  ASSERT_TRUE(rig.engine().loadPlan(twoHalves()));
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(5.0, [](const EngineSnapshot& s) { return s.step_index == 0 && s.step_progress > 0.5; }));
  EXPECT_EQ(rig.snap().step_count, 2u);
  EXPECT_NEAR(rig.snap().progress, 0.5 * rig.snap().step_progress, 1e-9);
  ASSERT_TRUE(rig.runUntil(10.0, [](const EngineSnapshot& s) { return s.transfer_phase == TransferPhase::Traverse; }));
  ASSERT_TRUE(rig.runUntil(20.0, [](const EngineSnapshot& s) { return s.state == EngineState::Finished; }))
      << rig.snap().message;
  const EngineSnapshot s = rig.snap();
  EXPECT_EQ(s.step_index, 1u);
  ASSERT_TRUE(s.finished_step_tallies);
  EXPECT_EQ(s.finished_step_tallies->size(), 2u);
  EXPECT_NEAR(s.progress, 1.0, 1e-9);
  EXPECT_TRUE(rig.event(EngineEventKind::Info, "step 1 (left half) finished"));
  EXPECT_TRUE(rig.event(EngineEventKind::Info, "step 2 (right half) started"));
  EXPECT_TRUE(rig.event(EngineEventKind::Info, "wash of 2 steps finished"));
  EXPECT_FALSE(rig.event(EngineEventKind::Halt, ""));
  const auto rejected = rig.event(EngineEventKind::Rejected, "");
  EXPECT_FALSE(rejected) << rejected->message;
  const TransferFigures& f = rig.engine().transferFigures();
  EXPECT_EQ(f.transfers, 1u);
  EXPECT_EQ(f.halts, 0u);
  // Across, the tool stays at the transfer distance (the commanded tool lags by millimetres).
  EXPECT_GE(f.min_traverse_clearance_m, 0.29);
  EXPECT_LE(f.min_traverse_clearance_m, 0.31);
  EXPECT_GE(f.min_clearance_m, 0.18);
  EXPECT_GE(rig.min_transfer_z_gap_, 0.18);
}

TEST(EngineSteps, PauseInTheTransferResumesIt) {
  StepsRig rig;
  ASSERT_TRUE(rig.engine().loadPlan(twoHalves()));
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(15.0, [](const EngineSnapshot& s) { return s.transfer_phase == TransferPhase::Traverse; }));
  rig.engine().pause();
  ASSERT_TRUE(rig.runUntil(2.0, [](const EngineSnapshot& s) { return s.state == EngineState::Paused; }));
  EXPECT_EQ(rig.snap().transfer_phase, TransferPhase::Traverse);
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(20.0, [](const EngineSnapshot& s) { return s.state == EngineState::Finished; }));
  EXPECT_EQ(rig.engine().transferFigures().transfers, 1u);
}

TEST(EngineSteps, StopInTheTransferEndsTheWash) {
  StepsRig rig;
  ASSERT_TRUE(rig.engine().loadPlan(twoHalves()));
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(15.0, [](const EngineSnapshot& s) { return s.transfer_phase == TransferPhase::Traverse; }));
  rig.engine().stop();
  ASSERT_TRUE(rig.runUntil(1.0, [&](const EngineSnapshot&) { return rig.commandedSpeed() == 0.0; }));
  EXPECT_EQ(rig.snap().state, EngineState::Stopped);
  rig.engine().start();
  rig.runUntil(0.5, [](const EngineSnapshot&) { return false; });
  EXPECT_TRUE(rig.event(EngineEventKind::CommandRefused, "stop is latched"));
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  // Reset goes back to the first step.
  rig.engine().reset();
  rig.runUntil(0.2, [](const EngineSnapshot&) { return false; });
  EXPECT_EQ(rig.snap().step_index, 0u);
  EXPECT_EQ(rig.snap().transfer_phase, TransferPhase::None);
}

TEST(EngineSteps, TheBodyNearerThanTheStandOffInTheTransferHalts) {
  StepsRig rig;
  ASSERT_TRUE(rig.engine().loadPlan(twoHalves()));
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(15.0, [](const EngineSnapshot& s) { return s.transfer_phase == TransferPhase::Traverse; }));
  // The person leans back: the surface comes 0.15 m nearer, 0.15 m from the tool.
  rig.raised_m = 0.15;
  ASSERT_TRUE(rig.runUntil(1.0, [&](const EngineSnapshot&) { return rig.commandedSpeed() == 0.0; }));
  const auto halt = rig.event(EngineEventKind::Halt, "transfer halted (traverse)");
  ASSERT_TRUE(halt) << rig.snap().message;
  EXPECT_EQ(halt->reason, HaltReason::InvalidPose);
  EXPECT_NE(halt->message.find("nearer than the 0.20 m stand-off"), std::string::npos) << halt->message;
  rig.runUntil(1.0, [](const EngineSnapshot&) { return false; });
  EXPECT_EQ(rig.snap().state, EngineState::Faulted);
  EXPECT_EQ(rig.snap().transfer_phase, TransferPhase::Traverse);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_GT(rig.engine().transferFigures().halts, 0u);
  // Back in place: the transfer goes on and the wash ends.
  rig.raised_m = 0.0;
  ASSERT_TRUE(rig.runUntil(20.0, [](const EngineSnapshot& s) { return s.state == EngineState::Finished; }));
}

TEST(EngineSteps, APlanThatWouldPassNearerThanTheStandOffIsRefused) {
  StepsRig rig;
  rig.engine().loadPlan(twoHalves(0.15));
  WashPlan bad_region = twoHalves();
  bad_region.steps[1].region_spec = "bad";
  rig.engine().loadPlan(bad_region);
  rig.runUntil(0.1, [](const EngineSnapshot&) { return false; });
  EXPECT_TRUE(rig.event(EngineEventKind::CommandRefused, "transfer distance 0.15 m is not above the stand-off"));
  EXPECT_TRUE(rig.event(EngineEventKind::CommandRefused, "step 2 (right half): region spec"));
  EXPECT_EQ(rig.snap().state, EngineState::Stopped);  // nothing loaded
}

TEST(EngineSteps, AOneStepRoutineFinishesWithoutATransfer) {
  StepsRig rig;
  rig.engine().loadRoutine(half("left"));
  rig.engine().start();
  ASSERT_TRUE(rig.runUntil(10.0, [](const EngineSnapshot& s) { return s.state == EngineState::Finished; }));
  EXPECT_EQ(rig.snap().step_count, 1u);
  EXPECT_EQ(rig.engine().transferFigures().transfers, 0u);
  EXPECT_TRUE(rig.event(EngineEventKind::Info, "routine finished"));
}

}  // namespace
}  // namespace bath
