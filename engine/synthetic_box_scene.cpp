#include "engine/synthetic_box_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bath {
namespace {

struct Hit {
  double t = std::numeric_limits<double>::infinity();  // ray parameter: the ray is (x, y, 1) * t
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // outward, camera frame
};

// Slab test of the ray from the origin with direction `d` against the box.
Hit hitBox(const SyntheticBoxScene& s, const Eigen::Vector3d& d) {
  const Eigen::Isometry3d inv = s.box_pose.inverse();
  const Eigen::Vector3d o = inv.translation();
  const Eigen::Vector3d dir = inv.linear() * d;
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  int axis = -1;
  double sign = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double h = s.half_extents_m[a];
    if (std::abs(dir[a]) < 1e-15) {
      if (std::abs(o[a]) > h) return {};
      continue;
    }
    double t0 = (-h - o[a]) / dir[a], t1 = (h - o[a]) / dir[a];
    double entry_sign = -1.0;  // entering through the -h face
    if (t0 > t1) {
      std::swap(t0, t1);
      entry_sign = 1.0;
    }
    if (t0 > t_near) {
      t_near = t0;
      axis = a;
      sign = entry_sign;
    }
    t_far = std::min(t_far, t1);
  }
  if (axis < 0 || t_near > t_far || t_near <= 0.0) return {};
  Hit hit;
  hit.t = t_near;
  Eigen::Vector3d n_box = Eigen::Vector3d::Zero();
  n_box[axis] = sign;
  hit.normal = s.box_pose.linear() * n_box;
  return hit;
}

}  // namespace

double kinectV2AxialSigma_m(double z_m, double theta_rad) {
  const double theta = std::clamp(theta_rad, 0.0, std::numbers::pi / 2 - 1e-3);
  const double grazing = theta * theta / ((std::numbers::pi / 2 - theta) * (std::numbers::pi / 2 - theta));
  return (1.5 - 0.5 * z_m + 0.3 * z_m * z_m + 0.1 * std::pow(z_m, 1.5) * grazing) * 1e-3;
}

DepthFrame renderSyntheticBoxScene(const SyntheticBoxScene& s, std::mt19937& rng) {
  const Intrinsics& k = s.intrinsics;
  DepthFrame frame;
  frame.intrinsics = k;
  const auto n = static_cast<std::size_t>(k.width) * k.height;
  frame.depth_m.assign(n, DepthFrame::kNoReturn);
  auto truth = std::make_shared<FrameTruth>();
  truth->normals.assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  truth->object_pose = s.box_pose;
  truth->description = "synthetic box in front of a wall";
  std::normal_distribution<double> unit(0.0, 1.0);
  const bool noisy = s.noise == DepthNoise::KinectV2;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      // Lateral noise: the pixel actually sees a slightly displaced ray.
      const double su = noisy ? u + s.lateral_sigma_px * unit(rng) : u;
      const double sv = noisy ? v + s.lateral_sigma_px * unit(rng) : v;
      const Eigen::Vector3d d((su - k.cx) / k.fx, (sv - k.cy) / k.fy, 1.0);
      Hit hit = hitBox(s, d);
      if (!std::isfinite(hit.t) && s.wall_z_m > 0.0) {
        hit.t = s.wall_z_m;  // the ray's z component is 1
        hit.normal = -Eigen::Vector3d::UnitZ();
      }
      if (!std::isfinite(hit.t)) continue;
      double z = hit.t;
      if (noisy) {
        const double cos_theta = std::clamp(std::abs(hit.normal.dot(d.normalized())), 0.0, 1.0);
        z += kinectV2AxialSigma_m(z, std::acos(cos_theta)) * unit(rng);
      }
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      frame.depth_m[i] = static_cast<float>(z);
      truth->normals[i] = hit.normal.cast<float>();
    }
  }
  frame.truth = std::move(truth);
  return frame;
}

}  // namespace bath
