#include "devices/robot_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bath {

RobotRenderer::RobotRenderer(std::shared_ptr<const RobotModel> model, RobotMount mount, const Intrinsics& intrinsics)
    : model_(std::move(model)), mount_(std::move(mount)), raster_(intrinsics) {}

void RobotRenderer::composite(const Pose& tool_in_camera, std::vector<float>* depth_m,
                              std::vector<Eigen::Vector3f>* normals, std::vector<std::uint8_t>* labels) {
  const Intrinsics& k = raster_.intrinsics();
  const std::size_t n = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  labels->assign(n, kTruthBody);
  if (depth_m->size() != n || normals->size() != n || !tool_in_camera.isFinite()) return;
  raster_.draw(*model_, solvePosture(*model_, mount_, tool_in_camera), 0.0, 0.0, true);
  const PixelRect& r = raster_.rect();
  if (r.empty()) return;
  const std::vector<float>& arm = raster_.depth_m();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float fxb = static_cast<float>(k.fx * kIlluminatorOffset_m);
  // First the shadow, against the scene as it is without the arm: a background point at pixel u' is
  // unlit when the line from it to the illuminator crosses the arm, i.e. when the arm covers pixel
  // u' + fx * b * (1/z_arm - 1/z_background) (the background's depth taken at the arm's pixel).
  std::vector<std::uint8_t>& lab = *labels;
  for (int v = r.v0; v <= r.v1; ++v)
    for (int u = r.u0; u <= r.u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float za = arm[i], zb = (*depth_m)[i];
      if (!(za < zb)) continue;  // no arm here, or it is behind the scene
      const int us = u - static_cast<int>(std::lround(fxb * (1.0f / za - 1.0f / zb)));
      if (us >= 0 && us < k.width) lab[static_cast<std::size_t>(v) * k.width + us] = kTruthShadow;
    }
  for (int v = r.v0; v <= r.v1; ++v)
    for (int u = r.u0; u <= r.u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float za = arm[i];
      if (za < (*depth_m)[i] || (std::isfinite(za) && !std::isfinite((*depth_m)[i]))) {
        (*depth_m)[i] = za;
        (*normals)[i] = raster_.normals()[i];
        lab[i] = kTruthRobot;
      }
    }
  // Shadowed background: no return (the noise model treats the hole as a depth edge).
  for (int v = std::max(0, r.v0); v <= r.v1; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      if (lab[i] == kTruthShadow) {
        (*depth_m)[i] = nan;
        (*normals)[i] = Eigen::Vector3f::Constant(nan);
      }
    }
}

}  // namespace bath
