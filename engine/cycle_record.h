// What the engine hands to a session recorder each cycle, through wait-free SPSC queues (the engine
// thread is the only producer, the recorder thread the only consumer). A full queue drops the record
// and counts it; the cycle never waits. Optional: an engine without a sink records nothing.
#pragma once

#include "engine/wash_tally.h"

#include "engine/depth_frame.h"
#include "engine/engine_event.h"
#include "engine/engine_state.h"
#include "engine/pose.h"
#include "engine/safety_filter.h"
#include "engine/spsc_queue.h"

#include <atomic>
#include <cstdint>
#include <limits>

namespace bath {

struct CycleRecord {
  std::uint64_t cycle = 0;
  Clock::time_point time{};  // the cycle's engine time
  EngineState state = EngineState::Stopped;
  SafetyMode safety_mode = SafetyMode::Held;
  HaltReason halt_reason = HaltReason::None;
  Pose target;  // the reference: the last valid mapped target
  bool target_valid = false;
  Pose executed;
  bool executed_valid = false;
  double range_m = std::numeric_limits<double>::quiet_NaN();
  double progress = 0.0;
  WashTally tally;  // washed / skipped / gone round so far
  Eigen::Vector2d canonical_tangent = Eigen::Vector2d::UnitX();  // the motion's heading (canonical, unit)
  double standoff_m = 0.0;  // of the loaded routine
  double cycle_us = 0.0;    // work of this cycle
  double frame_to_pose_us = std::numeric_limits<double>::quiet_NaN();  // only on a cycle with a new frame
  DepthFramePtr frame;      // the frame the map was built from (for its truth); null before the first
};

struct EngineRecordSink {
  // 512 cycles = 5 s at 100 Hz of slack for the recorder thread.
  SpscQueue<CycleRecord, 512> cycles;
  SpscQueue<EngineEvent, 256> events;
  std::atomic<std::uint64_t> cycles_dropped{0};
  std::atomic<std::uint64_t> events_dropped{0};
};

}  // namespace bath
