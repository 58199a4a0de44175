#include "engine/frame_truth_probe.h"

#include <cmath>

namespace bath {

std::optional<SurfaceTruth> truthUnderTool(const DepthFrame& frame, const Pose& tool, double standoff_m,
                                           const Eigen::Isometry3d& camera_to_base) {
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
  if (truth->depth_m.size() == pixels && std::isfinite(truth->depth_m[idx]) && truth->depth_m[idx] > 0.0f)
    out.point = camera_to_base * k.backProject(static_cast<double>(u), static_cast<double>(v), truth->depth_m[idx]);
  return out;
}

}  // namespace bath
