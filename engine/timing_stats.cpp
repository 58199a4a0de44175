#include "engine/timing_stats.h"

#include <algorithm>
#include <cstdio>

namespace bath {

void TimingStats::recordCycle(double compute_us, double start_late_us, double end_late_us) {
  cycle_.record(compute_us);
  start_late_.record(start_late_us);
  if (end_late_us > 0.0) {
    ++deadline_misses_;
    deadline_miss_max_us_ = std::max(deadline_miss_max_us_, end_late_us);
  }
}

void TimingStats::recordFrameToPose(double latency_us, double frame_age_us) {
  frame_to_pose_.record(latency_us);
  frame_age_.record(frame_age_us);
}

TimingSummary TimingStats::summary() const {
  TimingSummary s;
  s.cycles = cycle_.count();
  s.frames = frame_to_pose_.count();
  s.deadline_misses = deadline_misses_;
  s.deadline_miss_max_us = deadline_miss_max_us_;
  s.cycle_p50_us = cycle_.quantileMicros(0.50);
  s.cycle_p99_us = cycle_.quantileMicros(0.99);
  s.cycle_max_us = cycle_.maxMicros();
  s.work_p50_us = work_.quantileMicros(0.50);
  s.work_p99_us = work_.quantileMicros(0.99);
  s.work_max_us = work_.maxMicros();
  s.frame_to_pose_p50_us = frame_to_pose_.quantileMicros(0.50);
  s.frame_to_pose_p99_us = frame_to_pose_.quantileMicros(0.99);
  s.frame_to_pose_max_us = frame_to_pose_.maxMicros();
  s.frame_age_p99_us = frame_age_.quantileMicros(0.99);
  s.start_late_p99_us = start_late_.quantileMicros(0.99);
  s.start_late_max_us = start_late_.maxMicros();
  return s;
}

void TimingStats::clear() {
  cycle_.clear();
  work_.clear();
  frame_to_pose_.clear();
  frame_age_.clear();
  start_late_.clear();
  deadline_misses_ = 0;
  deadline_miss_max_us_ = 0.0;
}

std::string TimingSummary::describe() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "cycles %llu, deadline misses %llu, cycle p50 %.3f ms p99 %.3f ms max %.3f ms, "
                "frames %llu, frame-to-pose p50 %.3f ms p99 %.3f ms max %.3f ms, frame age p99 %.1f ms, "
                "start lateness p99 %.3f ms max %.3f ms",
                static_cast<unsigned long long>(cycles), static_cast<unsigned long long>(deadline_misses),
                cycle_p50_us / 1e3, cycle_p99_us / 1e3, cycle_max_us / 1e3, static_cast<unsigned long long>(frames),
                frame_to_pose_p50_us / 1e3, frame_to_pose_p99_us / 1e3, frame_to_pose_max_us / 1e3,
                frame_age_p99_us / 1e3, start_late_p99_us / 1e3, start_late_max_us / 1e3);
  return buf;
}

}  // namespace bath
