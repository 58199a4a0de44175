// A scene for the simulated camera: geometry as a function of time, with its ground truth.
#pragma once

#include "devices/depth_renderer.h"
#include "engine/depth_frame.h"

#include <string>

namespace bath {

class SimScene {
 public:
  virtual ~SimScene() = default;
  virtual std::string description() const = 0;
  // Draws the scene as it is at time t_s (seconds since the scene started) into a cleared
  // renderer and fills what is known about it (object pose, description); the camera adds the
  // per-pixel normals from the renderer.
  virtual void render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const = 0;
};

}  // namespace bath
