// A latest-value slot: a producer replaces the value, a consumer reads the newest one.
// Neither side ever waits on the other for longer than a pointer swap.
#pragma once

#include <atomic>
#include <memory>

namespace bath {

template <typename T>
class LatestSlot {
 public:
  void publish(std::shared_ptr<const T> value) { value_.store(std::move(value), std::memory_order_release); }
  std::shared_ptr<const T> latest() const { return value_.load(std::memory_order_acquire); }
  void clear() { value_.store(nullptr, std::memory_order_release); }

 private:
  std::atomic<std::shared_ptr<const T>> value_;
};

}  // namespace bath
