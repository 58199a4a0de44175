// What a simulated frame's ground truth says about the arm under a tool pose (FrameTruth::robot):
// how many pixels of the window a pose was fitted on show the arm itself yet were used (had depth
// in the frame the mapper fitted), and the tool-to-truth normal error, binned for a median without
// storing every pose. For `run`'s figures with and without the self-filter.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>

namespace bath {

// Pixels within radius_m (on the surface) of the point `standoff_m` along the tool's z axis that the
// truth labels as the arm and whose depth in `used` is the arm's (over 5 cm nearer than any true
// surface in the window); 0 when the frame carries no arm truth.
std::size_t robotPixelsUnderTool(const DepthFrame& used, const Pose& tool, double standoff_m,
                                 const Eigen::Isometry3d& camera_to_base, double radius_m);

// Angles in 0.01° bins up to 45° (larger ones in the last bin): a median without allocation.
class AngleHistogram {
 public:
  void add(double deg);
  std::uint64_t count() const { return count_; }
  double medianDeg() const;  // NaN when empty

 private:
  static constexpr std::size_t kBins = 4500;
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
};

}  // namespace bath
