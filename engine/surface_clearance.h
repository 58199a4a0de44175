// How far a point is from the surface a depth image sees: the least distance to the image's 3-D
// points on a coarse pixel grid. The engine checks the tool against the live depth with it during
// a transfer between steps (engine/step_transfer.h); `run` measures the same against the truth depth.
#pragma once

#include "engine/depth_frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <vector>

namespace bath {

class SurfaceClearance {
 public:
  // Every `stride`-th pixel in each direction with a depth in [near_m, far_m], in the base frame.
  // The grid spacing (stride pixels) bounds the error of distance(): at a 0.2 m distance and 4 mm
  // between points it is under 0.1 mm.
  void build(const std::vector<float>& depth_m, const Intrinsics& intrinsics, const Eigen::Isometry3d& camera_to_base,
             int stride = 4, double near_m = 0.05, double far_m = 4.0);
  void clear() { points_.clear(); }
  bool empty() const { return points_.empty(); }
  std::size_t size() const { return points_.size(); }
  // Least distance from `p` (base frame) to the points; +infinity when there are none.
  double distance(const Eigen::Vector3d& p) const;

 private:
  std::vector<Eigen::Vector3f> points_;
};

}  // namespace bath
