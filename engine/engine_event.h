// Something worth a log line that happened inside the engine cycle (a halt and why, a refused
// command, a finished routine), passed out through an SPSC queue so the cycle never does I/O.
#pragma once

#include "engine/depth_frame.h"
#include "engine/safety_filter.h"

#include <string>

namespace bath {

enum class EngineEventKind : int { Info = 0, Halt, Rejected, CommandRefused };

struct EngineEvent {
  EngineEventKind kind = EngineEventKind::Info;
  HaltReason reason = HaltReason::None;
  Clock::time_point time{};
  std::string message;
};

}  // namespace bath
