#include "engine/robot_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bath {
namespace {

constexpr float kArmDepthMargin_m = 0.05f;

}  // namespace

std::size_t robotPixelsUnderTool(const DepthFrame& used, const Pose& tool, double standoff_m,
                                 const Eigen::Isometry3d& camera_to_base, double radius_m) {
  const FrameTruth* truth = used.truth.get();
  const Intrinsics& k = used.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  if (!truth || truth->robot.size() != pixels || truth->depth_m.size() != pixels || used.depth_m.size() != pixels ||
      !tool.isFinite())
    return 0;
  const Eigen::Vector3d foot = camera_to_base.inverse() * (tool.position + standoff_m * tool.rotation().col(2));
  if (!(foot.z() > 0.05)) return 0;
  const long cu = std::lround(k.fx * foot.x() / foot.z() + k.cx), cv = std::lround(k.fy * foot.y() / foot.z() + k.cy);
  const long r = std::clamp(std::lround(radius_m * k.fx / foot.z()), 1L, 60L);
  // The nearest true surface in the window: the arm's own depth lies well before it (the sponge is
  // 20 cm off the skin), while a depth edge's lateral noise only mixes true surfaces.
  float nearest = std::numeric_limits<float>::infinity();
  auto each = [&](auto&& visit) {
    for (long v = std::max(0L, cv - r); v <= std::min<long>(k.height - 1, cv + r); ++v)
      for (long u = std::max(0L, cu - r); u <= std::min<long>(k.width - 1, cu + r); ++u)
        if ((u - cu) * (u - cu) + (v - cv) * (v - cv) <= r * r)
          visit(static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u));
  };
  each([&](std::size_t i) {
    if (std::isfinite(truth->depth_m[i])) nearest = std::min(nearest, truth->depth_m[i]);
  });
  std::size_t n = 0;
  each([&](std::size_t i) {
    if (truth->robot[i] == 1 && used.depth_m[i] < nearest - kArmDepthMargin_m) ++n;
  });
  return n;
}

void AngleHistogram::add(double deg) {
  if (!std::isfinite(deg)) return;
  const auto bin = static_cast<std::size_t>(std::clamp(deg * 100.0, 0.0, static_cast<double>(kBins - 1)));
  ++bins_[bin];
  ++count_;
}

double AngleHistogram::medianDeg() const {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  const std::uint64_t half = (count_ + 1) / 2;
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (seen >= half) return (static_cast<double>(b) + 0.5) / 100.0;
  }
  return (kBins - 0.5) / 100.0;
}

}  // namespace bath
