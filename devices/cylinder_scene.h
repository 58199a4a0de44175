// A limb stand-in with analytic truth: a horizontal cylinder (4.5 cm radius, 30 cm long, an upper
// arm's size) 1 m in front of a Kinect v2, before a wall; optionally tapered (a forearm) and slowly
// moving (swinging +-10° in the image and bobbing 2 cm, 20 s a cycle). `sim:cylinder` and
// `sim:cylinder-moving` in the camera factory; the cylinder map's accuracy tests and figures use it.
#pragma once

#include "devices/sim_scene.h"

namespace bath {

struct CylinderSceneOptions {
  double radius_m = 0.045;      // at the axis's -x end
  double end_radius_m = 0.045;  // at its +x end (smaller: tapered like a forearm)
  double half_length_m = 0.15;
  double axis_distance_m = 1.0;  // camera to the axis
  double wall_distance_m = 1.6;
  bool moving = false;
};

class CylinderScene final : public SimScene {
 public:
  explicit CylinderScene(CylinderSceneOptions options = {});
  std::string description() const override;
  void render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const override;

  // The axis at time t_s (camera frame): its middle and the rotation whose x column is its direction
  // (also FrameTruth::object_pose).
  Eigen::Isometry3d axisPose(double t_s) const;
  // The true outward unit normal of the surface at (or nearest to) camera-frame point p at time t_s,
  // and the angle (radians) round the axis from the direction towards the camera.
  Eigen::Vector3d trueNormal(const Eigen::Vector3d& p, double t_s) const;
  double trueAngle(const Eigen::Vector3d& p, double t_s) const;
  const CylinderSceneOptions& options() const { return options_; }

  static constexpr double kSwing_deg = 10.0;
  static constexpr double kBob_m = 0.02;
  static constexpr double kCycle_s = 20.0;

 private:
  CylinderSceneOptions options_;
  TriangleMesh limb_;
  TriangleMesh wall_;
};

}  // namespace bath
