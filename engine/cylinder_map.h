// The canonical map for a limb (MapShape::Cylinder): the square wrapped round the limb's axis.
//
// A limb is a cylinder, not a rectangle: the square squashed onto its bounding box crowds the path
// at the limb's sides, where the normal turns by 90° and a pixel window sees the surface edge-on.
// Here a cylinder (axis point a, unit direction d, radius r, half-length h, and a taper k: the radius
// is r + k t at t along the axis, a truncated cone, as limbs are) is fitted to the region's 3-D
// points each frame, and
//   canonical x -> angle phi = (2x - 1) * phi_max round the axis, 0 towards the camera,
//   canonical y -> position t = (2y - 1) * h along the axis,
//   P(x, y) = a + t d + (r + k t) (cos phi w + sin phi b),   pixel = project(P),
// where w is the direction from the axis to the camera (normal to d) and b = the third axis, signed so
// canonical x and y keep the image's handedness. d points to +v on a limb more upright than level in
// the image and to +u otherwise. The inverse is the viewing ray met with the cylinder (its near side),
// the Jacobian d pixel / d canonical = J_proj(P) (dP/dx, dP/dy) in closed form.
//
// The fit, once per frame over at most ~4000 of the region's points:
//   1. PCA of the points: the largest axis is the limb's direction (a limb is longer than it is wide);
//   2. the points projected on the plane normal to it: a deterministic RANSAC of 3-point circles
//      (fixed seed) finds the arc that explains the most points within `inlier_m`, so a hand, the
//      wall's edge or a strand of the torso does not drag it;
//   3. Gauss-Newton on the whole cone (axis position 2, direction 2, radius, taper) with Huber
//      weights over the points within max(inlier_m, 3 RMS), up to eight rounds;
//   4. the extent along the axis: the 2nd to 98th percentile of the inliers' t, a window's radius
//      inside each end.
// Refused (Degenerate with a reason): too few points, a radius outside [min_radius_m, max_radius_m]
// (a back or a wall fits a large one), an RMS residual above max_rms_m or fewer than
// min_inlier_fraction of the points on the cylinder (not cylinder-like), a limb seen end-on.
#pragma once

#include "engine/canonical_map.h"
#include "engine/depth_frame.h"
#include "engine/segmentation.h"
#include "engine/surface_pose.h"

#include <Eigen/Geometry>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace bath {

// Where a mapped pose's normal comes from. A 3 cm window on a 4.5 cm limb spans ±38° of arc, and
// its plane leans towards the camera (more pixels see the facing side): measured on sim:cylinder,
// its normal is off by up to 14° within 15° of the camera's direction and 24° at 45-60°, where the
// fitted cylinder's stays within 3° (docs/streaming.md). A window's normal along the axis (for
// the taper or a bend) measured worse too: its noise, 3.3-4.5° at worst.
//   Window: the window's plane, as the other maps (for comparison).
//   Cylinder: the fitted cylinder's (cone's) normal at the measured point; the position stays the
//     measured surface's (the pixel's ray met with the window's plane).
enum class CylinderNormal { Window = 0, Cylinder };

struct CylinderMapConfig {
  // Canonical x spans +-phi_max round the axis from the direction towards the camera. Beyond ~80°
  // the Kinect loses its returns (incidence past 70-84°) and the arm would wash at a grazing reach.
  double half_angle_deg = 75.0;
  double min_radius_m = 0.02;   // a finger, a tap: thinner
  double max_radius_m = 0.12;   // a thigh is thinner; a back (r ~ 0.15-0.3 m), a wall, a box: larger
  double inlier_m = 0.006;      // on the cylinder: noise of a Kinect at 1 m plus skin's relief
  double max_rms_m = 0.005;     // the inliers' RMS distance to the cylinder (both at 1 m: scaled by distance^2 beyond)
  double min_inlier_fraction = 0.6;
  int min_points = 150;
  int max_points = 4000;        // the fit's subsample of the region
  int ransac_hypotheses = 64;
  // A limb tapers: the radius may change linearly along the axis (a truncated cone), by at most
  // max_taper metres per metre (0.15: 8.5°; a forearm ~0.05). false: a strict cylinder.
  bool fit_taper = true;
  double max_taper = 0.15;
  // The normal at a mapped point (see poseNormal()).
  CylinderNormal normal = CylinderNormal::Cylinder;
};

