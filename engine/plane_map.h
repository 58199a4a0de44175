// The canonical map built in 3-D, for a flat face (the paper's box experiments): the face's plane
// is fitted to the region's points, its in-plane principal axes and extent give a rectangle on the
// face, and the canonical square is mapped onto that rectangle and projected through the camera's
// intrinsics. In the image that is a homography, so a face turned about an image axis (a trapezoid
// in the image) still gets paths that run along its own edges, which the image-affine CanonicalMap
// cannot give (its straight image lines leave the face's edges by up to atan(h·tan θ) at a tilt θ).
//
// The fit, once per frame over the region's pixels:
//   1. every region pixel with depth is back-projected;
//   2. a deterministic RANSAC (fixed seed) finds the dominant plane, so a side face of the box seen
//      beside the front one, the table under it or stray depth does not tilt it;
//   3. the plane is refitted by PCA of its inliers, each weighted by the area its pixel covers on the
//      plane (z²·cos α / |n·ray|), so the near half of a tilted face, which has more pixels, does not
//      pull the centre and the axes; inliers are re-selected at max(floor, 3 RMS) and refitted;
//   4. the in-plane eigenvectors are the face's axes: canonical x is the one nearest the image's u
//      axis (pointing to +u), canonical y the other (pointing to +v), as CanonicalMap turns;
//   5. the rectangle is centred on the weighted mean, its sides from the in-plane variances (a
//      uniform spread over a width W has the variance W²/12): the extreme points would lie a
//      centimetre outside the face on a sensor with lateral noise.
// Meant for flat faces only: on a curved back the flanks are not inliers and the map covers the
// middle of the back (PathFitterConfig::face_plane_map is off by default).
#pragma once

#include "engine/canonical_map.h"
#include "engine/depth_frame.h"
#include "engine/segmentation.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace bath {

struct PlaneMapConfig {
  // A point is on the face when it lies within max(inlier_floor_m, inlier_sigmas · RMS) of the
  // plane. The floor covers the sensor's noise and a cardboard face's relief (the real boxes: the
  // same 6 mm as their RANSAC truth in tests/unit/real_boxes_test.cpp).
  double inlier_floor_m = 0.006;
  double inlier_sigmas = 3.0;
  int ransac_hypotheses = 64;
  int refine_iterations = 3;
  // Fewer inliers than this, a rectangle narrower than 2 pixels, or a face seen more edge-on than
  // this cosine between its normal and the viewing ray: no map.
  int min_points = 200;
  double min_facing_cos = 0.1;
};

class PlaneMap {
 public:
  explicit PlaneMap(PlaneMapConfig config = {});

  // Fits the face in the region of `frame` (see the file comment). Degenerate when it cannot.
  void fit(const DepthFrame& frame, const Segmentation& region);
  // Back to unfitted (no map), keeping the scratch buffers.
  void reset() { status_ = CanonicalMapStatus::Unfitted; }
  // Shrinks the rectangle towards its centre by `fraction` of its size on every side (in 3-D).
  void inset(double fraction);

  CanonicalMapStatus status() const { return status_; }
  bool valid() const { return status_ == CanonicalMapStatus::Valid; }

  // Canonical point -> point on the face (camera frame, metres) -> pixel.
  Eigen::Vector3d toSurface(const Eigen::Vector2d& canonical) const {
    return corner_ + edge_x_ * canonical.x() + edge_y_ * canonical.y();
  }
  Eigen::Vector2d toImage(const Eigen::Vector2d& canonical) const;
  // The image direction (pixels per canonical unit) of canonical direction `d` at canonical point
  // `canonical`: the homography's Jacobian there (it varies over the image, unlike CanonicalMap's).
  Eigen::Vector2d directionToImage(const Eigen::Vector2d& canonical, const Eigen::Vector2d& d) const;
  // Pixel -> canonical point where its ray meets the face's plane; NaN when it does not.
  Eigen::Vector2d toCanonical(const Eigen::Vector2d& pixel) const;

  // The fitted face (camera frame): unit normal towards the camera, unit axes along canonical x and
  // y, the rectangle's centre and size (after inset()).
  const Eigen::Vector3d& normal() const { return normal_; }
  Eigen::Vector3d axisX() const { return edge_x_.normalized(); }
  Eigen::Vector3d axisY() const { return edge_y_.normalized(); }
  Eigen::Vector3d centre() const { return corner_ + 0.5 * (edge_x_ + edge_y_); }
  double width_m() const { return edge_x_.norm(); }
  double height_m() const { return edge_y_.norm(); }
  int inliers() const { return inliers_; }
  double rms_m() const { return rms_m_; }

 private:
  // Indices of the points within `threshold_m` of the plane (n, d: n·p = d) into inlier_.
  int selectInliers(const Eigen::Vector3d& n, double d, double threshold_m);
  // Area-weighted PCA of the inliers: plane, the in-plane eigenvectors (largest first) and their
  // variances (major, minor).
  bool weightedPca(const Eigen::Vector3d& normal_hint, Eigen::Vector3d* mean, Eigen::Vector3d* normal,
                   Eigen::Vector3d* major, Eigen::Vector3d* minor, double* rms_m,
                   Eigen::Vector2d* in_plane_variances) const;

  PlaneMapConfig config_;
  Intrinsics k_;
  CanonicalMapStatus status_ = CanonicalMapStatus::Unfitted;
  Eigen::Vector3d corner_ = Eigen::Vector3d::Zero();  // canonical (0, 0) on the face
  Eigen::Vector3d edge_x_ = Eigen::Vector3d::UnitX();  // canonical (1, 0) - (0, 0), metres
  Eigen::Vector3d edge_y_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal_ = -Eigen::Vector3d::UnitZ();
  int inliers_ = 0;
  double rms_m_ = 0.0;
  // Scratch, kept between frames: the region's points and the current inliers' indices.
  std::vector<Eigen::Vector3f> points_;
  std::vector<std::uint32_t> inlier_;
};

}  // namespace bath
