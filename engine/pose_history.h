// Time-stamped executed poses of the arm, and the pose at a given stamp: interpolated between the
// two samples around it, never taken from a sample newer than the stamp alone. A fixed ring: no
// allocation after construction, so the engine cycle may push every cycle.
#pragma once

#include "engine/depth_frame.h"  // Clock
#include "engine/pose.h"

#include <cstddef>
#include <vector>

namespace bath {

enum class PoseLookup : int {
  Empty = 0,     // no pose recorded yet
  Interpolated,  // the stamp lies between two samples (or on one)
  Extrapolated,  // the stamp is newer than every sample: the newest pose, `lag_s` older than the stamp
  TooOld,        // the stamp is older than every sample kept: the oldest pose, `lag_s` newer than the stamp
};

struct PoseAtStamp {
  PoseLookup status = PoseLookup::Empty;
  Pose pose;
  double lag_s = 0.0;  // Extrapolated: stamp - newest sample; TooOld: oldest sample - stamp; otherwise 0
};

class PoseHistory {
 public:
  explicit PoseHistory(std::size_t capacity = 512);
  // Samples must come in stamp order; one older than the newest is ignored (returns false), as is
  // a non-finite pose.
  bool push(Clock::time_point stamp, const Pose& pose);
  PoseAtStamp at(Clock::time_point stamp) const;
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }

 private:
  struct Sample {
    Clock::time_point stamp;
    Pose pose;
  };
  const Sample& sample(std::size_t i) const;  // 0 = oldest
  std::vector<Sample> ring_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace bath
