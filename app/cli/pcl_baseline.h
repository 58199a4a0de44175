// The PCL way of doing the per-frame perception job, for `bathassist-cli bench` to compare against.
// This header stays free of PCL; pcl_baseline.cpp is the only translation unit that includes it.
#pragma once

#include "engine/canonical_path.h"
#include "engine/depth_frame.h"

#include <Eigen/Core>

#include <memory>
#include <string>

namespace bath::cli {

enum class PclVariant {
  // Organized cloud, pcl::PassThrough on z, x, y (kept organized), then per window
  // pcl::computeMeanAndCovarianceMatrix + pcl::eigen33.
  CovarianceWindows = 0,
  // Organized cloud, pcl::PassThrough, then pcl::IntegralImageNormalEstimation at the window centres.
  IntegralImageCovariance,
  IntegralImageAverage3DGradient,
};

std::string pclVariantName(PclVariant variant);

class PclBaseline {
 public:
  // `box_min`/`box_max`: the camera-frame Cartesian filter; `window_radius_m`: the same surface
  // window as the pipeline; `points`: poses along `path` (the pipeline's preview plus one).
  PclBaseline(PclVariant variant, const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max,
              double window_radius_m, int points, CanonicalPath path);
  ~PclBaseline();
  PclBaseline(const PclBaseline&) = delete;
  PclBaseline& operator=(const PclBaseline&) = delete;

  // Runs the whole job on one frame; returns the number of finite normals found.
  int run(const DepthFrame& frame);
  // Normal (towards the camera) of pose `i` of the last run; NaN when it had none.
  Eigen::Vector3d normal(int i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bath::cli
