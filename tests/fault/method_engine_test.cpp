// Fault injection on the method engine (makeMethodEngine: PlannerMotion + FitterMapper + target
// smoothing) over the simulated box: each rule still brings the arm's commanded velocity to exactly
// zero within the controlled-halt time, and holds it there. The smoother must not soften a halt.
#include "devices/box_scene.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "engine/engine_factory.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <chrono>

namespace bath {
namespace {

constexpr double kStopTime_s = 0.3;
constexpr double kStaleDetect_s = 0.101;

enum class FrameFault { None = 0, Frozen, Empty };

class MethodFaultRig {
 public:
  MethodFaultRig()
      : camera_(std::make_unique<BoxScene>(BoxMotion::Static), 30.0, 5, NoiseMode::KinectV2), arm_(armConfig()) {
    std::string error;
    EXPECT_TRUE(arm_.start(&error)) << error;
    engine_ = makeMethodEngine(EngineConfig{}, [this] { return frame_; }, &arm_);
    auto routine = routineForPath("sinusoid", &error);
    routine->duration_s = 30.0;
    engine_->loadRoutine(*routine);
    engine_->start();
  }
  SimulatedArmConfig armConfig() {
    SimulatedArmConfig c;
    c.initial_pose.position = Eigen::Vector3d(0.0, -0.05, 0.8);
    c.surface = [this] { return frame_; };
    return c;
  }
  void cycle() {
    now_ += std::chrono::milliseconds(10);
    if (cycles_++ % 3 == 0 && fault != FrameFault::Frozen) {
      std::shared_ptr<DepthFrame> f;
      if (fault == FrameFault::Empty) {
        f = std::make_shared<DepthFrame>();
        f->intrinsics = Intrinsics::kinectV2();
        f->depth_m.assign(static_cast<std::size_t>(512) * 424, DepthFrame::kNoReturn);
      } else {
        f = std::const_pointer_cast<DepthFrame>(camera_.renderFrame(sequence_));
      }
      f->sequence = sequence_++;
      f->stamp = now_;
      frame_ = f;
    }
    engine_->runCycle(now_);
  }
  double elapsed(Clock::time_point since) const { return std::chrono::duration<double>(now_ - since).count(); }
  double commandedSpeed() const {
    const ArmCommand c = arm_.lastCommand();
    return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
  }
  // Runs until the approach is done and the plan moves the arm.
  void getMoving() {
    for (int i = 0; i < 1500; ++i) {
      cycle();
      EngineSnapshot s;
      if (engine_->snapshot(&s) && s.approached && s.state == EngineState::Running && s.progress > 0.05 &&
          commandedSpeed() > 0.005)
        return;
    }
    FAIL() << "the method engine never got moving";
  }
  void expectHaltWithin(double within_s, HaltReason reason, double hold_s = 1.0) {
    const auto start = now_;
    while (commandedSpeed() != 0.0 && elapsed(start) <= within_s + 1.0) cycle();
    EXPECT_EQ(commandedSpeed(), 0.0) << "commanded velocity never reached zero";
    EXPECT_LE(elapsed(start), within_s + 1e-9);
    const auto held = now_;
    double worst = 0.0;
    while (elapsed(held) < hold_s) {
      cycle();
      worst = std::max(worst, commandedSpeed());
    }
    EXPECT_EQ(worst, 0.0) << "the arm moved again while halted";
    EngineSnapshot s;
    ASSERT_TRUE(engine_->snapshot(&s));
    EXPECT_EQ(s.halt_reason, reason) << haltReasonName(s.halt_reason) << ": " << s.message;
  }

  Engine& engine() { return *engine_; }
  SimulatedArm& arm() { return arm_; }
  FrameFault fault = FrameFault::None;

 private:
  SimulatedCamera camera_;
  SimulatedArm arm_;
  std::unique_ptr<Engine> engine_;
  DepthFramePtr frame_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  std::uint64_t sequence_ = 0;
  std::uint64_t cycles_ = 0;
};

TEST(MethodEngineFaults, StopHaltsTheMethodEngineWithinTheStopTime) {
  MethodFaultRig rig;
  rig.getMoving();
  rig.engine().stop();
  rig.expectHaltWithin(kStopTime_s, HaltReason::StopCommand);
}

TEST(MethodEngineFaults, AStaleCameraHaltsTheMethodEngine) {
  MethodFaultRig rig;
  rig.getMoving();
  rig.fault = FrameFault::Frozen;
  rig.expectHaltWithin(kStaleDetect_s + kStopTime_s, HaltReason::StaleCamera);
}

TEST(MethodEngineFaults, ALostRegionHaltsTheMethodEngineDespiteTheSmoother) {
  MethodFaultRig rig;
  rig.getMoving();
  rig.fault = FrameFault::Empty;
  rig.expectHaltWithin(0.034 + 0.01 + kStopTime_s, HaltReason::RegionLost);
}

TEST(MethodEngineFaults, ACutArmCableHaltsTheMethodEngine) {
  MethodFaultRig rig;
  rig.getMoving();
  rig.arm().setCableCut(true);
  // Commands are dropped while cut, so watch what the engine commands.
  int cycles = 0;
  EngineSnapshot s;
  do {
    rig.cycle();
    ++cycles;
    ASSERT_TRUE(rig.engine().snapshot(&s));
  } while (s.commanded_velocity_m_s.norm() != 0.0 && cycles < 100);
  EXPECT_LE(cycles * 0.01, kStopTime_s + 0.011);
  // Back on the cable: the halt is latched and the arm is told zero velocity.
  rig.arm().setCableCut(false);
  rig.expectHaltWithin(kStopTime_s, HaltReason::ArmDisconnected);
}

}  // namespace
}  // namespace bath
