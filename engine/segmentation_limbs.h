// The limb presets (preset:left-upper-arm, ..., preset:right-lower-leg): a limb found in the depth
// image alone, with no label or model of the person. Used by Segmenter (engine/segmentation.h);
// the method, stage by stage, is at the top of segmentation_limbs.cpp.
#pragma once

#include "engine/body_part.h"
#include "engine/depth_frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <vector>

namespace bath {

struct LimbConfig {
  // Parts of the body thinner than twice this (metres) are limbs, thicker ones trunk: an adult's
  // upper arm is 9-12 cm across, a forearm 6-9, a lower leg 10-12; a torso seen from behind 30-45.
  double core_radius_m = 0.07;
  // What the trunk's thick core can measure (metres, its outline grown back by core_radius_m): a
  // wall, a floor or a bath seen whole is larger, a head or a hand smaller.
  double torso_min_width_m = 0.20, torso_max_width_m = 0.90;
  double torso_min_height_m = 0.20, torso_max_height_m = 1.40;
  // A limb leaves the trunk's side at most this far below the trunk's top (metres): an arm; lower
  // down it is a leg.
  double arm_max_drop_m = 0.40;
  // A limb shorter than this (metres along its centre line) is a fold or a bit of outline.
  double min_length_m = 0.12;
  // An elbow or a knee is where the centre line bends by at least this; a straighter limb is split
  // by its length (the shares below).
  double min_bend_deg = 15.0;
  // Of a straight arm seen from the trunk's side to the fingertips, the upper arm (anthropometric
  // tables: upper arm 0.186, forearm 0.146, hand 0.108 of the height; the trunk hides ~3 cm).
  double straight_upper_arm_share = 0.40;
  // Beyond the elbow: the forearm's share, the hand the rest (0.146 / (0.146 + 0.108)).
  double forearm_share = 0.575;
  // Beyond the knee: the lower leg's share, the foot the rest as the camera sees it.
  double lower_leg_share = 0.85;
  // The bath's camera stands behind the person, so the person's left is the image's left. True for
  // a camera in front of them (the image's right).
  bool seen_from_front = false;
};

// A pixel rectangle the carer drew (inclusive corners); `given` false = search the whole image.
struct LimbSearchBox {
  bool given = false;
  int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
};

// What the last find() saw, for tests and the documentation's figures.
struct LimbDiagnostics {
  int torso_pixels = 0;    // the trunk grown back from its core
  int candidates = 0;      // thin parts leaving the trunk
  double length_m = 0.0;   // of the chosen limb, along its centre line
  double bend_deg = 0.0;   // at its elbow or knee
  bool split_by_bend = false;
  int chosen_pixels = 0;     // of the thin part taken for the limb
  double split_px = 0.0;     // the elbow or knee cut after smoothing, geodesic pixels from the trunk
  double end_px = 0.0;       // the limb's tip, the same way
  Eigen::Vector3d elbow = Eigen::Vector3d::Zero();  // the elbow (knee) cut's point, camera frame
  Eigen::Vector3d elbow_normal = Eigen::Vector3d::Zero();  // its plane's normal, pointing away from the trunk
};

class LimbFinder {
 public:
  // Finds `part` in the frame and writes it into `mask` (one byte per pixel, already zero). Returns
  // nullptr when found, else why not (static text, one line). The depth arguments are those of
  // the segmenter: usable depth range and the depth step that still joins neighbours.
  const char* find(const DepthFrame& frame, BodyPart part, const LimbSearchBox& box, const LimbConfig& config,
                   double near_m, double far_m, double connect_step_per_m, int min_pixels, std::uint8_t* mask);
  // Forgets the previous frame (a new region or image size).
  void reset() {
    previous_split_px_ = previous_end_px_ = -1.0;
    previous_elbow_.reset();
    previous_knee_.reset();
    previous_shoulder_lo_.reset();
    previous_shoulder_hi_.reset();
  }
  const LimbDiagnostics& diagnostics() const { return diagnostics_; }
  // Per pixel of the last frame: 1 = the trunk (grown back from its core), 0 otherwise.
  const std::vector<std::uint8_t>& torso() const { return torso_; }

