// The bijection between canonical space [0,1]^2 and the image.
//
// Box (the paper's map, method.md): anisotropic scaling of the unit square onto the region's
// bounding box, optionally rotated to the region's principal axis so a region tilted in the image
// gets a tight, tilted box.
//
// Rows (the region's own shape): the same box, but each canonical row y spans only the region's
// extent on that row, kept a window's radius inside its edges (and the box a radius inside the
// region's top and bottom). A body is not a rectangle: on a bounding box the corners of the square
// lie beside the lower back or the neck, where no pose can be fitted and the arm would have to go
// round or skip; on Rows every canonical point lies on the region, so a path drawn to the square's
// edge washes to the body's edge. The profile is sampled at kProfileSamples rows and interpolated
// linearly between them, so the map stays continuous, one-to-one and cheap to invert:
//   image = origin + J * (lo(y) + x * (hi(y) - lo(y)), y)
// where J and origin are the (inset) box and lo, hi the row's extent as fractions of the box width.
#pragma once

#include "engine/segmentation.h"

#include <Eigen/Core>

#include <array>

namespace bath {

enum class MapRotation { None = 0, PrincipalAxis };
// Cylinder: the square wrapped round a limb's fitted axis (engine/cylinder_map.h, not this class).
enum class MapShape { Box = 0, Rows, Cylinder };

// Zero value = not fitted: a map that was never fitted must not send the arm anywhere.
enum class CanonicalMapStatus { Unfitted = 0, Valid, Degenerate };

class CanonicalMap {
 public:
  // Rows of the Rows profile (about one every 12 pixels on a back at 1.2 m).
  static constexpr int kProfileSamples = 17;
  // The whole map as numbers, for a filter over frames (FitterMapper's median): origin u, v, the box
  // Jacobian J00, J10, J01, J11, then lo of each profile row, then hi of each.
  static constexpr int kParamCount = 6 + 2 * kProfileSamples;
  using Params = Eigen::Matrix<double, kParamCount, 1>;

  CanonicalMap() = default;
  // Axis-aligned map onto a pixel box: u = u_min + x (u_max - u_min), v = v_min + y (v_max - v_min).
  static CanonicalMap fromBox(const PixelBox& box);
  // The map `params()` describes (its status judged afresh).
  static CanonicalMap fromParams(const Params& params);

  // Fits the map to a segmentation. With PrincipalAxis, the canonical x axis follows the principal
  // axis closest to the image's u axis (so a small tilt gives a map close to the unrotated one), and
  // the box is the tight oriented box of the mask; that costs one pass over the bounding box.
  // With MapShape::Rows, `margin_px` (a window's radius in pixels) keeps every mapped point that far
  // inside the region's edge on its row, and the box that far inside its top and bottom.
  void fit(const Segmentation& segmentation, MapRotation rotation, MapShape shape = MapShape::Box,
           double margin_px = 0.0);

  // Shrinks the mapped box towards its centre by `fraction` of its size on every side, so paths keep
  // away from the region's edge, where the depth jumps and no trustworthy pose exists.
  void inset(double fraction);

  CanonicalMapStatus status() const { return status_; }
  bool valid() const { return status_ == CanonicalMapStatus::Valid; }
  MapShape shape() const { return shape_; }
  // Angle of the canonical x axis in the image, radians (0 without rotation).
  double angle_rad() const { return angle_rad_; }

  Eigen::Vector2d toImage(const Eigen::Vector2d& canonical) const;
  // The inverse of toImage() (for y outside [0,1] the profile's end rows extend).
  Eigen::Vector2d toCanonical(const Eigen::Vector2d& image_px) const;
  // Image direction (pixels per canonical unit) of a canonical direction at canonical point `at`:
  // the Jacobian of toImage() there (constant on a Box map).
  Eigen::Vector2d directionToImage(const Eigen::Vector2d& at, const Eigen::Vector2d& canonical_direction) const;
  // The box's Jacobian (pixels per canonical unit along its sides).
  const Eigen::Matrix2d& jacobian() const { return jacobian_; }
  // Mean over the profile of a row's width as a fraction of the box's (1 for a Box map): how much of
  // the box's width a canonical unit in x spans on average.
  double meanRowWidth() const;
  Params params() const;

 private:
  void setAffine(const Eigen::Vector2d& origin, const Eigen::Matrix2d& jacobian);
  // The Rows profile: each sample row's extent along canonical x, from the mask.
  void fitRows(const Segmentation& segmentation, double margin_px);
  // Profile row extent at canonical y (linear between samples) and its slope d/dy.
  void rowAt(double y, double* lo, double* hi, double* dlo, double* dhi) const;

  CanonicalMapStatus status_ = CanonicalMapStatus::Unfitted;
  MapShape shape_ = MapShape::Box;
  double angle_rad_ = 0.0;
  Eigen::Vector2d origin_px_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d jacobian_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d inverse_ = Eigen::Matrix2d::Identity();
  std::array<double, kProfileSamples> lo_{};  // Rows: row extent as fractions of the box's width
  std::array<double, kProfileSamples> hi_{};
};

}  // namespace bath