class CylinderMap {
 public:
  // The map as numbers for FitterMapper's median: axis point (3), axis direction (3), r, h, taper.
  static constexpr int kParamCount = 9;
  using Params = Eigen::Matrix<double, kParamCount, 1>;

  explicit CylinderMap(CylinderMapConfig config = {});

  // Fits the limb in `region` of `frame`; `end_margin_m` keeps the map's ends that far inside the
  // region's (a window's radius). Degenerate with reason() when the region is not cylinder-like.
  void fit(const DepthFrame& frame, const Segmentation& region, double end_margin_m = 0.0);
  void reset() { status_ = CanonicalMapStatus::Unfitted; }
  // The map `params` describe, for the camera `intrinsics` (its status judged afresh).
  static CylinderMap fromParams(const Params& params, const Intrinsics& intrinsics, CylinderMapConfig config = {});
  Params params() const;

  CanonicalMapStatus status() const { return status_; }
  bool valid() const { return status_ == CanonicalMapStatus::Valid; }
  // Why the fit was refused (static text); empty when valid.
  const char* reason() const { return reason_; }

  // Canonical point -> angle round the axis (radians) and position along it (metres).
  double angleAt(double x) const { return (2.0 * x - 1.0) * phi_max_; }
  double alongAt(double y) const { return (2.0 * y - 1.0) * half_length_m_; }
  // Canonical point -> point on the cylinder (camera frame) -> pixel.
  Eigen::Vector3d toSurface(const Eigen::Vector2d& canonical) const;
  Eigen::Vector2d toImage(const Eigen::Vector2d& canonical) const;
  // Pixels per canonical unit of canonical direction `d` at `canonical` (the map's Jacobian).
  Eigen::Vector2d directionToImage(const Eigen::Vector2d& canonical, const Eigen::Vector2d& d) const;
  // Pixel -> canonical point where its ray first meets the cylinder; NaN when it misses it.
  Eigen::Vector2d toCanonical(const Eigen::Vector2d& pixel) const;
  // The cylinder's outward unit normal at canonical point / nearest to a camera-frame point.
  Eigen::Vector3d normalAt(const Eigen::Vector2d& canonical) const;
  Eigen::Vector3d normalNear(const Eigen::Vector3d& point_cam) const;
  // The normal to use at `point_cam` given the window's `window_normal` (both towards the camera):
  // see CylinderNormal.
  Eigen::Vector3d poseNormal(const Eigen::Vector3d& point_cam, const Eigen::Vector3d& window_normal) const;

  const Eigen::Vector3d& axisPoint() const { return axis_point_; }
  const Eigen::Vector3d& axisDirection() const { return axis_dir_; }
  const Eigen::Vector3d& towardsCamera() const { return w_; }
  double radius_m() const { return radius_m_; }
  double halfLength_m() const { return half_length_m_; }
  // dr/dt: the radius at t along the axis from axisPoint() is radius_m() + taper() t.
  double taper() const { return slope_; }
  double halfAngle_rad() const { return phi_max_; }
  double rms_m() const { return rms_m_; }
  int inliers() const { return inliers_; }
  const CylinderMapConfig& config() const { return config_; }

 private:
  // w, b and the direction's sign from the axis and the camera (at the origin).
  bool orient();
  void refuse(const char* why) {
    status_ = CanonicalMapStatus::Degenerate;
    reason_ = why;
  }

  CylinderMapConfig config_;
  Intrinsics k_;
  CanonicalMapStatus status_ = CanonicalMapStatus::Unfitted;
  const char* reason_ = "not fitted";
  Eigen::Vector3d axis_point_ = Eigen::Vector3d::Zero();  // the middle of the mapped stretch
  Eigen::Vector3d axis_dir_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d w_ = -Eigen::Vector3d::UnitZ();  // from the axis towards the camera, normal to d
  Eigen::Vector3d b_ = Eigen::Vector3d::UnitY();   // d x w or w x d: canonical x's sense
  double radius_m_ = 0.0;
  double half_length_m_ = 0.0;
  double slope_ = 0.0;
  double phi_max_ = 0.0;
  double rms_m_ = 0.0;
  int inliers_ = 0;
  // Scratch, kept between frames.
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> along_;
};

// Gives a valid pose the unit normal `normal` (towards the camera): the tangent re-projected onto
// the new plane, the tool frame and its stand-off rebuilt; the surface point stays where it was measured.
void setPoseNormal(SurfacePose* pose, const Eigen::Vector3d& normal, double standoff_m,
                   const Eigen::Isometry3d& camera_to_base);

}  // namespace bath
