// The method's SurfaceMapper: PathFitter (segmentation of the routine's region spec, the canonical
// map onto the region, the trimmed window PCA of engine/surface_pose.h) behind the engine's seam.
// The region spec and the path come from the routine at load (configure()); poses go out in the
// robot base frame at the stand-off the engine asks for, with a reason whenever none can be trusted.
#pragma once

#include "engine/path_fit.h"
#include "engine/surface_mapper.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace bath {

struct FitterMapperConfig {
  // Segmenter, canonical map and window settings. Its region is replaced by the routine's
  // region_spec on configure(); preview_points defaults to 0 because the engine maps its own preview.
  PathFitterConfig fitter = defaultFitterConfig();
  // Camera pose in the robot base frame (also used for "box:" region specs given in base coordinates).
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();

  static PathFitterConfig defaultFitterConfig() {
    PathFitterConfig c;
    c.region.kind = RegionKind::BackPreset;
    c.preview_points = 0;
    return c;
  }
};

class FitterMapper final : public SurfaceMapper {
 public:
  explicit FitterMapper(FitterMapperConfig config = {});

  bool configure(const Routine& routine, std::string* error) override;
  MapResult update(const DepthFramePtr& frame) override;
  MappedPose map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const override;
  double metresPerUnit() const override { return metres_per_unit_; }

  const PathFitter& fitter() const { return *fitter_; }

 private:
  void rebuild(const RegionSpec& region, const CanonicalPath& path);

  FitterMapperConfig config_;
  // poseAt() reuses the estimator's scratch buffers, so map() (const in the seam) needs it mutable;
  // the engine calls update() and map() from its one thread.
  mutable std::optional<PathFitter> fitter_;
  MapStatus status_ = MapStatus::NoFrame;
  std::string reason_ = "no frame yet";
  double metres_per_unit_ = 0.0;
};

}  // namespace bath
