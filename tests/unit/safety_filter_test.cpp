// The safety filter on its own: tracking limits and the shape of the controlled halt.
#include "engine/safety_filter.h"

#include <gtest/gtest.h>

#include <chrono>

namespace bath {
namespace {

using namespace std::chrono_literals;

struct FilterRig {
  SafetyFilter filter;
  Clock::time_point now = Clock::time_point{} + 1h;
  SafetyInput in;

  explicit FilterRig(SafetyConfig c = {}) : filter(c) {
    filter.resetTo(Pose{Eigen::Vector3d(0, 0, 0.8), Eigen::Quaterniond::Identity()});
    in.demand = MotionDemand::Track;
    in.frame_age_s = 0.01;
    in.arm = ArmConnection::Connected;
    in.dt_s = 0.01;
    in.target.status = MapStatus::Ok;
    in.target.pose.position = {0.0, 0.0, 0.8};
  }
  SafetyOutput step() {
    now += 10ms;
    in.now = now;
    return filter.step(in);
  }
};

TEST(SafetyFilter, TracksAMovingTargetWithinTheSurfaceSpeedCap) {
  FilterRig rig;
  double fastest = 0.0;
  SafetyOutput out;
  for (int i = 0; i < 300; ++i) {
    rig.in.target.pose.position.x() += 0.0005;  // 0.05 m/s
    out = rig.step();
    fastest = std::max(fastest, out.linear_velocity_m_s.norm());
  }
  EXPECT_EQ(out.mode, SafetyMode::Tracking);
  EXPECT_NEAR(out.linear_velocity_m_s.x(), 0.05, 1e-3);
  EXPECT_LT((out.pose.position - rig.in.target.pose.position).norm(), 0.005);
  EXPECT_LE(fastest, 0.10);
}

TEST(SafetyFilter, HaltRampsVelocityLinearlyToExactlyZeroAtTheStopTime) {
  FilterRig rig;
  for (int i = 0; i < 300; ++i) {
    rig.in.target.pose.position.x() += 0.0005;
    rig.step();
  }
  rig.in.demand = MotionDemand::Hold;
  const SafetyOutput first = rig.step();
  const double v0 = first.linear_velocity_m_s.norm();
  EXPECT_GT(v0, 0.04);
  EXPECT_EQ(first.mode, SafetyMode::Decelerating);
  double previous = v0;
  int cycles = 1;
  SafetyOutput out = first;
  while (out.linear_velocity_m_s.norm() != 0.0 && cycles < 100) {
    out = rig.step();
    EXPECT_LE(out.linear_velocity_m_s.norm(), previous + 1e-12);
    previous = out.linear_velocity_m_s.norm();
    ++cycles;
  }
  EXPECT_EQ(out.mode, SafetyMode::Held);
  EXPECT_LE((cycles - 1) * 0.01, rig.filter.config().stop_time_s + 1e-9);
  EXPECT_LE(rig.filter.config().stop_time_s, 0.3);
}

TEST(SafetyFilter, RegionCapsAreLowerThanTheGlobalCapAndNeverAbove) {
  EXPECT_DOUBLE_EQ(regionSpeedCap_m_s("back", 0.10), 0.10);
  EXPECT_LT(regionSpeedCap_m_s("face", 0.10), 0.05);
  EXPECT_DOUBLE_EQ(regionSpeedCap_m_s("face", 0.01), 0.01);
  EXPECT_DOUBLE_EQ(regionSpeedCap_m_s("elbow-nobody-knows", 0.10), 0.10);
}

TEST(SafetyFilter, StaleLimitIsThreeCameraPeriodsOr150msWhicheverIsShorter) {
  FilterRig rig;
  rig.in.camera_period_s = 1.0 / 30.0;
  rig.in.frame_age_s = 0.099;
  EXPECT_EQ(rig.step().reason, HaltReason::None);
  rig.in.frame_age_s = 0.101;
  EXPECT_EQ(rig.step().reason, HaltReason::StaleCamera);
  FilterRig slow;
  slow.in.camera_period_s = 1.0 / 10.0;  // 3 periods = 300 ms: the 150 ms bound wins
  slow.in.frame_age_s = 0.151;
  EXPECT_EQ(slow.step().reason, HaltReason::StaleCamera);
}

TEST(SafetyFilter, ResetIsRefusedWhileStillDecelerating) {
  FilterRig rig;
  for (int i = 0; i < 200; ++i) {
    rig.in.target.pose.position.x() += 0.0005;
    rig.step();
  }
  rig.filter.latchStop();
  rig.step();
  EXPECT_FALSE(rig.filter.reset());
  for (int i = 0; i < 40; ++i) rig.step();
  EXPECT_TRUE(rig.filter.reset());
  EXPECT_FALSE(rig.filter.stopLatched());
}

}  // namespace
}  // namespace bath
