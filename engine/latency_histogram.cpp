#include "engine/latency_histogram.h"

#include <algorithm>
#include <cmath>

namespace bath {

void LatencyHistogram::record(double micros) {
  if (!std::isfinite(micros)) return;
  micros = std::max(0.0, micros);
  const int bin = micros >= kMaxMicros ? kMaxMicros : static_cast<int>(micros);
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
  sum_us_ += micros;
  max_us_ = std::max(max_us_, micros);
}

void LatencyHistogram::clear() {
  bins_.fill(0);
  count_ = 0;
  sum_us_ = 0.0;
  max_us_ = 0.0;
}

double LatencyHistogram::quantileMicros(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (int i = 0; i <= kMaxMicros; ++i) {
    seen += bins_[static_cast<std::size_t>(i)];
    if (seen >= std::max<std::uint64_t>(rank, 1)) return i == kMaxMicros ? max_us_ : i + 0.5;
  }
  return max_us_;
}

}  // namespace bath
