// Fault injection: every safety rule, each asserting that the arm's commanded velocity reaches
// exactly zero (within the controlled-halt time) and stays there.
#include "support/engine_rig.h"

#include <gtest/gtest.h>

#include <optional>

namespace bath::test {
namespace {

constexpr double kStopTime_s = 0.3;       // requirement: decelerate to zero within 0.3 s
constexpr double kStaleDetect_s = 0.101;  // 3 periods at 30 Hz (< 150 ms), plus one cycle

// Runs the rig until it tracks at speed.
void getMoving(EngineRig& rig) {
  rig.run(1.0);
  ASSERT_EQ(rig.engine().state(), EngineState::Running);
  ASSERT_GT(rig.commandedSpeed(), 0.01) << "the rig should be moving before the fault";
}

std::optional<EngineEvent> findEvent(Engine& engine, EngineEventKind kind, HaltReason reason) {
  std::optional<EngineEvent> found;
  while (auto ev = engine.popEvent())
    if (!found && ev->kind == kind && ev->reason == reason) found = ev;
  return found;
}

TEST(SafetyRules, StopLatchesAControlledHaltThatNeedsResetAndStart) {
  EngineRig rig;
  getMoving(rig);
  rig.engine().stop();
  rig.expectHaltWithin(kStopTime_s, 1.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Stopped);
  // Start alone does not move it.
  rig.engine().start();
  rig.run(1.0);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::CommandRefused, HaltReason::StopCommand).has_value());
  // Reset alone does not move it either.
  rig.engine().reset();
  rig.run(1.0);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Ready);
  // Reset then Start does.
  rig.engine().start();
  rig.run(2.0);
  EXPECT_GT(rig.commandedSpeed(), 0.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Running);
}

TEST(SafetyRules, AScreenThatStopsAnsweringHaltsAndLatchesUntilANewStart) {
  SafetyConfig safety;
  safety.operator_timeout_s = 1.0;
  EngineRig rig(0.125, "back", safety);
  rig.engine().operatorAlive(rig.now());
  getMoving(rig);
  // The screen stays alive while it answers: still moving after a second of heartbeats.
  for (int i = 0; i < 10; ++i) {
    rig.engine().operatorAlive(rig.now());
    rig.run(0.1);
  }
  ASSERT_EQ(rig.engine().state(), EngineState::Running);
  // Then it freezes: no heartbeat for longer than the limit halts the arm.
  const Clock::time_point last_alive = rig.now();
  rig.run(1.0);
  rig.expectHaltWithin(0.02 + kStopTime_s, 1.0);
  EXPECT_GE(rig.elapsed(last_alive), 1.0);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::OperatorLost);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Halt, HaltReason::OperatorLost).has_value());
  // The screen answering again does not restart the arm by itself...
  for (int i = 0; i < 20; ++i) {
    rig.engine().operatorAlive(rig.now());
    rig.run(0.1);
  }
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::OperatorLost);
  // ...a new Start does.
  rig.engine().start();
  for (int i = 0; i < 20; ++i) {
    rig.engine().operatorAlive(rig.now());
    rig.run(0.1);
  }
  EXPECT_EQ(rig.engine().state(), EngineState::Running);
  EXPECT_GT(rig.commandedSpeed(), 0.0);
}

TEST(SafetyRules, WithoutAScreenToWatchNoHeartbeatIsNeeded) {
  EngineRig rig;  // operator_timeout_s = 0: the headless CLI
  getMoving(rig);
  rig.run(3.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Running);
  EXPECT_GT(rig.commandedSpeed(), 0.0);
}

TEST(SafetyRules, StaleCameraHaltsAndStaysHaltedWhileNoFramesArrive) {
  EngineRig rig;
  getMoving(rig);
  rig.freezeCamera(true);
  rig.expectHaltWithin(kStaleDetect_s + kStopTime_s, 2.0);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::StaleCamera);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Halt, HaltReason::StaleCamera).has_value());
}

TEST(SafetyRules, RegionLostHoldsTheLastValidPoseAndHalts) {
  EngineRig rig;
  getMoving(rig);
  const Pose last_valid = rig.snap().target;
  rig.mapper().fault = MapperFault::RegionLost;
  rig.expectHaltWithin(kStopTime_s + 0.011, 2.0);
  const EngineSnapshot s = rig.snap();
  EXPECT_EQ(s.halt_reason, HaltReason::RegionLost);
  EXPECT_EQ(s.state, EngineState::Faulted);
  // The held target is the last valid one (within one cycle of motion before the fault).
  EXPECT_LT((s.target.position - last_valid.position).norm(), 0.002);
}

TEST(SafetyRules, InvalidPoseHoldsTheLastValidPoseAndHalts) {
  EngineRig rig;
  getMoving(rig);
  rig.mapper().fault = MapperFault::TooFewPixels;
  rig.expectHaltWithin(kStopTime_s + 0.011, 2.0);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::InvalidPose);
  EXPECT_TRUE(rig.snap().target_valid);
}

TEST(SafetyRules, NonFinitePoseIsRejectedHaltsAndIsLogged) {
  EngineRig rig;
  getMoving(rig);
  rig.mapper().fault = MapperFault::NaN;
  rig.expectHaltWithin(kStopTime_s + 0.011, 2.0);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Rejected, HaltReason::NonFinitePose).has_value());
  EXPECT_GT(rig.engine().safety().rejectedTargets(), 0u);
  EXPECT_TRUE(rig.snap().commanded.isFinite());
}

