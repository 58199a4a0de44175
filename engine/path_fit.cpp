#include "engine/path_fit.h"

#include <algorithm>
#include <cmath>

namespace bath {

PathFitter::PathFitter(PathFitterConfig config, CanonicalPath path)
    : config_(std::move(config)),
      path_(std::move(path)),
      segmenter_(config_.region, config_.segmenter),
      cylinder_map_(config_.cylinder),
      estimator_(config_.pose) {
  const int n = std::max(config_.preview_points, 0);
  preview_.resize(static_cast<std::size_t>(n));
  preview_fractions_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) preview_fractions_[static_cast<std::size_t>(i)] = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
  for (double s : preview_fractions_) {
    preview_points_.push_back(path_.at(s));
    preview_tangents_.push_back(path_.tangentAt(s));
  }
}

SurfacePose PathFitter::poseAt(const Eigen::Vector2d& canonical, const Eigen::Vector2d& canonical_direction) {
  return fitAt(canonical, canonical_direction, 1);
}

SurfacePose PathFitter::fitAt(const Eigen::Vector2d& canonical, const Eigen::Vector2d& canonical_direction,
                              int row_step) {
  if (config_.shape == MapShape::Cylinder) {
    if (frame_ && segmenter_.result().valid() && !cylinder_map_.valid()) {
      SurfacePose pose;
      pose.status = PoseStatus::NoRegion;
      pose.reason = cylinder_map_.reason();
      return pose;
    }
    SurfacePose pose = poseAtPixel(cylinder_map_.toImage(canonical),
                                   cylinder_map_.directionToImage(canonical, canonical_direction), row_step);
    if (pose.valid())
      setPoseNormal(&pose, cylinder_map_.poseNormal(pose.point_cam, pose.normal_cam), config_.pose.standoff_m,
                    config_.pose.camera_to_base);
    return pose;
  }
  if (config_.face_plane_map) {
    if (frame_ && segmenter_.result().valid() && !plane_map_.valid()) {
      SurfacePose pose;
      pose.status = PoseStatus::NoRegion;
      pose.reason = "no flat face in the region for the plane map";
      return pose;
    }
    return poseAtPixel(plane_map_.toImage(canonical), plane_map_.directionToImage(canonical, canonical_direction),
                       row_step);
  }
  if (frame_ && segmenter_.result().valid() && !map_.valid()) {
    SurfacePose pose;
    pose.status = PoseStatus::NoRegion;
    pose.reason = "region too thin for the canonical map";
    return pose;
  }
  return poseAtPixel(map_.toImage(canonical), map_.directionToImage(canonical, canonical_direction), row_step);
}

SurfacePose PathFitter::poseAtPixel(const Eigen::Vector2d& pixel, const Eigen::Vector2d& image_direction,
                                    int row_step) {
  SurfacePose pose;
  if (!frame_) {
    pose.status = PoseStatus::NoRegion;
    pose.reason = "no depth frame yet";
    return pose;
  }
  const Segmentation& seg = segmenter_.result();
  if (!seg.valid()) {
    pose.status = PoseStatus::NoRegion;
    pose.reason = seg.reason;
    return pose;
  }
  pose = estimator_.estimate(*frame_, &fit_region_, pixel, image_direction, EdgePixels::AlreadyMasked, row_step);
  pose.pixel = pixel;
  return pose;
}

double windowRadiusPx(const DepthFrame& frame, const Segmentation& seg, const SurfacePoseEstimator& estimator) {
  // Every 8th pixel of the box each way: a few hundred depths, enough for a mean.
  double sum = 0.0;
  int n = 0;
  for (int v = seg.bbox.v_min; v <= seg.bbox.v_max; v += 8)
    for (int u = seg.bbox.u_min; u <= seg.bbox.u_max; u += 8) {
      const auto i = static_cast<std::size_t>(v) * seg.width + static_cast<std::size_t>(u);
      const float z = frame.depth_m[i];
      if (seg.mask[i] && z > 0.0f && std::isfinite(z)) {
        sum += z;
        ++n;
      }
    }
  if (n == 0) return 0.0;
  const double z = sum / n;
  return estimator.windowRadius(frame, z) * frame.intrinsics.fx / z;
}

SurfacePose PathFitter::poseAtFraction(double s) { return poseAt(path_.at(s), path_.tangentAt(s)); }

void PathFitter::update(DepthFramePtr frame, double current_fraction) {
  frame_ = std::move(frame);
  valid_preview_ = 0;
  if (!frame_) {
    map_ = CanonicalMap();
    plane_map_.reset();
    cylinder_map_.reset();
    for (auto& p : preview_) p = poseAt(Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX());
    current_ = poseAt(Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX());
    return;
  }
  const Segmentation& seg = segmenter_.run(*frame_);
  if (seg.valid()) {
    map_.fit(seg, config_.rotation, config_.shape,
             config_.shape == MapShape::Rows ? windowRadiusPx(*frame_, seg, estimator_) : 0.0);
    map_.inset(config_.edge_inset_fraction);
    if (config_.face_plane_map) {
      plane_map_.fit(*frame_, seg);
      plane_map_.inset(config_.edge_inset_fraction);
    }
    // The map's ends a window inside the limb's, as the Rows map keeps inside a region's edge.
    if (config_.shape == MapShape::Cylinder) cylinder_map_.fit(*frame_, seg, config_.pose.window_radius_m);
  } else {
    map_ = CanonicalMap();
    plane_map_.reset();
    cylinder_map_.reset();
  }
  // The edge test once per pixel here, instead of once per pixel per overlapping window.
  estimator_.maskEdges(*frame_, seg, &fit_region_);
  for (std::size_t i = 0; i < preview_.size(); ++i) {
    preview_[i] = fitAt(preview_points_[i], preview_tangents_[i], config_.preview_row_step);
    valid_preview_ += preview_[i].valid() ? 1 : 0;
  }
  current_ = poseAtFraction(current_fraction);
}

}  // namespace bath
