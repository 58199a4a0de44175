// The per-frame perception job: segment the region, fit the canonical map to it, and fit poses
// along the whole path (a preview for the GUI) and at the current target.
//
// How the streaming engine uses it, all on one thread:
//   PathFitter fitter(config, path);
//   on each new camera frame (<= 30 Hz):   fitter.update(frame, s_now);
//   on each control cycle (100 Hz):        SurfacePose p = fitter.poseAt(q, q_dot);
// where q is the commanded canonical point and q_dot its direction of travel. poseAt() reuses the
// newest frame given to update(); with no usable frame it returns an invalid pose with a reason.
// Buffers are reused: once warm (after the first frame of a given size) nothing allocates.
#pragma once

#include "engine/canonical_map.h"
#include "engine/canonical_path.h"
#include "engine/cylinder_map.h"
#include "engine/depth_frame.h"
#include "engine/plane_map.h"
#include "engine/segmentation.h"
#include "engine/surface_pose.h"

#include <Eigen/Core>

#include <vector>

namespace bath {

struct PathFitterConfig {
  RegionSpec region;
  SegmenterConfig segmenter;
  MapRotation rotation = MapRotation::None;
  // Box: the paper's map onto the bounding box. Rows: each canonical row spans the region's own extent
  // on it, a window's radius inside the edge (engine/canonical_map.h), so the whole square lies on
  // the body; the engine uses it. Cylinder: the square wrapped round a limb's fitted axis
  // (engine/cylinder_map.h), the normal from the cylinder where the window sees the limb edge-on.
  MapShape shape = MapShape::Box;
  CylinderMapConfig cylinder;
  SurfacePoseConfig pose;
  int preview_points = 256;  // poses evenly spaced in arc length along the whole path
  // The preview is drawn, not followed: its windows sample every n-th row, which halves their cost
  // at 2 for a normal about 1.4x noisier. The current pose and poseAt() always use every row.
  int preview_row_step = 2;
  // The canonical square maps onto the region's box shrunk by this fraction on every side, so the path
  // can stay on the body rather than on its edge. 0 = the paper's map onto the bounding box itself.
  double edge_inset_fraction = 0.0;
  // true: the canonical square maps onto the face's own plane in 3-D (engine/plane_map.h: a
  // homography in the image, for flat faces such as the paper's box) instead of the image map above.
  bool face_plane_map = false;
};

// A window's radius in pixels at the region's typical depth (a sample of its depths): the margin the
// Rows map keeps inside the region's edge. 0 without depth.
double windowRadiusPx(const DepthFrame& frame, const Segmentation& region, const SurfacePoseEstimator& estimator);

class PathFitter {
 public:
  PathFitter(PathFitterConfig config, CanonicalPath path);

  // Processes a new frame: segmentation, canonical map, the preview along the path and the pose at
  // arc-length fraction `current_fraction`. Keeps a reference to the frame for poseAt().
  void update(DepthFramePtr frame, double current_fraction = 0.0);

  // Pose at canonical point `canonical` with the path heading `canonical_direction` there (any
  // length; it sets the tangent), on the newest frame.
  SurfacePose poseAt(const Eigen::Vector2d& canonical, const Eigen::Vector2d& canonical_direction);
  // Pose at arc-length fraction s of the path.
  SurfacePose poseAtFraction(double s);
  // Pose at an image point, the path heading `image_direction` there (pixels, any length), on the
  // newest frame and its region: for a caller with a map of its own (FitterMapper's stabilised one).
  SurfacePose poseAtPixel(const Eigen::Vector2d& pixel, const Eigen::Vector2d& image_direction, int row_step = 1);

  const Segmentation& segmentation() const { return segmenter_.result(); }
  const CanonicalMap& map() const { return map_; }
  const PlaneMap& planeMap() const { return plane_map_; }
  const CylinderMap& cylinderMap() const { return cylinder_map_; }
  const std::vector<SurfacePose>& preview() const { return preview_; }
  // Arc-length fraction of each preview pose.
  const std::vector<double>& previewFractions() const { return preview_fractions_; }
  const SurfacePose& current() const { return current_; }
  const CanonicalPath& path() const { return path_; }
  const PathFitterConfig& config() const { return config_; }
  // Valid preview poses in the newest frame.
  int validPreviewCount() const { return valid_preview_; }

 private:
  SurfacePose fitAt(const Eigen::Vector2d& canonical, const Eigen::Vector2d& canonical_direction, int row_step);

  PathFitterConfig config_;
  CanonicalPath path_;
  Segmenter segmenter_;
  CanonicalMap map_;
  PlaneMap plane_map_;  // fitted only with config_.face_plane_map
  CylinderMap cylinder_map_;  // fitted only with MapShape::Cylinder
  SurfacePoseEstimator estimator_;
  DepthFramePtr frame_;
  Segmentation fit_region_;  // the region without its edge pixels: what the windows fit
  std::vector<SurfacePose> preview_;
  std::vector<double> preview_fractions_;
  // The path's point and tangent at each preview fraction: the path does not change, so once.
  std::vector<Eigen::Vector2d> preview_points_, preview_tangents_;
  SurfacePose current_;
  int valid_preview_ = 0;
};

}  // namespace bath