TEST(SafetyRules, NonOrthonormalPoseIsRejectedHaltsAndIsLogged) {
  EngineRig rig;
  getMoving(rig);
  rig.mapper().fault = MapperFault::NonOrthonormal;
  rig.expectHaltWithin(kStopTime_s + 0.011, 2.0);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Rejected, HaltReason::NonOrthonormalPose).has_value());
}

TEST(SafetyRules, TargetStepLargerThanSpeedLimitTimesDtIsRejected) {
  EngineRig rig;
  getMoving(rig);
  const Eigen::Vector3d before = rig.snap().commanded.position;
  rig.mapper().fault = MapperFault::Jump;  // 0.2 m in one 10 ms cycle: 20 m/s
  rig.cycle();
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Rejected, HaltReason::StepTooLarge).has_value());
  // Rejected until a 1 m/s motion could have got there (0.2 s), then the resume hold-off (0.5 s).
  rig.expectHaltWithin(kStopTime_s, 0.4);
  // The commanded pose never went towards the jumped target.
  EXPECT_LT((rig.snap().commanded.position - before).norm(), 0.02);
}

TEST(SafetyRules, TargetOutsideTheWorkspaceBoxIsRejectedAndHalts) {
  EngineRig rig;
  getMoving(rig);
  rig.mapper().fault = MapperFault::OutsideWorkspace;
  rig.expectHaltWithin(kStopTime_s + 0.011, 2.0);
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Rejected, HaltReason::OutsideWorkspace).has_value());
  EXPECT_TRUE(rig.engine().safety().config().workspace.contains(rig.snap().commanded.position));
}

TEST(SafetyRules, SurfaceSpeedIsCappedAtTheDefaultAndLowerForTheFace) {
  for (const auto& [region, cap] : {std::pair<std::string, double>{"back", 0.10}, {"face", 0.03}}) {
    // 0.5 m/s asked: below the step limit (1 m/s), far above the cap.
    EngineRig rig(1.25, region);
    double fastest = 0.0;
    for (int i = 0; i < 150; ++i) {
      rig.cycle();
      fastest = std::max(fastest, rig.arm().lastCommand().linear_velocity_m_s.norm());
    }
    EXPECT_LE(fastest, cap + 1e-9) << region;
    EXPECT_GT(fastest, 0.5 * cap) << region;
    rig.engine().pause();
    rig.expectHaltWithin(kStopTime_s, 1.0);
  }
}

TEST(SafetyRules, ArmDisconnectedHaltsWithAClearMessageAndStaysHaltedAfterReconnect) {
  EngineRig rig;
  getMoving(rig);
  rig.arm().setCableCut(true);
  const auto cut = rig.now();
  while (rig.snap().commanded_velocity_m_s.norm() != 0.0 && rig.elapsed(cut) < 1.0) rig.cycle();
  EXPECT_LE(rig.elapsed(cut), kStopTime_s + 0.011);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::ArmDisconnected);
  EXPECT_NE(rig.snap().message.find("disconnected"), std::string::npos) << rig.snap().message;
  // The arm itself brakes on its watchdog while it hears nothing.
  rig.run(1.0);
  EXPECT_LT(rig.arm().feedback(rig.now()).executed_velocity_m_s.norm(), 1e-9);
  // Back on the cable: the halt is latched, the arm is told zero velocity until a new Start.
  rig.arm().setCableCut(false);
  rig.expectHaltWithin(0.011, 1.0);
  rig.engine().start();
  rig.run(2.0);
  EXPECT_GT(rig.commandedSpeed(), 0.0);
}

TEST(SafetyRules, EngineCycleOverrunHalts) {
  EngineRig rig;
  getMoving(rig);
  // The engine thread was not scheduled for 50 ms (5 periods); the cycle after the gap halts.
  rig.skip(std::chrono::milliseconds(40));
  rig.cycle();
  EXPECT_TRUE(findEvent(rig.engine(), EngineEventKind::Halt, HaltReason::CycleOverrun).has_value());
  rig.expectHaltWithin(kStopTime_s, 0.2);
}

TEST(SafetyRules, ATransientFaultResumesOnlyAfterTheHoldoff) {
  EngineRig rig;
  getMoving(rig);
  rig.mapper().fault = MapperFault::RegionLost;
  rig.expectHaltWithin(kStopTime_s + 0.011, 0.5);
  rig.mapper().fault = MapperFault::None;
  const auto cleared = rig.now();
  while (rig.commandedSpeed() == 0.0 && rig.elapsed(cleared) < 2.0) rig.cycle();
  EXPECT_GE(rig.elapsed(cleared), rig.engine().safety().config().resume_holdoff_s);
  EXPECT_LT(rig.elapsed(cleared), 1.0);
}

TEST(SimulatedArmWatchdog, BrakesToRestWhenCommandsStopArriving) {
  EngineRig rig;
  getMoving(rig);
  // The engine dies: no more commands. The arm must stop by itself.
  auto t = rig.now();
  double speed = 1.0;
  for (int i = 0; i < 100; ++i) {
    t += std::chrono::milliseconds(10);
    speed = rig.arm().feedback(t).executed_velocity_m_s.norm();
  }
  EXPECT_LT(speed, 1e-9);
}

}  // namespace
}  // namespace bath::test
