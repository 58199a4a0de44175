// The bijection between canonical space [0,1]^2 and the image: anisotropic scaling of the unit
// square onto the region's bounding box (method.md), optionally rotated to the region's principal
// axis so a region tilted in the image gets a tight, tilted box.
#pragma once

#include "engine/segmentation.h"

#include <Eigen/Core>

namespace bath {

enum class MapRotation { None = 0, PrincipalAxis };

// Zero value = not fitted: a map that was never fitted must not send the arm anywhere.
enum class CanonicalMapStatus { Unfitted = 0, Valid, Degenerate };

class CanonicalMap {
 public:
  CanonicalMap() = default;
  // Axis-aligned map onto a pixel box: u = u_min + x (u_max - u_min), v = v_min + y (v_max - v_min).
  static CanonicalMap fromBox(const PixelBox& box);

  // Fits the map to a segmentation. With PrincipalAxis, the canonical x axis follows the principal
  // axis closest to the image's u axis (so a small tilt gives a map close to the unrotated one), and
  // the box is the tight oriented box of the mask; that costs one pass over the bounding box.
  void fit(const Segmentation& segmentation, MapRotation rotation);

  // Shrinks the mapped box towards its centre by `fraction` of its size on every side, so paths keep
  // away from the region's edge, where the depth jumps and no trustworthy pose exists.
  void inset(double fraction);

  CanonicalMapStatus status() const { return status_; }
  bool valid() const { return status_ == CanonicalMapStatus::Valid; }
  // Angle of the canonical x axis in the image, radians (0 without rotation).
  double angle_rad() const { return angle_rad_; }

  Eigen::Vector2d toImage(const Eigen::Vector2d& canonical) const { return origin_px_ + jacobian_ * canonical; }
  Eigen::Vector2d toCanonical(const Eigen::Vector2d& image_px) const { return inverse_ * (image_px - origin_px_); }
  // Image direction (pixels per canonical unit) of a canonical direction: the map is affine, so its
  // Jacobian is constant.
  Eigen::Vector2d directionToImage(const Eigen::Vector2d& canonical_direction) const {
    return jacobian_ * canonical_direction;
  }
  const Eigen::Matrix2d& jacobian() const { return jacobian_; }

 private:
  void setAffine(const Eigen::Vector2d& origin, const Eigen::Matrix2d& jacobian);

  CanonicalMapStatus status_ = CanonicalMapStatus::Unfitted;
  double angle_rad_ = 0.0;
  Eigen::Vector2d origin_px_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d jacobian_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d inverse_ = Eigen::Matrix2d::Identity();
};

}  // namespace bath
