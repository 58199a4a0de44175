// The typed commands the GUI (or the CLI) sends to the engine thread through its SPSC queue.
// Stop is deliberately not among them: Engine::stop() is an atomic latch callable from any thread.
#pragma once

#include "engine/routine.h"

#include <memory>

namespace bath {

enum class EngineCommandType : int { None = 0, LoadRoutine, Start, Pause, Reset };

struct EngineCommand {
  EngineCommandType type = EngineCommandType::None;
  std::shared_ptr<const Routine> routine;  // LoadRoutine of one step
  std::shared_ptr<const WashPlan> plan;    // LoadRoutine of a whole wash (taken before `routine`)
};

}  // namespace bath
