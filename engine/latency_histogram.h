// A fixed-size histogram of durations in microseconds: recording never allocates, so the engine
// cycle can time itself for hours without its memory growing.
#pragma once

#include <array>
#include <cstdint>

namespace bath {

class LatencyHistogram {
 public:
  static constexpr int kMaxMicros = 20000;  // longer durations land in the overflow bin

  void record(double micros);
  void clear();
  std::uint64_t count() const { return count_; }
  double maxMicros() const { return max_us_; }
  double meanMicros() const { return count_ ? sum_us_ / static_cast<double>(count_) : 0.0; }
  // The q-quantile (0..1) with 1 µs resolution; 0 when empty. The overflow bin reports the maximum.
  double quantileMicros(double q) const;

 private:
  std::array<std::uint32_t, kMaxMicros + 1> bins_{};
  std::uint64_t count_ = 0;
  double sum_us_ = 0.0;
  double max_us_ = 0.0;
};

}  // namespace bath
