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

}  // namespace bath
