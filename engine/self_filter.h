// The self-filter port: the arm in the camera's view. Before the mapper segments a frame and fits
// its windows, the pixels the robot model explains at the frame's capture time are removed, and
// under the arm a pixel keeps its last unhidden depth for a while (the surface memory); a window
// that would lean on too old or too much memory is refused with its reason. devices/ implements it
// (devices/robot_self_filter.h); the engine depends only on this header.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <string>

namespace bath {

struct SelfFilterResult {
  // The frame the mapper gets: robot and shadow pixels hold remembered depth or no return.
  DepthFramePtr frame;
  // false: no frame may be used (the robot pose at its stamp is unknown or stale); `reason` is
  // one line for a person and the engine halts with it.
  bool ok = false;
  std::string reason;
  // With ok false: the frame was taken before the first robot pose was recorded (before the engine
  // started), so it is dropped unused rather than a fault; a later frame is filtered as usual.
  bool skip = false;
};

// How the arm hides the window under a target.
struct HiddenWindow {
  bool ok = true;          // false: the window must not be fitted; `reason` says why
  std::string reason;
  double hidden_fraction = 0.0;      // of the window's pixels, hidden by the arm now
  double remembered_fraction = 0.0;  // hidden, with a remembered depth young enough
  double oldest_hidden_s = 0.0;      // the longest any of them has been hidden
};

class SelfFilter {
 public:
  virtual ~SelfFilter() = default;
  // The arm's executed pose (robot base frame) at engine time `stamp`; called every cycle.
  virtual void recordPose(Clock::time_point stamp, const Pose& executed) = 0;
  // Filters a new frame (engine thread, before the mapper's update()).
  virtual SelfFilterResult filter(const DepthFramePtr& frame) = 0;
  // The window under a target pose (base frame, the fitted surface `standoff_m` along the tool's z)
  // in the newest filtered frame.
  virtual HiddenWindow checkWindow(const Pose& target, double standoff_m) const = 0;
};

}  // namespace bath
