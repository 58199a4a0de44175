// The method's SurfaceMapper: PathFitter (segmentation of the routine's region spec, the canonical
// map onto the region, the trimmed window PCA of engine/surface_pose.h) behind the engine's seam.
// The region spec and the path come from the routine at load (configure()); poses go out in the
// robot base frame at the stand-off the engine asks for, with a reason whenever none can be trusted.
//
// Latency: segmenting the whole image is most of a frame's cost, so with defer_segmentation (the
// streaming engine) a new frame is handled in two steps. update() keeps the newest segmentation (one frame old) and canonical map, masks the depth
// edges of the new frame inside it, and map() fits the window on the new depth; finishFrame(),
// which the engine calls after the pose went to the arm, segments the new frame and moves the map.
// A window whose depth is far from the last segmented region is refused ("region moved"), and a
// first frame, a size change or a lost region is segmented at once in update().
#pragma once

#include "engine/path_fit.h"
#include "engine/surface_mapper.h"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace bath {

struct FitterMapperConfig {
  // Segmenter, canonical map and window settings. Its region is replaced by the routine's
  // region_spec on configure(); preview_points defaults to 0 because the engine maps its own preview.
  PathFitterConfig fitter = defaultFitterConfig();
  // Camera pose in the robot base frame (also used for "box:" region specs given in base coordinates).
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  // The canonical map follows the region through a median of this many frames (a segmentation that
  // flickers for a frame or two, e.g. the hips of a back, does not move it) ...
  int map_median_frames = 7;
  // ... and moves by at most this many pixels per frame (origin, each extent, each row's ends), so the target
  // under a fixed canonical point never jumps by more than the safety filter's step rule allows.
  // The cylinder map's axis, radius and length move by the metres this is at the limb's depth.
  double map_max_step_px = 2.0;
  // A limb's fit refused in a frame keeps the stabilised cylinder for up to this many frames in a row
  // (0.17 s at 30 frames/s) before the region counts as lost.
  int cylinder_hold_frames = 5;
  // The map for a routine whose region is a limb (Routine::region "arm" or "leg"): wrapped round
  // the limb's axis (engine/cylinder_map.h). Other regions keep fitter.shape.
  MapShape limb_shape = MapShape::Cylinder;
  // true: update() leaves the segmentation of a new frame to finishFrame() (see the top of this
  // file); the streaming engine sets it. false: update() does everything, as a one-shot user wants.
  bool defer_segmentation = false;

  static PathFitterConfig defaultFitterConfig() {
    PathFitterConfig c;
    c.region.kind = RegionKind::BackPreset;
    c.preview_points = 0;
    c.shape = MapShape::Rows;  // the whole square on the body (engine/canonical_map.h)
    return c;
  }
};

class FitterMapper final : public SurfaceMapper {
 public:
  explicit FitterMapper(FitterMapperConfig config = {});

  bool configure(const Routine& routine, std::string* error) override;
  MapResult update(const DepthFramePtr& frame) override;
  std::optional<MapResult> finishFrame() override;
  MappedPose map(const Eigen::Vector2d& point, const Eigen::Vector2d& tangent, double standoff_m) const override;
  double metresPerUnit() const override { return metres_per_unit_; }
  Eigen::Vector2d toolMetresPerUnit(double standoff_m) const override;
  // The image pixel map() looks at for a canonical point (the stabilised map), so a viewer can draw a
  // point that has no pose where it lies; NaN before the first map.
  Eigen::Vector2d pixelOf(const Eigen::Vector2d& canonical) const;

  const PathFitter& fitter() const { return *fitter_; }

 private:
  void rebuild(const RegionSpec& region, const CanonicalPath& path, MapShape shape);
  // A canonical point whose pixel lies beside the region's extent on its image row (the bounding
  // box of a body is wider than the body on most rows), moved along the row to just inside it;
  // false when the pixel is within the row's extent (a hole or an occlusion stays a failure).
  bool clampToRow(Eigen::Vector2d* pixel) const;
  // Median over the recent fits, then a rate limit: the map that map() uses.
  void stabiliseMap(const CanonicalMap& fitted);
  void stabiliseCylinder(const CylinderMap& fitted, const Intrinsics& intrinsics);
  bool cylinder() const { return fitter_->config().shape == MapShape::Cylinder; }
  // Segmentation, canonical map and metres per unit of `frame` (the full per-frame work).
  MapResult segment(const DepthFramePtr& frame);
  // The rest of segment() for the cylinder map: the limb's fit, stabilised.
  MapResult segmentCylinder(const DepthFrame& frame);
  // Window fit at `pixel` on the newest frame: the fitter's own when it has segmented that frame,
  // otherwise on the new depth inside the previous segmentation.
  SurfacePose poseAtPixel(const Eigen::Vector2d& pixel, const Eigen::Vector2d& image_direction) const;

  using MapParams = CanonicalMap::Params;

  FitterMapperConfig config_;
  // poseAt() reuses the estimator's scratch buffers, so map() (const in the seam) needs it mutable;
  // the engine calls update() and map() from its one thread.
  mutable std::optional<PathFitter> fitter_;
  MapStatus status_ = MapStatus::NoFrame;
  std::string reason_ = "no frame yet";
  double metres_per_unit_ = 0.0;
  double mean_depth_m_ = 0.0;  // of the region in the newest frame
  double focal_px_ = 0.0;
  std::vector<MapParams> history_;  // ring of the recent fitted maps
  std::size_t history_next_ = 0;
  bool have_map_ = false;
  MapParams map_ = MapParams::Zero();  // the stabilised map's parameters ...
  CanonicalMap stable_;                 // ... and the map they make
  // The same for the cylinder map (MapShape::Cylinder).
  std::vector<CylinderMap::Params> cylinder_history_;
  CylinderMap::Params cylinder_params_ = CylinderMap::Params::Zero();
  CylinderMap stable_cylinder_;
  int cylinder_misses_ = 0;  // frames in a row whose fit was refused
  std::vector<double> scratch_;
  // The newest frame, and whether the fitter has segmented it yet (finishFrame()).
  DepthFramePtr frame_;
  bool segmented_ = false;
  // For the frame not yet segmented: its depth edges masked inside the previous segmentation, and
  // the estimator that fits windows on it (mutable for its scratch buffers, as the fitter).
  Segmentation fresh_region_;
  mutable std::optional<SurfacePoseEstimator> estimator_;
};

// A routine whose region is a limb: its body region is "arm" or "leg", or its region spec a limb
// preset ("preset:left-upper-arm", also with a box "@U0,V0,U1,V1"). Such a routine gets the
// cylinder map (FitterMapperConfig::limb_shape) in the engine and in `fit --routine`.
bool isLimbRoutine(const Routine& routine);

}  // namespace bath
