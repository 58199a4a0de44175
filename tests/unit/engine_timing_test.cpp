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
  t.recordCycle(100, 5, false);
  t.recordCycle(12000, 5, true);
  t.recordFrameToPose(800, 20000);
  const TimingSummary s = t.summary();
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_EQ(s.deadline_misses, 1u);
  EXPECT_EQ(s.frames, 1u);
  EXPECT_NEAR(s.frame_to_pose_p99_us, 800.0, 1.0);
  EXPECT_NE(s.describe().find("deadline misses 1"), std::string::npos);
}

}  // namespace
}  // namespace bath
