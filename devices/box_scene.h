// Experiments 1 and 2 of the paper: a rigid box about 1 m in front of a Kinect v2, before a wall,
// either still or rotating about y, then about z (a few degrees per second, up to ±15°).
#pragma once

#include "devices/sim_scene.h"

namespace bath {

enum class BoxMotion { Static = 0, Moving };

// Ground truth (FrameTruth::object_pose): the rotation is the box's orientation in the camera
// frame and the translation the centre of its front face; the front face's normal towards the
// camera is -rotation.col(2).
class BoxScene final : public SimScene {
 public:
  explicit BoxScene(BoxMotion motion);
  std::string description() const override;
  void render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const override;

  // The front face pose at time t_s (what render() reports as truth).
  Eigen::Isometry3d frontFacePose(double t_s) const;
  // The rotation of the box at time t_s: about y for the first half of each cycle, then about z.
  Eigen::Matrix3d rotationAt(double t_s) const;
  // Width and height of the front face (m), along the box's x and y edges.
  Eigen::Vector2d faceSize_m() const { return 2.0 * half_extents_m_.head<2>().cast<double>(); }

  static constexpr double kFrontDistance_m = 1.0;
  static constexpr double kWallDistance_m = 1.8;
  static constexpr double kAmplitude_deg = 15.0;
  static constexpr double kHalfCycle_s = 20.0;  // peak rate 15°·2π/20 s ≈ 4.7°/s

 private:
  BoxMotion motion_;
  Eigen::Vector3f half_extents_m_{0.20f, 0.15f, 0.15f};
  TriangleMesh box_;
  TriangleMesh wall_;
};

}  // namespace bath
