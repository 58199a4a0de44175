// A 6-D pose and the tool frame convention shared by perception, safety and the arms.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace bath {

// Tool frame: z axis = -n (towards the surface), x axis = path tangent t, y = z × x.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Eigen::Matrix3d rotation() const { return orientation.toRotationMatrix(); }
  bool isFinite() const { return position.allFinite() && orientation.coeffs().allFinite(); }
};

// Builds the tool frame from a unit surface normal (towards the camera) and a tangent.
inline Eigen::Matrix3d toolFrame(const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent) {
  const Eigen::Vector3d z = -normal.normalized();
  Eigen::Vector3d x = tangent - tangent.dot(z) * z;
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

}  // namespace bath
