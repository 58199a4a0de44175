// What the GUI polls from the engine: one immutable snapshot per cycle through a latest-value slot.
#pragma once

#include "engine/engine_state.h"
#include "engine/pose.h"
#include "engine/safety_filter.h"
#include "engine/step_transfer.h"
#include "engine/timing_stats.h"
#include "engine/wash_tally.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bath {

struct EngineSnapshot {
  std::uint64_t cycle = 0;
  Clock::time_point time{};
  EngineState state = EngineState::Stopped;
  SafetyMode safety_mode = SafetyMode::Held;
  HaltReason halt_reason = HaltReason::None;
  std::string message;  // why the engine is not running, for the status bar

  Pose target;               // the last valid target (held when the region is lost)
  bool target_valid = false;
  Pose commanded;            // what the arm was told this cycle
  Eigen::Vector3d commanded_velocity_m_s = Eigen::Vector3d::Zero();
  Pose executed;             // what the arm reports
  bool executed_valid = false;
  double range_m = 0.0;      // tool range finder, NaN when none
  ArmConnection arm = ArmConnection::Disconnected;

  std::string routine_name;  // the current step's path
  double progress = 0.0;     // how far through the whole wash (1 at its end, whatever was left out)
  WashTally tally;           // what of it was washed, and what was skipped or gone round and why
  // The wash's steps: which one runs (from 0), how many, how far through it and what of it was
  // washed; the tallies of the steps already finished (each a fraction of its own step's path).
  // The whole-wash figures above weigh every step equally.
  std::size_t step_index = 0;
  std::size_t step_count = 0;
  double step_progress = 0.0;
  WashTally step_tally;
  std::shared_ptr<const std::vector<WashTally>> finished_step_tallies;
  // Between two steps: which leg of the transfer, and the commanded tool's distance from the live
  // surface (NaN outside a transfer).
  TransferPhase transfer_phase = TransferPhase::None;
  double transfer_clearance_m = 0.0;
  bool approached = false;  // the arm reached the routine's start; the plan is running
  Eigen::Vector2d canonical_target = Eigen::Vector2d::Constant(0.5);
  // The tool heading in canonical space there (unit): with the object's own frame it gives the
  // tangent the tool should have on the true surface (engine/table_one.h).
  Eigen::Vector2d canonical_tangent = Eigen::Vector2d::UnitX();
  // The remaining path mapped to tool poses (base frame), refreshed when a new frame arrives.
  std::shared_ptr<const std::vector<Pose>> preview_path;

  std::uint64_t frames = 0;
  TimingSummary timing;  // refreshed ten times a second
};

}  // namespace bath