 private:
  struct Part {  // a connected set of pixels: a depth surface, a core or a thin part
    int size = 0;
    double depth_sum = 0.0;
    int u_min = 0, u_max = -1, v_min = 0, v_max = -1;
    int in_box = 0;
    int touching = 0;           // thin parts: pixels next to the trunk
    double touch_u = 0.0, touch_v = 0.0;
    int surface = 0;            // cores and thin parts: the depth surface they belong to
  };
  void labelSurfaces(const DepthFrame& frame, double near_m, double far_m, double step_per_m);
  void distanceToOutline(int w, int h);
  int chooseTrunk(const DepthFrame& frame, const LimbSearchBox& box, const LimbConfig& config, int min_pixels);
  void growTrunk(const DepthFrame& frame, int trunk, const LimbConfig& config);
  void labelThinParts(const DepthFrame& frame, const LimbSearchBox& box, int surface);
  // Whether pixel i = (u, v) of a w x h image has a 4-neighbour on the trunk.
  bool touchesTrunk(int i, int u, int v, int w, int h) const {
    return (u > 0 && torso_[static_cast<std::size_t>(i - 1)]) || (u + 1 < w && torso_[static_cast<std::size_t>(i + 1)]) ||
           (v > 0 && torso_[static_cast<std::size_t>(i - w)]) || (v + 1 < h && torso_[static_cast<std::size_t>(i + w)]);
  }
  // Geodesic distance (pixels) from where thin part `c` touches the trunk, and its centre line.
  void walkLimb(const DepthFrame& frame, int c, double bin_px);
  // The line where the upper arm (thin part c) leaves the trunk, from the armpit to the shoulder's
  // top, its ends held over frames, and its normal towards the arm; false when not found.
  bool shoulderChord(const DepthFrame& frame, int c, const Eigen::Vector3d& start, const Eigen::Vector3d& axis,
                     double thickness_px, Eigen::Vector2d* lo_end, Eigen::Vector2d* hi_end, Eigen::Vector2d* towards_arm);

  LimbDiagnostics diagnostics_;
  int trunk_ = 0;              // the chosen core
  std::vector<int> surface_;   // depth surface of each pixel (0 = none)
  std::vector<Part> surfaces_;
  std::vector<int> dist_;      // chamfer distance (3 per pixel step) to the surface's outline / to a core
  std::vector<int> outline_dist_;  // the first of those, kept
  std::vector<int> core_;      // core of each pixel (0 = none); after growTrunk, the nearest core
  std::vector<Part> cores_;
  std::vector<int> core_root_;  // cores joined into one trunk (union-find)
  std::vector<std::uint8_t> torso_;
  std::vector<int> thin_;      // thin part of each pixel (0 = none)
  std::vector<Part> thins_;
  std::vector<int> geodesic_;  // pixels from the trunk along the chosen limb (-1 = not reached)
  std::vector<int> queue_;
  std::vector<Eigen::Vector3d> line_sum_;  // centre line: per distance bin, the sum of its 3-D points
  std::vector<int> line_count_;
  int split_u_ = -1, split_below_v_ = 0;  // leg presets: thin parts do not cross this column below this row
  double previous_split_px_ = -1.0;  // the elbow or knee of the last frame (geodesic pixels)
  double previous_end_px_ = -1.0;    // the limb's tip of the last frame
  std::optional<Eigen::Vector3d> previous_elbow_;  // the elbow or knee cut's point (camera frame)
  std::optional<Eigen::Vector3d> previous_knee_;   // a lower leg's knee cut, seen from in front
  std::optional<Eigen::Vector2d> previous_shoulder_lo_, previous_shoulder_hi_;  // the shoulder's line (image pixels)
};

}  // namespace bath
