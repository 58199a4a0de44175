// The seam between the engine and perception: segment the region in a frame, then map a canonical
// point and tangent to a 6-D tool pose. The default is WindowPcaMapper; the perception fitter
// plugs in here.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Core>

#include <string>

namespace bath {

struct Routine;

// Zero value = invalid: a pose is only trusted when a mapper says Ok.
enum class MapStatus : int {
  Invalid = 0,
  Ok,
  NoFrame,        // update() has not seen a usable frame yet
  RegionLost,     // segmentation found no (or too small a) region
  TooFewPixels,   // the window around the point has too few valid pixels
};

const char* mapStatusName(MapStatus status);

struct MapResult {
  MapStatus status = MapStatus::Invalid;
  std::string reason;  // one line for a person when status != Ok
  bool ok() const { return status == MapStatus::Ok; }
};

struct MappedPose {
  Pose pose;  // robot base frame, tool convention of engine/pose.h; meaningful only when ok
  MapStatus status = MapStatus::Invalid;
  std::string reason;
  bool ok() const { return status == MapStatus::Ok; }
};

class SurfaceMapper {
 public:
  virtual ~SurfaceMapper() = default;
  // Takes what the mapper needs from a routine being loaded (its region spec, its path); called on
  // the engine thread while the arm is held. false and a one-line *error refuse the load.
  virtual bool configure(const Routine& /*routine*/, std::string* /*error*/) { return true; }
  // Segments the region and prepares the canonical->task map for this frame.
  // The mapper may keep the frame (shared, immutable) for later map() calls.
  virtual MapResult update(const DepthFramePtr& frame) = 0;
  // Maps a canonical point and unit canonical tangent to a pose at the given stand-off (metres
  // along the surface normal, towards the camera).
  virtual MappedPose map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const = 0;
  // Approximate metres per canonical unit on the current region (mean of its two extents); 0 if unknown.
  virtual double metresPerUnit() const = 0;
};

}  // namespace bath
