#include "devices/box_scene.h"

#include <cmath>
#include <numbers>

namespace bath {

BoxScene::BoxScene(BoxMotion motion)
    : motion_(motion), box_(makeBoxMesh(half_extents_m_)), wall_(makeQuadMesh(3.0f, 3.0f)) {}

std::string BoxScene::description() const {
  return motion_ == BoxMotion::Static ? "simulated box (static)" : "simulated box (rotating about y, then z)";
}

Eigen::Matrix3d BoxScene::rotationAt(double t_s) const {
  if (motion_ == BoxMotion::Static) return Eigen::Matrix3d::Identity();
  const double cycle = std::fmod(std::max(0.0, t_s), 2.0 * kHalfCycle_s);
  const double amplitude = kAmplitude_deg * std::numbers::pi / 180.0;
  if (cycle < kHalfCycle_s) {
    const double angle = amplitude * std::sin(2.0 * std::numbers::pi * cycle / kHalfCycle_s);
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  const double angle = amplitude * std::sin(2.0 * std::numbers::pi * (cycle - kHalfCycle_s) / kHalfCycle_s);
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Isometry3d BoxScene::frontFacePose(double t_s) const {
  // The box turns about its own centre, as on a turntable.
  const Eigen::Vector3d centre(0.0, 0.0, kFrontDistance_m + half_extents_m_.z());
  const Eigen::Matrix3d r = rotationAt(t_s);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = centre + r * Eigen::Vector3d(0.0, 0.0, -half_extents_m_.z());
  return pose;
}

void BoxScene::render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const {
  Eigen::Isometry3f wall = Eigen::Isometry3f::Identity();
  wall.translation() = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(kWallDistance_m));
  renderer.draw(wall_, wall);
  const Eigen::Isometry3d face = frontFacePose(t_s);
  Eigen::Isometry3d box = face;
  box.translation() = face.translation() + face.linear() * Eigen::Vector3d(0.0, 0.0, half_extents_m_.z());
  renderer.draw(box_, box.cast<float>());
  if (truth) {
    truth->object_pose = face;
    truth->object_face_size_m = faceSize_m();
    truth->description = "box front face centre and orientation (normal = -R.col(2)) in the camera frame";
  }
}

}  // namespace bath
