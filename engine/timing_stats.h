// The engine's timing statistics: cycle time, frame-to-pose latency, start jitter, deadline misses.
// Written by the engine thread only; a copyable TimingSummary goes out in every snapshot.
#pragma once

#include "engine/latency_histogram.h"

#include <cstdint>
#include <string>

namespace bath {

struct TimingSummary {
  // Deadline misses a run may have and still count as keeping its rate: 0.5 % of cycles. Why: the
  // engine runs on a shared machine without a real-time kernel, where the whole process is
  // sometimes descheduled; a late cycle delays one command by less than a period, and a gap over
  // 3 periods is a halt of the safety filter anyway (counted with the halts).
  static constexpr double kDeadlineMissTolerance = 0.005;

  std::uint64_t cycles = 0;
  std::uint64_t frames = 0;           // new frames processed
  std::uint64_t deadline_misses = 0;  // cycles that finished after their deadline (start + period)
  double deadline_miss_max_us = 0.0;  // how far past its deadline the worst miss finished
  double cycle_p50_us = 0.0, cycle_p99_us = 0.0, cycle_max_us = 0.0;
  // The whole cycle, including the work after the command (segmentation, preview).
  double work_p50_us = 0.0, work_p99_us = 0.0, work_max_us = 0.0;
  // From the cycle picking up a new frame to the resulting pose handed to the arm.
  double frame_to_pose_p50_us = 0.0, frame_to_pose_p99_us = 0.0, frame_to_pose_max_us = 0.0;
  // From the frame's capture stamp to the pose handed to the arm (includes waiting for the cycle).
  double frame_age_p99_us = 0.0;
  // How late cycles started against their schedule.
  double start_late_p99_us = 0.0, start_late_max_us = 0.0;

  // Misses as a fraction of cycles, and whether that is within kDeadlineMissTolerance.
  double deadlineMissFraction() const { return cycles ? static_cast<double>(deadline_misses) / cycles : 0.0; }
  bool deadlineMissesWithinTolerance() const { return deadlineMissFraction() <= kDeadlineMissTolerance; }

  // One line for logs, e.g. "cycles 6000, cycle p50 0.21 ms p99 0.9 ms, ...".
  std::string describe() const;
};

class TimingStats {
 public:
  // `end_late_us`: how long after its deadline the cycle finished (a miss when positive).
  void recordCycle(double compute_us, double start_late_us, double end_late_us);
  void recordWork(double whole_cycle_us) { work_.record(whole_cycle_us); }
  void recordFrameToPose(double latency_us, double frame_age_us);
  TimingSummary summary() const;
  void clear();

 private:
  LatencyHistogram cycle_;
  LatencyHistogram work_;
  LatencyHistogram frame_to_pose_;
  LatencyHistogram frame_age_;
  LatencyHistogram start_late_;
  std::uint64_t deadline_misses_ = 0;
  double deadline_miss_max_us_ = 0.0;
};

}  // namespace bath
