#include "engine/surface_clearance.h"

#include <algorithm>
#include <cmath>

namespace bath {

void SurfaceClearance::build(const std::vector<float>& depth_m, const Intrinsics& k,
                             const Eigen::Isometry3d& camera_to_base, int stride, double near_m, double far_m) {
  points_.clear();
  stride = std::max(1, stride);
  if (!k.plausible() || depth_m.size() != static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height)) return;
  points_.reserve(static_cast<std::size_t>((k.width / stride + 1) * (k.height / stride + 1)));
  for (int v = 0; v < k.height; v += stride)
    for (int u = 0; u < k.width; u += stride) {
      const float z = depth_m[static_cast<std::size_t>(v) * k.width + u];
      if (!(z >= near_m && z <= far_m)) continue;  // NaN fails
      points_.push_back((camera_to_base * k.backProject(u, v, z)).cast<float>());
    }
}

double SurfaceClearance::distance(const Eigen::Vector3d& p) const {
  if (points_.empty() || !p.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3f q = p.cast<float>();
  float best = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3f& s : points_) best = std::min(best, (s - q).squaredNorm());
  return std::sqrt(static_cast<double>(best));
}

}  // namespace bath
