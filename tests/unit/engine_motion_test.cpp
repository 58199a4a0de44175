// The default MotionSource: constant surface speed, smooth start and end, continuous repetitions.
#include "engine/constant_speed_motion.h"

#include <gtest/gtest.h>

namespace bath {
namespace {

Routine straightRoutine(double speed_m_s, int repetitions) {
  Routine r;
  r.path_name = "line";
  r.path = CanonicalPath("line", {{0.0, 0.5}, {1.0, 0.5}});
  r.speed_m_s = speed_m_s;
  r.repetitions = repetitions;
  return r;
}

TEST(ConstantSpeedMotion, StartsSmoothlyThenRunsAtTheRoutineSpeed) {
  ConstantSpeedMotion m(straightRoutine(0.05, 1), 1.0);
  const MotionStepInput in{0.01, 0.5};  // 1 canonical unit = 0.5 m: 0.05 m/s = 0.1 units/s
  double previous_x = m.current().point.x();
  double previous_speed = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double x = m.step(in).point.x();
    const double speed = (x - previous_x) / 0.01;
    EXPECT_GE(speed, previous_speed - 1e-12) << "speed must not drop during the ramp, step " << i;
    previous_speed = speed;
    previous_x = x;
  }
  EXPECT_LT(previous_speed, 0.1 + 1e-9);
  for (int i = 0; i < 100; ++i) {
    const double x = m.step(in).point.x();
    EXPECT_NEAR((x - previous_x) / 0.01, 0.1, 1e-9);
    previous_x = x;
  }
}

TEST(ConstantSpeedMotion, FinishesAtTheEndWithoutOvershoot) {
  ConstantSpeedMotion m(straightRoutine(0.05, 1));
  MotionSample s;
  for (int i = 0; i < 5000 && s.status != MotionStatus::Finished; ++i) s = m.step({0.01, 0.5});
  EXPECT_EQ(s.status, MotionStatus::Finished);
  EXPECT_DOUBLE_EQ(s.point.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.progress, 1.0);
}

TEST(ConstantSpeedMotion, RepetitionsRunBackAndForthWithoutAJumpInPositionOrHeading) {
  ConstantSpeedMotion m(straightRoutine(0.2, 3));
  MotionSample prev = m.current(), s;
  for (int i = 0; i < 10000 && s.status != MotionStatus::Finished; ++i) {
    s = m.step({0.01, 0.5});
    EXPECT_LT((s.point - prev.point).norm(), 0.0041);
    EXPECT_GT(s.tangent.dot(prev.tangent), 0.99);
    prev = s;
  }
  EXPECT_EQ(s.status, MotionStatus::Finished);
  EXPECT_DOUBLE_EQ(s.point.x(), 1.0) << "three passes (there, back, there) end at the far end";
}

TEST(ConstantSpeedMotion, DurationOverridesSpeedAndUnknownScaleHolds) {
  Routine r = straightRoutine(0.05, 1);
  r.duration_s = 10.0;
  ConstantSpeedMotion m(r, 0.0);
  EXPECT_NEAR(m.step({1.0, 0.0}).point.x(), 0.1, 1e-12) << "duration needs no surface scale";
  ConstantSpeedMotion by_speed(straightRoutine(0.05, 1), 0.0);
  EXPECT_DOUBLE_EQ(by_speed.step({1.0, 0.0}).point.x(), 0.0) << "no scale yet: hold";
}

}  // namespace
}  // namespace bath
