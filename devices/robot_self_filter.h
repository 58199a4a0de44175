// The self-filter (engine/self_filter.h) for an arm described by a RobotModel: at each frame's
// capture time it poses the model from the executed tool pose (interpolated between the recorded
// poses around the stamp, engine/pose_history.h), draws it grown by a padding λ = a·z² + c into a
// small z-buffer (devices/robot_raster.h) and labels every pixel inside that silhouette that is not
// in front of it: *robot* when its depth is within the shadow band behind the padded surface (or
// it has no return), *shadow* when it lies further behind (a background point the model's padded
// outline covers: a mixed or edge pixel, never trusted as body). Such a pixel is hidden; it keeps
// the last depth it had before the arm came over it (the surface memory) for at most
// memory_max_age_s, after which it has no return. A window under a target is refused when too much
// of it is hidden for longer than that, or too much of it would come from memory.
#pragma once

#include "devices/robot_model.h"
#include "devices/robot_raster.h"
#include "engine/pose_history.h"
#include "engine/self_filter.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace bath {

struct RobotSelfFilterConfig {
  double padding_a_per_m = 0.01;  // λ = a·z² + c (MoveIt's mesh filter form)
  double padding_c_m = 0.02;
  double shadow_band_m = 0.04;
  // A frame newer than the newest robot pose by more than this is not filtered: a halt.
  double max_pose_lag_s = 0.1;
  // The surface memory: how long a hidden pixel keeps its last unhidden depth (breathing moves a
  // back about 5 mm a second).
  double memory_max_age_s = 1.0;
  // A window is refused when more than this fraction of it is hidden for longer than the memory
  // keeps, or more than max_remembered_fraction of it would come from memory. The latter is 1 (off)
  // by default: with the camera behind the tool, as in sim:back, the window under the tool is
  // hidden whole whenever the tool is over it, so any lower limit refuses every pose (docs/self-filter.md).
  double max_expired_fraction = 0.25;
  double max_remembered_fraction = 1.0;
  double window_radius_m = 0.03;  // the fitter's window (engine/surface_pose.h)
  // A hidden pixel with no young memory is filled in along its row from the surface either side of
  // the arm's band (marked DepthFrame::unobserved: it joins the region, never is part of it), when
  // the two sides are within this depth of each other and the gap is at most fill_max_px long;
  // else it has no return. So the arm's band does not cut the body in two for the segmentation.
  double fill_max_step_m = 0.08;
  int fill_max_px = 200;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  RobotMount mount;
};

// Labels of the filtered frame (RobotSelfFilter::labels()).
enum SelfFilterLabel : std::uint8_t { kLabelBody = 0, kLabelRobot = 1, kLabelShadow = 2 };

struct SelfFilterFrameStats {
  std::size_t robot_pixels = 0;
  std::size_t shadow_pixels = 0;
  std::size_t remembered_pixels = 0;  // hidden pixels given their remembered depth
  std::size_t filled_pixels = 0;      // hidden pixels filled in from either side (unobserved)
};

class RobotSelfFilter final : public SelfFilter {
 public:
  RobotSelfFilter(std::shared_ptr<const RobotModel> model, RobotSelfFilterConfig config = {});

  void recordPose(Clock::time_point stamp, const Pose& executed) override;
  SelfFilterResult filter(const DepthFramePtr& frame) override;
  HiddenWindow checkWindow(const Pose& target, double standoff_m) const override;

  const RobotSelfFilterConfig& config() const { return config_; }
  // Of the newest filtered frame: each pixel's label, and whether it holds a remembered depth.
  const std::vector<std::uint8_t>& labels() const { return labels_; }
  const std::vector<std::uint8_t>& remembered() const { return remembered_; }
  const SelfFilterFrameStats& lastStats() const { return stats_; }

 private:
  std::shared_ptr<DepthFrame> outputFrame();
  // Fills the hidden pixels without a young memory along each row of the arm's band (see
  // fill_max_step_m); returns the rows it marked unobserved.
  PixelRect fillAcrossBand(DepthFrame* f);

  std::shared_ptr<const RobotModel> model_;
  RobotSelfFilterConfig config_;
  PoseHistory poses_{512};
  std::unique_ptr<RobotRaster> raster_;
  Pose drawn_;  // the tool pose raster_ holds the arm drawn at
  bool have_drawn_ = false;
  Intrinsics intrinsics_;
  std::vector<std::uint8_t> labels_;
  std::vector<std::uint8_t> remembered_;
  std::vector<float> memory_m_;                // last unhidden depth of each hidden pixel
  std::vector<Clock::time_point> hidden_since_;  // when it was last seen unhidden
  PixelRect labelled_;                         // where labels_ may be non-zero
  std::vector<int> labelled_u0_, labelled_u1_;  // ... row by row
  std::vector<int> column_v0_, column_v1_;      // fillAcrossBand(): the rows a column must try
  DepthFramePtr previous_;                     // the previous raw frame
  std::shared_ptr<const DepthFrame> newest_;   // the newest filtered frame
  struct Pooled {
    std::shared_ptr<DepthFrame> frame;
    PixelRect unobserved;  // where its `unobserved` may be non-zero
  };
  std::vector<Pooled> pool_;
  SelfFilterFrameStats stats_;
};

}  // namespace bath
