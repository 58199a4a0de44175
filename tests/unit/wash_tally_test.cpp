// The wash tally: what of a routine's path was washed, and what was skipped or gone round. These
// checks must be able to fail: a tally that always said "100 % washed" would fail all but the first.
#include "engine/constant_speed_motion.h"
#include "engine/planner_motion.h"
#include "engine/routine.h"
#include "engine/wash_tally.h"

#include <gtest/gtest.h>

namespace bath {
namespace {

Routine straight(int repetitions = 1) {
  Routine r;
  r.path_name = "straight";
  r.path = CanonicalPath("straight", {{0.1, 0.5}, {0.9, 0.5}});
  r.speed_m_s = 0.05;
  r.repetitions = repetitions;
  return r;
}

MotionSample runToEnd(MotionSource& motion, bool arm_following = true, int max_steps = 200000) {
  MotionSample s = motion.current();
  for (int i = 0; i < max_steps && s.status != MotionStatus::Finished; ++i)
    s = motion.step({0.01, 0.4, arm_following});
  return s;
}

TEST(WashTally, AWholePathFollowedIsAllWashed) {
  for (int reps : {1, 3}) {
    PlannerMotion motion(straight(reps));
    const MotionSample s = runToEnd(motion);
    ASSERT_EQ(s.status, MotionStatus::Finished);
    EXPECT_NEAR(s.tally.washed, 1.0, 1e-6) << reps << " repetitions";
    EXPECT_NEAR(s.tally.notWashed(), 0.0, 1e-9);
    EXPECT_EQ(describeTally(s.tally).rfind("100 % of the path washed", 0), 0u) << describeTally(s.tally);
  }
}

TEST(WashTally, ASensitiveAreaGoneRoundIsNotCountedAsWashed) {
  Routine r = straight();
  r.obstacles = {Obstacle::disk({0.5, 0.5}, 0.08)};
  PlannerMotion motion(r);
  const MotionSample s = runToEnd(motion);
  ASSERT_EQ(s.status, MotionStatus::Finished);
  // The disk covers 0.16 of the 0.8 path (more with its inflation): a fifth or so was gone round.
  EXPECT_GT(s.tally.lostTo(WashLoss::Sensitive), 0.15);
  EXPECT_LT(s.tally.washed, 0.85);
  EXPECT_NEAR(s.tally.accounted(), 1.0, 1e-6);
  EXPECT_NEAR(s.tally.where(WashLoss::Sensitive).x(), 0.5, 0.02);
  EXPECT_NE(describeTally(s.tally).find("gone round sensitive areas"), std::string::npos) << describeTally(s.tally);
}

TEST(WashTally, AStretchSkippedAsUnseenIsReportedAndNeverRoundsUpToAll) {
  std::string error;
  auto routine = routineForPath("sinusoid", &error);
  ASSERT_TRUE(routine) << error;
  routine->duration_s = 20.0;
  PlannerMotion motion(*routine);
  const std::vector<Eigen::Vector2d> points = motion.preview(40);
  std::vector<bool> mappable(points.size(), true);
  for (std::size_t i = 30; i < mappable.size(); ++i) mappable[i] = false;
  ASSERT_FALSE(motion.avoidUnmappable(points, mappable, 0.5).empty());
  const MotionSample s = runToEnd(motion);
  ASSERT_EQ(s.status, MotionStatus::Finished);
  EXPECT_DOUBLE_EQ(s.progress, 1.0) << "the routine is over";
  // The last quarter of the only pass was not washed.
  EXPECT_NEAR(s.tally.lostTo(WashLoss::Unseen), 0.25, 0.05);
  EXPECT_NEAR(s.tally.accounted(), 1.0, 1e-6);
  const std::string text = describeTally(s.tally);
  EXPECT_EQ(text.find("100 %"), std::string::npos) << text;
  EXPECT_NE(text.find("skipped, the camera could not see it"), std::string::npos) << text;
}

TEST(WashTally, AnArmThatDoesNotFollowWashesNothing) {
  ConstantSpeedMotion constant(straight());
  const MotionSample c = runToEnd(constant, false);
  EXPECT_NEAR(c.tally.washed, 0.0, 1e-12);
  EXPECT_NEAR(c.tally.lostTo(WashLoss::Unseen), 1.0, 1e-6);
  // The planner ends such a routine after one pass of nothing seen, with the rest booked as unseen.
  PlannerMotion planner(straight(5));
  const MotionSample p = runToEnd(planner, false);
  ASSERT_EQ(p.status, MotionStatus::Finished);
  EXPECT_NEAR(p.tally.washed, 0.0, 1e-12);
  EXPECT_NEAR(p.tally.lostTo(WashLoss::Unseen), 1.0, 1e-6);
  EXPECT_LT(p.progress, 1.0 + 1e-12);
}

TEST(WashTally, APreviewTakenBeforeASkipPlansNothing) {
  PlannerMotion motion(straight(5));
  // An unseen stretch too long to go round (0.27 of the 0.8 path), with seen ground close after it.
  std::vector<Eigen::Vector2d> points = motion.preview(96);
  std::vector<bool> mappable(points.size(), true);
  for (std::size_t i = 0; i < points.size(); ++i) mappable[i] = !(points[i].x() > 0.45 && points[i].x() < 0.72);
  ASSERT_NE(motion.avoidUnmappable(points, mappable, 0.5).rfind("skipping", 0), std::string::npos);
  // A stale preview (taken before the skip, arriving after it) must not schedule another skip.
  const std::vector<Eigen::Vector2d> stale = motion.preview(96);
  std::vector<bool> stale_mappable(stale.size(), true);
  for (std::size_t i = 60; i < stale.size(); ++i) stale_mappable[i] = false;
  MotionSample s = motion.current();
  const double before = s.tally.lostTo(WashLoss::Unseen);
  for (int i = 0; i < 2000 && s.tally.lostTo(WashLoss::Unseen) == before; ++i) s = motion.step({0.01, 0.4, true});
  ASSERT_GT(s.tally.lostTo(WashLoss::Unseen), before) << "the skip was not taken";
  EXPECT_TRUE(motion.avoidUnmappable(stale, stale_mappable, 0.5).empty()) << "a stale preview changed the plan";
  s = runToEnd(motion);
  EXPECT_EQ(s.status, MotionStatus::Finished);
  EXPECT_GT(s.tally.washed, 0.9) << describeTally(s.tally);
}

TEST(WashTally, FieldsRoundTripAndRejectNonsense) {
  WashTally t;
  t.addWashed(0.81);
  t.addLost(WashLoss::Unseen, 0.19, {0.5, 0.85});
  WashTally back;
  ASSERT_TRUE(parseTallyFields("completed; " + tallyFields(t), &back));
  EXPECT_NEAR(back.washed, 0.81, 1e-4);
  EXPECT_NEAR(back.lostTo(WashLoss::Unseen), 0.19, 1e-4);
  EXPECT_NEAR(back.where(WashLoss::Unseen).y(), 0.85, 1e-3);
  EXPECT_FALSE(parseTallyFields("completed", &back));
  EXPECT_FALSE(parseTallyFields("washed=nan skipped_unseen=0 gone_round_unseen=0 gone_round_sensitive=0", &back));
  EXPECT_FALSE(parseTallyFields("washed=7 skipped_unseen=0 gone_round_unseen=0 gone_round_sensitive=0", &back));
}

}  // namespace
}  // namespace bath
