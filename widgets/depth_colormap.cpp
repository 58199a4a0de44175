#include "widgets/depth_colormap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bath {

DepthRange displayRange(const DepthFrame& frame) {
  std::vector<float> sample;
  sample.reserve(4096);
  const std::size_t n = frame.depth_m.size();
  const std::size_t step = std::max<std::size_t>(1, n / 4096);
  for (std::size_t i = 0; i < n; i += step) {
    const float z = frame.depth_m[i];
    if (std::isfinite(z) && z > 0.0f) sample.push_back(z);
  }
  if (sample.size() < 2) return {};
  const auto lo = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() * 2 / 100);
  const auto hi = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() * 98 / 100);
  std::nth_element(sample.begin(), lo, sample.end());
  const float near_m = *lo;
  std::nth_element(sample.begin(), hi, sample.end());
  const float far_m = *hi;
  if (!(far_m > near_m + 0.01f)) return {near_m - 0.05f, near_m + 0.05f};
  return {near_m, far_m};
}

std::array<std::uint8_t, 3> depthColour(float depth_m, const DepthRange& range) {
  const float t = std::clamp((depth_m - range.near_m) / (range.far_m - range.near_m), 0.0f, 1.0f);
  // A perceptually ordered ramp: yellow-orange near, through magenta, to deep blue far.
  const float r = std::clamp(1.0f - 0.85f * t * t, 0.0f, 1.0f);
  const float g = std::clamp(0.85f - 1.3f * t + 0.55f * t * t, 0.0f, 1.0f);
  const float b = std::clamp(0.15f + 0.85f * t, 0.0f, 1.0f);
  return {static_cast<std::uint8_t>(r * 255.0f), static_cast<std::uint8_t>(g * 255.0f),
          static_cast<std::uint8_t>(b * 255.0f)};
}

DepthColourTable::DepthColourTable(const DepthRange& range)
    : near_m_(range.near_m),
      scale_(range.far_m > range.near_m ? static_cast<float>(kSteps) / (range.far_m - range.near_m) : 0.0f) {
  for (int i = 0; i <= kSteps; ++i) {
    const float z = scale_ > 0.0f ? range.near_m + static_cast<float>(i) / scale_ : range.near_m;
    rgb_[static_cast<std::size_t>(i)] = depthColour(z, range);
    const auto& c = rgb_[static_cast<std::size_t>(i)];
    packed_[static_cast<std::size_t>(i)] = 0xff000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
  }
}

}  // namespace bath
