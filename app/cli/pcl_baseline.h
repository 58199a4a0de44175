// The PCL way of doing the per-frame perception job, for `bathassist-cli bench` to compare against.
// This header stays free of PCL; pcl_baseline.cpp is the only translation unit that includes it.
#pragma once

#include "engine/canonical_path.h"
#include "engine/depth_frame.h"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace bath::cli {

// Every variant converts the depth image into an organized pcl::PointXYZ cloud and applies the
// paper's Cartesian filter with one pcl::CropBox kept organized (the fastest stock filter for a box:
// one pass, where three PassThrough filters would copy the cloud three times). All buffers are
// members, reused from frame to frame.
enum class PclVariant {
  // Per pose the points within a ball of the pipeline's window radius around the centre pixel's
  // point (searched in the pixel square the ball projects to), then pcl::computeMeanAndCovarianceMatrix
  // + pcl::eigen33: the pipeline's own window definition.
  BallWindows = 0,
  // pcl::IntegralImageNormalEstimation at the window centres, its rectangle as wide as the ball.
  IntegralImageCovariance,
  IntegralImageAverage3DGradient,
  // Per pose a fixed 11 x 11 pixel window (every finite point in it), then
  // computeMeanAndCovarianceMatrix + eigen33: the like-for-like pair with the pipeline's fixed window.
  FixedWindow11,
};

// The Cartesian filter: one pcl::CropBox on x, y and z, or one pcl::PassThrough on z alone, which a
// PCL user takes when nothing in the scene lies beside the box within its depth range. The bench
// counts the z-only result as the same job only when it keeps exactly the CropBox's points.
enum class PclFilter { CropBox = 0, PassThroughZ };

std::string pclVariantName(PclVariant variant, PclFilter filter = PclFilter::CropBox);

class PclBaseline {
 public:
  // `box_min`/`box_max`: the camera-frame Cartesian filter; `window_radius_m`: the same surface
  // window as the pipeline; `points`: poses along `path` (the pipeline's preview plus one).
  // `preview_row_step`: the window variants read every n-th row through the centre row in the
  // first points - 1 windows (the preview) and every row in the last (the current pose), the same
  // pixels as the pipeline with its preview_row_step; 1 = every row everywhere.
  PclBaseline(PclVariant variant, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max,
              double window_radius_m, int points, CanonicalPath path, PclFilter filter = PclFilter::CropBox,
              int preview_row_step = 1);
  ~PclBaseline();
  PclBaseline(const PclBaseline&) = delete;
  PclBaseline& operator=(const PclBaseline&) = delete;

  // Runs the whole job on one frame; returns the number of finite normals found.
  int run(const DepthFrame& frame);
  // Normal (towards the camera) of pose `i` of the last run; NaN when it had none.
  Eigen::Vector3d normal(int i) const;
  // Finite points the filter kept in the last run.
  int keptPoints() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bath::cli
