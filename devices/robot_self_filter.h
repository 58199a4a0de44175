// The self-filter (engine/self_filter.h) for an arm described by a RobotModel: at each frame's
// capture time it poses the model from the executed tool pose (interpolated between the recorded
// poses around the stamp, engine/pose_history.h), draws it grown by a padding λ = a·z² + c into a
// small z-buffer (devices/robot_raster.h) and labels every pixel inside that silhouette that is not
// in front of it: *robot* when its depth is within the shadow band behind the padded surface (or
// it has no return), *shadow* when it lies further behind (a background point the model's padded
// outline covers: a mixed or edge pixel, never trusted as body). Such a pixel is hidden; it keeps
// the last depth it had before the arm came over it (the surface memory) for at most
// memory_max_age_s, after which it has no return, unless the visible ring of skin round the tool has
// kept still since it was stored (the ring rule below). A window under a target is refused when too
// much of it is hidden with no memory left, or too much of it would come from memory.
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
  // The ring rule: near the tool (within ring_radius_m of its axis, at the tool's depth) a hidden
  // pixel's memory stays valid past memory_max_age_s, up to ring_max_age_s, while the visible skin
  // round the hidden patch agrees with the depth it had when the memory was stored: every
  // ring_keyframe_period_s a coarse copy of the visible skin's depth is kept (depth edges left out);
  // how the ring moved since each copy is fitted as a plane (an offset and a tilt: breathing, a
  // slow sway), and the memory stored since the oldest copy from which the ring moved by at most
  // ring_max_motion_m, half its samples within ring_spread_m of that plane,
  // stays trusted, corrected by that plane. A person who moves under the tool moves the ring further,
  // and the memory then runs out at the usual age.
  bool ring_check = true;
  double ring_max_age_s = 5.0;
  double ring_radius_m = 0.15;
  double ring_max_motion_m = 0.020;
  double ring_spread_m = 0.005;
  double ring_keyframe_period_s = 0.2;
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
  // The ring rule: how long the skin round the tool has kept still (0 when it moved since the
  // newest keyframe or the rule is off), and of the remembered pixels those older than the age limit.
  double ring_still_s = 0.0;
  std::size_t ring_extended_pixels = 0;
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
  // The ring rule: keeps a coarse keyframe of `frame`'s visible depth when one is due and finds
  // since when the ring round the tool (ring_u_, ring_v_, ring_r_) has agreed with the newest one.
  void updateRing(const DepthFrame& frame);
  // How the ring's skin moved from keyframe a to b (a plane of depth differences in pixels from the
  // ring's centre), and whether it agrees (moved and strayed little enough to be corrected).
  struct RingMotion {
    double offset_m = 0.0, du_m = 0.0, dv_m = 0.0;  // depth change: offset + du * (u - cu) + dv * (v - cv)
    double moved_m = 0.0;                           // the largest change in the ring, or the stray
  };
  bool ringAgrees(const std::vector<float>& a, const std::vector<float>& b, RingMotion* motion) const;

  std::shared_ptr<const RobotModel> model_;
  RobotSelfFilterConfig config_;
  PoseHistory poses_{512};
  Clock::time_point first_pose_ = Clock::time_point::max();  // the stamp of the first pose recorded
  // The padded model is drawn at half the camera's resolution (a quarter of the pixels and half the
  // rows to walk), each shape grown by one camera pixel more to make up for it; a camera pixel
  // (u, v) reads the model at (u / 2, v / 2). span_u0_/span_u1_/span_rect_: its rows in camera pixels.
  std::unique_ptr<RobotRaster> raster_;
  std::vector<int> span_u0_, span_u1_;
  PixelRect span_rect_;
  float modelAt(int u, int v) const {
    return raster_->depth_m()[static_cast<std::size_t>(v >> 1) * static_cast<std::size_t>(raster_->intrinsics().width) +
                              static_cast<std::size_t>(u >> 1)];
  }
  void spansFromRaster();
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
  struct Keyframe {
    Clock::time_point stamp;
    std::vector<float> depth;  // every kRingStep-th pixel of every kRingStep-th row; NaN: hidden or no return
  };
  std::vector<Keyframe> keys_;  // oldest first, at most ring_max_age_s of them
  Clock::time_point ring_trusted_since_{Clock::time_point::max()};  // memory stored since then may be kept
  double ring_moved_m_ = 0.0;    // how far the ring moved when it last disagreed
  mutable std::vector<float> ring_diffs_;  // ringAgrees()'s scratch
  mutable std::vector<Eigen::Vector3f> ring_samples_;
  struct RingLink {
    Clock::time_point stamp;
    RingMotion motion;  // how the ring moved from this keyframe to the newest
  };
  std::vector<RingLink> ring_chain_;  // the keyframes the newest agrees with, oldest first
  Clock::time_point chain_cached_at_;
  RingMotion chain_cached_;
  double ring_cu_ = 0.0, ring_cv_ = 0.0, ring_r_px_ = 0.0;  // the ring's disk round the tool (pixels)
};

}  // namespace bath
