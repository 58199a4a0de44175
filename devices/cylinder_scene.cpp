#include "devices/cylinder_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

// A closed (capped) truncated cone along x, radius r0 at -h and r1 at +h: 720 facets round, so a
// facet's normal is within 0.25° of the smooth surface's.
TriangleMesh makeLimbMesh(double r0, double r1, double h) {
  constexpr int kRound = 720;
  TriangleMesh m;
  for (int end = 0; end < 2; ++end) {
    const double x = end ? h : -h, r = end ? r1 : r0;
    for (int i = 0; i < kRound; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kRound;
      m.vertices.emplace_back(static_cast<float>(x), static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
    }
  }
  for (int i = 0; i < kRound; ++i) {
    const int j = (i + 1) % kRound;
    m.triangles.emplace_back(i, j, kRound + j);
    m.triangles.emplace_back(i, kRound + j, kRound + i);
  }
  const int c0 = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(static_cast<float>(-h), 0.0f, 0.0f);
  m.vertices.emplace_back(static_cast<float>(h), 0.0f, 0.0f);
  for (int i = 0; i < kRound; ++i) {
    const int j = (i + 1) % kRound;
    m.triangles.emplace_back(c0, i, j);
    m.triangles.emplace_back(c0 + 1, kRound + i, kRound + j);
  }
  return m;
}

}  // namespace

CylinderScene::CylinderScene(CylinderSceneOptions options)
    : options_(options),
      limb_(makeLimbMesh(options.radius_m, options.end_radius_m, options.half_length_m)),
      wall_(makeQuadMesh(3.0f, 3.0f)) {}

std::string CylinderScene::description() const {
  return options_.moving ? "simulated limb (cylinder, swinging and bobbing slowly)" : "simulated limb (cylinder, still)";
}

Eigen::Isometry3d CylinderScene::axisPose(double t_s) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double swing = 0.0, bob = 0.0;
  if (options_.moving) {
    const double phase = 2.0 * std::numbers::pi * std::max(0.0, t_s) / kCycle_s;
    swing = kSwing_deg * std::numbers::pi / 180.0 * std::sin(phase);
    bob = kBob_m * std::sin(2.0 * phase);
  }
  pose.linear() = Eigen::AngleAxisd(swing, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.0, bob, options_.axis_distance_m);
  return pose;
}

Eigen::Vector3d CylinderScene::trueNormal(const Eigen::Vector3d& p, double t_s) const {
  const Eigen::Isometry3d pose = axisPose(t_s);
  const Eigen::Vector3d local = pose.inverse() * p;
  // A cone's normal leans towards the thin end by the taper angle.
  const Eigen::Vector2d radial = Eigen::Vector2d(local.y(), local.z()).normalized();
  const double slope = (options_.end_radius_m - options_.radius_m) / (2.0 * options_.half_length_m);
  const Eigen::Vector3d n_local = Eigen::Vector3d(-slope, radial.x(), radial.y()).normalized();
  return pose.linear() * n_local;
}

double CylinderScene::trueAngle(const Eigen::Vector3d& p, double t_s) const {
  const Eigen::Isometry3d pose = axisPose(t_s);
  const Eigen::Vector3d local = pose.inverse() * p;
  const Eigen::Vector3d cam_local = pose.inverse() * Eigen::Vector3d::Zero();
  const Eigen::Vector2d to_cam = Eigen::Vector2d(cam_local.y(), cam_local.z()).normalized();
  const Eigen::Vector2d radial = Eigen::Vector2d(local.y(), local.z()).normalized();
  return std::acos(std::clamp(radial.dot(to_cam), -1.0, 1.0));
}

void CylinderScene::render(double t_s, DepthRenderer& renderer, FrameTruth* truth) const {
  Eigen::Isometry3f wall = Eigen::Isometry3f::Identity();
  wall.translation() = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(options_.wall_distance_m));
  renderer.draw(wall_, wall);
  const Eigen::Isometry3d pose = axisPose(t_s);
  renderer.draw(limb_, pose.cast<float>());
  if (truth) {
    truth->object_pose = pose;
    truth->description = "limb axis middle and direction (x column) in the camera frame";
  }
}

}  // namespace bath
