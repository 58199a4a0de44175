// The pinhole projection of camera-frame points and its Jacobian, for the maps built in 3-D
// (engine/plane_map.h, engine/cylinder_map.h).
#pragma once

#include "engine/depth_frame.h"

#include <Eigen/Core>

namespace bath {

// The pixel of camera-frame point p (z > 0).
inline Eigen::Vector2d projectPoint(const Intrinsics& k, const Eigen::Vector3d& p) {
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

// The projection's Jacobian at p: pixels per metre of motion along each camera axis.
inline Eigen::Matrix<double, 2, 3> projectionJacobian(const Intrinsics& k, const Eigen::Vector3d& p) {
  Eigen::Matrix<double, 2, 3> j;
  const double z = p.z();
  j << k.fx / z, 0.0, -k.fx * p.x() / (z * z), 0.0, k.fy / z, -k.fy * p.y() / (z * z);
  return j;
}

}  // namespace bath
