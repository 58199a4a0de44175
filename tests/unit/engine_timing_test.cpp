// Timing statistics: quantiles from the fixed histogram.
#include "engine/timing_stats.h"

#include <gtest/gtest.h>

namespace bath {
namespace {

TEST(LatencyHistogram, QuantilesHaveMicrosecondResolution) {
  LatencyHistogram h;
  for (int i = 1; i <= 1000; ++i) h.record(i);  // 1..1000 us
  EXPECT_NEAR(h.quantileMicros(0.5), 500.0, 1.0);
  EXPECT_NEAR(h.quantileMicros(0.99), 990.0, 1.0);
  EXPECT_DOUBLE_EQ(h.maxMicros(), 1000.0);
  EXPECT_EQ(h.count(), 1000u);
}

TEST(LatencyHistogram, LongDurationsLandInTheOverflowBinAndReportTheMaximum) {
  LatencyHistogram h;
  h.record(10.0);
  h.record(75000.0);
  EXPECT_DOUBLE_EQ(h.quantileMicros(1.0), 75000.0);
}

TEST(TimingStats, CountsDeadlineMisses) {
  TimingStats t;
  t.recordCycle(100, 5, -9895.0);  // finished well before its deadline
  t.recordCycle(12000, 5, 2005.0);  // 2 ms past it
  t.recordFrameToPose(800, 20000);
  const TimingSummary s = t.summary();
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_EQ(s.deadline_misses, 1u);
  EXPECT_DOUBLE_EQ(s.deadline_miss_max_us, 2005.0);
  EXPECT_DOUBLE_EQ(s.deadlineMissFraction(), 0.5);
  EXPECT_FALSE(s.deadlineMissesWithinTolerance());
  EXPECT_EQ(s.frames, 1u);
  EXPECT_NEAR(s.frame_to_pose_p99_us, 800.0, 1.0);
  EXPECT_NE(s.describe().find("deadline misses 1"), std::string::npos);
}

TEST(TimingStats, OneMissInAThousandCyclesIsWithinTheTolerance) {
  TimingStats t;
  for (int i = 0; i < 999; ++i) t.recordCycle(100, 5, -9000.0);
  t.recordCycle(100, 5, 500.0);
  EXPECT_EQ(t.summary().deadline_misses, 1u);
  EXPECT_TRUE(t.summary().deadlineMissesWithinTolerance());
  for (int i = 0; i < 10; ++i) t.recordCycle(100, 5, 500.0);
  EXPECT_FALSE(t.summary().deadlineMissesWithinTolerance());  // 11 of 1010
}

}  // namespace
}  // namespace bath
