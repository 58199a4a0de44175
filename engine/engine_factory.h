// The one place the method is wired into the streaming engine: PlannerMotion (path timing and the
// navigation-function controller around the routine's obstacles) and FitterMapper (segmentation,
// canonical map and surface pose). The GUI and the CLI call makeMethodEngine(); the simpler
// defaults (ConstantSpeedMotion, WindowPcaMapper) stay selectable for comparisons.
#pragma once

#include "engine/engine.h"

#include <Eigen/Geometry>

#include <memory>

namespace bath {

enum class MapperKind : int { Fitter = 0, WindowPca };
enum class MotionKind : int { Planner = 0, ConstantSpeed };

struct MethodEngineOptions {
  MapperKind mapper = MapperKind::Fitter;
  MotionKind motion = MotionKind::Planner;
  // Camera pose in the robot base frame.
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
};

// `arm` must outlive the engine.
std::unique_ptr<Engine> makeMethodEngine(EngineConfig config, FrameSource frames, Arm* arm,
                                         const MethodEngineOptions& options = {});

}  // namespace bath
