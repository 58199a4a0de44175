// A wait-free latest-value channel for one writer thread and one reader thread (a triple buffer):
// each side only ever does one atomic exchange, so neither can be held up by the other being
// descheduled. The engine publishes its snapshot through it; std::atomic<std::shared_ptr> is not
// used there because libstdc++ implements it with a lock bit that a preempted reader would hold.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

namespace bath {

template <typename T>
class TripleBuffer {
 public:
  // Writer side: fill the back buffer, then publish it.
  T& back() { return buffers_[back_]; }
  void publish() {
    const std::uint8_t previous = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
  }

  // Reader side: the newest published value (the same one again when nothing new arrived).
  // Returns false when nothing was ever published.
  bool read(T* out) {
    if (middle_.load(std::memory_order_acquire) & kFresh) {
      const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
      front_ = previous & kIndexMask;
      has_value_ = true;
    }
    if (!has_value_) return false;
    *out = buffers_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;
  std::array<T, 3> buffers_{};
  std::uint8_t back_ = 0;   // writer-owned
  std::uint8_t front_ = 1;  // reader-owned
  bool has_value_ = false;  // reader-owned
  alignas(64) std::atomic<std::uint8_t> middle_{2};
};

}  // namespace bath
