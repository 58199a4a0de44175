// The streaming engine: owns the cycle that turns camera frames and the routine into arm targets.
// This first version holds only the latched stop; the streaming cycle lands with the engine issue.
#pragma once

#include <atomic>
#include <cstdint>

namespace bath {

// Zero is "stopped", never "moving".
enum class EngineState : int { Stopped = 0, Ready, Running, Halting };

class Engine {
 public:
  // Latches a controlled halt. Safe to call from any thread, any number of times.
  void stop() {
    stop_count_.fetch_add(1, std::memory_order_relaxed);
    state_.store(EngineState::Stopped, std::memory_order_release);
  }
  EngineState state() const { return state_.load(std::memory_order_acquire); }
  std::uint64_t stopCount() const { return stop_count_.load(std::memory_order_relaxed); }

 private:
  std::atomic<EngineState> state_{EngineState::Stopped};
  std::atomic<std::uint64_t> stop_count_{0};
};

}  // namespace bath
