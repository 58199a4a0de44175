// The seam between the engine and perception: segment the region in a frame, then map a canonical
// point and tangent to a 6-D tool pose. The default is WindowPcaMapper; the perception fitter
// plugs in here.
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Core>

#include <optional>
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
  // The mapper may keep the frame (shared, immutable) for later map() calls. A mapper may leave
  // work the current pose does not need (e.g. a full re-segmentation) to finishFrame().
  virtual MapResult update(const DepthFramePtr& frame) = 0;
  // The rest of the newest frame's work; the engine calls it after the cycle's command went to
  // the arm. Returns the map status after it, or nullopt when update() already did everything.
  virtual std::optional<MapResult> finishFrame() { return std::nullopt; }
  // Maps a canonical point and unit canonical tangent to a pose at the given stand-off (metres
  // along the surface normal, towards the camera).
  virtual MappedPose map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const = 0;
  // Approximate metres per canonical unit on the current region (mean of its two extents); 0 if unknown.
  virtual double metresPerUnit() const = 0;
  // How far the TOOL travels, `standoff_m` off the skin, per canonical unit along x and along y. On a
  // flat region that is metresPerUnit() both ways; round a limb the tool swings (r + stand-off) / r
  // times farther than the skin under it (the cylinder map overrides this).
  virtual Eigen::Vector2d toolMetresPerUnit(double standoff_m) const {
    (void)standoff_m;
    return Eigen::Vector2d::Constant(metresPerUnit());
  }
};

}  // namespace bath
