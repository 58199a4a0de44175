#include "engine/frame_truth_probe.h"

#include <algorithm>
#include <cmath>

namespace bath {

std::optional<SurfaceTruth> truthUnderTool(const DepthFrame& frame, const Pose& tool, double standoff_m,
                                           const Eigen::Isometry3d& camera_to_base, double patch_radius_m) {
  const FrameTruth* truth = frame.truth.get();
  const Intrinsics& k = frame.intrinsics;
  if (!truth || !k.plausible() || !tool.isFinite() || !std::isfinite(standoff_m)) return std::nullopt;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  if (truth->normals.size() != pixels) return std::nullopt;
  const Eigen::Vector3d foot_base = tool.position + standoff_m * (tool.orientation.normalized() * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d foot = camera_to_base.inverse() * foot_base;
  if (!(foot.z() > 1e-6)) return std::nullopt;
  const long u = std::lround(k.fx * foot.x() / foot.z() + k.cx);
  const long v = std::lround(k.fy * foot.y() / foot.z() + k.cy);
  if (u < 0 || v < 0 || u >= k.width || v >= k.height) return std::nullopt;
  const std::size_t idx = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u);
  const Eigen::Vector3d n = truth->normals[idx].cast<double>();
  if (!n.allFinite() || n.norm() < 0.5) return std::nullopt;
  SurfaceTruth out;
  out.normal = (camera_to_base.linear() * n).normalized();
  const bool have_depth = truth->depth_m.size() == pixels && std::isfinite(truth->depth_m[idx]) && truth->depth_m[idx] > 0.0f;
  if (have_depth)
    out.point = camera_to_base * k.backProject(static_cast<double>(u), static_cast<double>(v), truth->depth_m[idx]);
  if (patch_radius_m > 0.0 && have_depth) {
    // Pixels within the radius of the point in 3-D, so a surface behind (the far side of an edge)
    // does not count; each pixel weighted by the area it covers (z², over the facet's cos).
    const Eigen::Vector3d centre = k.backProject(static_cast<double>(u), static_cast<double>(v), truth->depth_m[idx]);
    const long r_px = std::min(64L, static_cast<long>(std::ceil(patch_radius_m * k.fx / centre.z())) + 1);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (long pv = std::max(0L, v - r_px); pv <= std::min<long>(k.height - 1, v + r_px); ++pv)
      for (long pu = std::max(0L, u - r_px); pu <= std::min<long>(k.width - 1, u + r_px); ++pu) {
        const std::size_t j = static_cast<std::size_t>(pv) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(pu);
        const float z = truth->depth_m[j];
        const Eigen::Vector3d nj = truth->normals[j].cast<double>();
        if (!(z > 0.0f) || !std::isfinite(z) || !nj.allFinite()) continue;
        const Eigen::Vector3d p = k.backProject(static_cast<double>(pu), static_cast<double>(pv), z);
        if ((p - centre).norm() > patch_radius_m) continue;
        const double facing = std::abs(nj.dot(p.normalized()));
        if (facing < 0.05) continue;  // seen edge-on: its area is ill-defined
        sum += nj * (static_cast<double>(z) * z / facing);
      }
    if (sum.norm() > 0.0) out.normal = (camera_to_base.linear() * sum).normalized();
  }
  return out;
}

}  // namespace bath
