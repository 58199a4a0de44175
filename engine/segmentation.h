// Segmentation of the body region in a depth image: which pixels are "valid" for the method.
// Four ways in: a Cartesian box (the paper's choice), an external mask (the hook for a learned
// body-part segmenter), the nearest connected surface inside a rectangle (what the carer's GUI draws),
// the `back` preset (a torso seen from behind) and the limb presets (an upper arm, a forearm or a lower
// leg found by itself, engine/segmentation_limbs.h). Buffers are reused: once warm, run() does not
// allocate unless the image size changes.
#pragma once

#include "engine/body_part.h"
#include "engine/depth_frame.h"
#include "engine/segmentation_limbs.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bath {

enum class RegionKind { None = 0, Box, Mask, Rect, BackPreset, LimbPreset };

// The coordinates a box region is given in.
enum class BoxFrame { Camera = 0, Base };

// What the user asked for. Parse it from the CLI/GUI spelling with parseRegionSpec().
struct RegionSpec {
  RegionKind kind = RegionKind::None;
  // Box: axis-aligned bounds in metres, in `box_frame` coordinates.
  Eigen::Vector3d box_min = Eigen::Vector3d::Constant(-1.0);
  Eigen::Vector3d box_max = Eigen::Vector3d::Constant(1.0);
  BoxFrame box_frame = BoxFrame::Camera;
  // Mask: one byte per pixel, row-major, non-zero = region; must match the image size.
  std::vector<std::uint8_t> mask;
  int mask_width = 0;
  int mask_height = 0;
  // Rect: inclusive pixel corners of the seed rectangle. LimbPreset: the carer's box the limb is
  // looked for in, when limb_box is set.
  int rect_u0 = 0, rect_v0 = 0, rect_u1 = 0, rect_v1 = 0;
  // LimbPreset: which limb (LeftUpperArm, RightUpperArm, LeftForearm, RightForearm, LeftLowerLeg,
  // RightLowerLeg), and whether the rect above narrows the search.
  BodyPart limb = BodyPart::None;
  bool limb_box = false;
};

// Parses "box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX", "rect:U0,V0,U1,V1", "preset:back", and the limb
// presets "preset:left-upper-arm" (right-upper-arm, left-forearm, right-forearm, left-lower-leg,
// right-lower-leg), optionally in a box: "preset:left-upper-arm@U0,V0,U1,V1".
// "mask:FILE" needs an image reader, so the CLI loads the file and fills `mask` itself; here it is
// rejected with a message saying so. nullopt and *error set (one line) on bad input.
std::optional<RegionSpec> parseRegionSpec(const std::string& text, std::string* error);

// Zero value = nothing found, so a default-constructed result is never mistaken for a region.
// NotABack: the back preset found a surface, but not one shaped like a back (the reason says how).
// NotALimb: a limb preset found no such limb (the reason says why: no trunk, the arm against the
// body, the box holding none of it, ...).
enum class RegionStatus { Empty = 0, Valid, TooSmall, BadInput, NotABack, NotALimb };

// Inclusive pixel bounds of the region.
struct PixelBox {
  int u_min = 0, u_max = -1, v_min = 0, v_max = -1;
  bool empty() const { return u_max < u_min || v_max < v_min; }
  int width() const { return u_max - u_min + 1; }
  int height() const { return v_max - v_min + 1; }
};

struct Segmentation {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> mask;  // 1 = valid pixel of the region, 0 otherwise
  PixelBox bbox;
  int pixel_count = 0;
  // Image moments of the mask (pixels), for the principal axis of the region.
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance_px2 = Eigen::Matrix2d::Zero();
  RegionStatus status = RegionStatus::Empty;
  const char* reason = "not segmented yet";  // static text, so a frame never allocates for it

  bool valid() const { return status == RegionStatus::Valid; }
  bool inside(int u, int v) const { return mask[static_cast<std::size_t>(v) * width + u] != 0; }
};

struct SegmenterConfig {
  // Camera pose in the robot base frame, for BoxFrame::Base boxes.
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  // Fewer valid pixels than this is "implausible": too small to wash or a stray blob.
  int min_pixels = 200;
  // Neighbouring pixels belong to the same surface when their depths differ by less than this
  // fraction of the depth (a 2 cm step at 1 m): steeper than any body surface seen by the sensor.
  double connect_step_per_m = 0.02;
  // Depth range the rect and back segmenters consider at all (metres).
  double near_m = 0.25;
  double far_m = 3.0;
  // Back preset: rows narrower than this fraction of the torso's median width are head, neck or
  // below the hips, and are dropped; two such rows in a row split the body into bands (torso above,
  // a seat below the hips), of which the torso is kept.
  double torso_min_width_fraction = 0.6;
  // Back preset: only surface facing the camera belongs to the back, tilted at most this much from
  // the viewing ray (measured over +-2 pixels). The seat seen from above, the underside of the
  // buttocks and the flanks turning away are steeper, so they part the torso from the stool and the
  // arms; the robot could not wash along them from the camera's side anyway.
  double back_max_tilt_deg = 70.0;
  // Back preset: what a back can measure across (its median row, metres) and from top to bottom.
  // A wall, a table with boxes or a bath seen whole is wider; a hand or a tap is narrower.
  double back_min_width_m = 0.18;
  double back_max_width_m = 0.80;
  double back_min_height_m = 0.15;
  double back_max_height_m = 1.10;
  // Back preset: a torso is rounded: across a row, the surface at 10-20 % in from each side lies
  // farther from the camera than in the middle by at least this fraction of the width (median over
  // the rows). Flat faces of walls, boxes and seats do not, whatever their tilt (the simulated back
  // 0.015, five_people 0.045, the boxes room 0.0025). 0.006 separates them; the default 0 leaves
  // the test out, because the paper's box experiments (sim:box-*) stand a box in for the back under
  // the default region spec.
  double back_min_roundness = 0.0;
  // The camera-frame box filter runs eight pixels at a time with AVX2 when the CPU has it (the same
  // mask); false forces the portable four-lane loop.
  bool use_avx2 = true;
  // Limb presets (engine/segmentation_limbs.h).
  LimbConfig limbs;
};

