// The default SurfaceMapper: "nearest surface" depth-band segmentation, the bounding-box scaling
// canonical -> image of method.md, and a plain mean/covariance (PCA) of the valid pixels in a
// window for the pose. The perception engineer's fitter replaces it behind the same interface.
#pragma once

#include "engine/surface_mapper.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace bath {

struct WindowPcaMapperConfig {
  int window_half_px = 10;             // window is (2h+1)^2 pixels (about 6 cm at 1 m)
  double min_window_fraction = 0.4;    // of the window's pixels that must be valid
  double band_m = 0.12;                // region = pixels within this depth of the nearest surface
  double near_m = 0.3;                 // depths outside [near, far] are ignored
  double far_m = 4.5;
  int min_region_px = 400;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
};

class WindowPcaMapper final : public SurfaceMapper {
 public:
  explicit WindowPcaMapper(WindowPcaMapperConfig config = {});

  MapResult update(const DepthFramePtr& frame) override;
  MappedPose map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const override;
  double metresPerUnit() const override { return metres_per_unit_; }

  // Bounding box of the segmented region, pixels (inclusive), valid after a successful update().
  Eigen::Vector4i boundingBox() const { return {u_min_, v_min_, u_max_, v_max_}; }

 private:
  WindowPcaMapperConfig config_;
  DepthFramePtr frame_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::uint32_t> histogram_;
  MapStatus status_ = MapStatus::NoFrame;
  std::string reason_ = "no frame yet";
  int u_min_ = 0, v_min_ = 0, u_max_ = 0, v_max_ = 0;
  double metres_per_unit_ = 0.0;
};

}  // namespace bath
