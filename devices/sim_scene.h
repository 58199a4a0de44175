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

// Builds the closed box mesh of an axis-aligned box centred on the origin.
TriangleMesh makeBoxMesh(const Eigen::Vector3f& half_extents_m);
// A rectangle in the plane z = 0 centred on the origin (two triangles).
TriangleMesh makeQuadMesh(float half_width_m, float half_height_m);

}  // namespace bath
