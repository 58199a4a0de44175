// A bounded single-producer/single-consumer queue for typed commands from the GUI to the engine.
// Both ends are wait-free: a full queue refuses the push instead of blocking the producer, so the
// GUI never waits on the engine and the engine never waits on the GUI.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <optional>
#include <utility>

namespace bath {

template <typename T, std::size_t Capacity>
class SpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");

 public:
  // Producer side. Returns false (and keeps `value`) when the queue is full.
  bool push(T&& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head & (Capacity - 1)] = std::move(value);
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  bool push(const T& value) {
    T copy = value;
    return push(std::move(copy));
  }

  // Consumer side. Empty optional when nothing is queued.
  std::optional<T> pop() {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return std::nullopt;
    std::optional<T> out(std::move(slots_[tail & (Capacity - 1)]));
    // Leave a moved-from default in the slot so shared resources are released promptly.
    slots_[tail & (Capacity - 1)] = T{};
    tail_.store(tail + 1, std::memory_order_release);
    return out;
  }

  // Approximate when called concurrently; exact from either side when the other is idle.
  std::size_t size() const { return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire); }
  static constexpr std::size_t capacity() { return Capacity; }

 private:
  std::array<T, Capacity> slots_{};
  // Separate cache lines: the producer writes head_, the consumer writes tail_.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace bath