class Segmenter {
 public:
  explicit Segmenter(RegionSpec spec = {}, SegmenterConfig config = {});

  void setSpec(RegionSpec spec) {
    spec_ = std::move(spec);
    previous_back_count_ = 0;
    limb_finder_.reset();
  }
  // The limb presets' finder: its trunk and figures of the last frame.
  const LimbFinder& limbFinder() const { return limb_finder_; }
  const RegionSpec& spec() const { return spec_; }
  const SegmenterConfig& config() const { return config_; }

  // Segments one frame; the result stays valid until the next call.
  const Segmentation& run(const DepthFrame& frame);
  const Segmentation& result() const { return out_; }

 private:
  void resize(int width, int height);
  void runBox(const DepthFrame& frame);
  void runMask(const DepthFrame& frame);
  void runRect(const DepthFrame& frame);
  void runBack(const DepthFrame& frame);
  // Flood fill from `seed` over depth-continuous pixels inside [u0,u1]x[v0,v1] that are not yet
  // labelled (and, with `allowed`, non-zero there); writes `label` into labels_ and returns the
  // number of pixels reached.
  int floodFill(const DepthFrame& frame, int seed, int label, int u0, int v0, int u1, int v1,
                const std::uint8_t* allowed = nullptr);
  // Back preset stages (segmentation_back.cpp).
  void markFacing(const DepthFrame& frame);
  int chooseBackComponent(const DepthFrame& frame);
  void keepTorsoRows(const DepthFrame& frame, int chosen);
  // Narrows the rows above the armpits to the torso's sides below them (row_first_/row_last_).
  void cutArmsAtShoulders(int top, int bottom);
  // Holds single rows where an arm touches the torso to the sides of the rows round them.
  void cutArmSpikes(int top, int bottom);
  const char* judgeBack(const DepthFrame& frame);
  // After finish(): what the next frame's back preset starts from (nothing unless this was a back).
  void rememberBack();
  static bool usableDepth(float z, double near_m, double far_m) { return z >= near_m && z <= far_m; }  // NaN fails
  // Takes the pixels the frame did not see (DepthFrame::unobserved: the arm's band, filled in so the
  // region holds together across it) out of the mask: they join a region but are never part of it.
  void dropUnobserved(const DepthFrame& frame);
  // Fills bbox, count and moments from the mask (one pass), then judges plausibility.
  void finish();

  RegionSpec spec_;
  SegmenterConfig config_;
  Segmentation out_;
  std::vector<float> ray_u_;  // (u - cx) / fx per column
  std::vector<float> ray_v_;  // (v - cy) / fy per row
  std::vector<int> labels_;
  std::vector<int> queue_;
  std::vector<int> component_sizes_;
  std::vector<double> component_depth_m_;  // mean depth per component
  std::vector<int> widths_;
  std::vector<int> row_first_, row_last_;
  std::vector<int> spike_first_, spike_last_;  // back preset: the band's sides before cutArmSpikes
  std::vector<std::uint8_t> facing_;  // back preset: 1 = usable depth facing the camera
  std::vector<double> row_depth_m_;   // back preset: mean depth of each row's kept run
  std::vector<int> component_overlap_;
  std::vector<double> scratch_, roundness_;
  int band_top_ = -1, band_bottom_ = -1;  // rows of the torso band in this frame
  // Back preset, from the previous frame (its mask is still in out_ until the next one is cleared):
  // the region the person was in, so the same body keeps being chosen while they move and noise
  // cannot swap it for another surface. Zero count = start afresh.
  int previous_back_count_ = 0;
  int previous_top_ = -1, previous_bottom_ = -1;
  // Row of the armpits (where the upper arms join the torso's run) in this frame and the last; -1 = none.
  int armpit_row_ = -1, previous_armpit_row_ = -1;
  const char* back_reason_ = nullptr;  // set by runBack when the body found is not a back
  LimbFinder limb_finder_;
  const char* limb_reason_ = nullptr;  // set by the limb presets when the limb is not found
};

}  // namespace bath
