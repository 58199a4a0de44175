// The engine's timing statistics: cycle time, frame-to-pose latency, start jitter, deadline misses.
// Written by the engine thread only; a copyable TimingSummary goes out in every snapshot.
#pragma once

#include "engine/latency_histogram.h"

#include <cstdint>
#include <string>

namespace bath {

struct TimingSummary {
  std::uint64_t cycles = 0;
  std::uint64_t frames = 0;           // new frames processed
  std::uint64_t deadline_misses = 0;  // cycles that finished after their deadline (start + period)
  double cycle_p50_us = 0.0, cycle_p99_us = 0.0, cycle_max_us = 0.0;
  // From the cycle picking up a new frame to the resulting pose handed to the arm.
  double frame_to_pose_p50_us = 0.0, frame_to_pose_p99_us = 0.0, frame_to_pose_max_us = 0.0;
  // From the frame's capture stamp to the pose handed to the arm (includes waiting for the cycle).
  double frame_age_p99_us = 0.0;
  // How late cycles started against their schedule.
  double start_late_p99_us = 0.0, start_late_max_us = 0.0;

  // One line for logs, e.g. "cycles 6000, cycle p50 0.21 ms p99 0.9 ms, ...".
  std::string describe() const;
};

class TimingStats {
 public:
  void recordCycle(double compute_us, double start_late_us, bool deadline_missed);
  void recordFrameToPose(double latency_us, double frame_age_us);
  TimingSummary summary() const;
  void clear();

 private:
  LatencyHistogram cycle_;
  LatencyHistogram frame_to_pose_;
  LatencyHistogram frame_age_;
  LatencyHistogram start_late_;
  std::uint64_t deadline_misses_ = 0;
};

}  // namespace bath
