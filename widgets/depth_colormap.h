// False-colour mapping of depth for display (near = warm, far = cool), shared by the 2-D and 3-D views.
#pragma once

#include "engine/depth_frame.h"

#include <array>
#include <cstdint>

namespace bath {

struct DepthRange {
  float near_m = 0.5f;
  float far_m = 2.5f;
};

// A robust display range of the valid depths of a frame (2nd to 98th percentile of a sample).
DepthRange displayRange(const DepthFrame& frame);

// RGB colour of a depth inside a range; t = 0 at near (red/yellow) to 1 at far (blue).
std::array<std::uint8_t, 3> depthColour(float depth_m, const DepthRange& range);

// depthColour() of one range as a table: the views colour a few hundred thousand pixels per frame,
// and a lookup costs a fraction of the ramp's arithmetic. kSteps steps across the range are finer
// than one colour level of the ramp (at most 255 * 1.3 / kSteps = 0.16 levels per step).
class DepthColourTable {
 public:
  static constexpr int kSteps = 2048;
  explicit DepthColourTable(const DepthRange& range);
  // The colour of a depth (outside the range: the colour of its nearer end; NaN: the near colour).
  std::array<std::uint8_t, 3> operator()(float depth_m) const { return rgb_[index(depth_m)]; }
  // The same colour packed as 0xffRRGGBB (QRgb).
  std::uint32_t packed(float depth_m) const { return packed_[index(depth_m)]; }

 private:
  int index(float depth_m) const {
    const float x = (depth_m - near_m_) * scale_ + 0.5f;
    return !(x > 0.0f) ? 0 : (x >= static_cast<float>(kSteps) ? kSteps : static_cast<int>(x));
  }
  float near_m_, scale_;
  std::array<std::array<std::uint8_t, 3>, kSteps + 1> rgb_;
  std::array<std::uint32_t, kSteps + 1> packed_;
};

}  // namespace bath
