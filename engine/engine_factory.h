// The one place the method is wired into the streaming engine: PlannerMotion (path timing and the
// navigation-function controller around the routine's obstacles) and FitterMapper (segmentation,
// canonical map and surface pose). The GUI and the CLI call makeMethodEngine(); the simpler
// defaults (ConstantSpeedMotion, WindowPcaMapper) stay selectable for comparisons.
#pragma once

#include "engine/canonical_map.h"
#include "engine/engine.h"

#include <Eigen/Geometry>

#include <memory>

namespace bath {

enum class MapperKind : int { Fitter = 0, WindowPca };
enum class MotionKind : int { Planner = 0, ConstantSpeed };
// The tool's heading about the surface normal (its x axis): along the direction of travel, or held
// along the region's canonical x axis whichever way the path goes — the paper's reference frame,
// whose in-plane axes are the patch's PCA eigenvectors (the face's own axes), not the path's heading.
enum class ToolHeading : int { AlongPath = 0, RegionAxis };

struct MethodEngineOptions {
  MapperKind mapper = MapperKind::Fitter;
  MotionKind motion = MotionKind::Planner;
  // Camera pose in the robot base frame.
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  // The Fitter mapper's canonical map: the image map's rotation, or the face's plane in 3-D
  // (PathFitterConfig::face_plane_map, flat faces only: the box experiments of `eval`).
  MapRotation map_rotation = MapRotation::None;
  bool face_plane_map = false;
  ToolHeading heading = ToolHeading::AlongPath;
};

// `arm` must outlive the engine.
std::unique_ptr<Engine> makeMethodEngine(EngineConfig config, FrameSource frames, Arm* arm,
                                         const MethodEngineOptions& options = {});

}  // namespace bath
