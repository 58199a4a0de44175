// The engine's state as the GUI shows it. Zero is "stopped", never "moving".
#pragma once

namespace bath {

enum class EngineState : int {
  Stopped = 0,  // no routine, or the Stop latch is set (reset, then start)
  Ready,        // routine loaded (or reset), waiting for Start
  Running,      // tracking the routine
  Halting,      // decelerating to a hold (pause, fault, stop or end of routine)
  Paused,       // held by Pause; Start resumes
  Faulted,      // held by a fault; resumes after the hold-off, or on Start for a lost arm
  Finished,     // routine completed, holding
};

const char* engineStateName(EngineState state);

}  // namespace bath
