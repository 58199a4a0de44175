// A synthetic depth frame of a rigid box in front of a wall, ray-cast exactly and corrupted with the
// Kinect v2 noise model of method.md. Accuracy tests and the benchmarks use it where the truth must
// be known exactly; the simulated cameras (devices/) build the richer, moving scenes.
#pragma once

#include "engine/depth_frame.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <random>

namespace bath {

enum class DepthNoise { None = 0, KinectV2 };

struct SyntheticBoxScene {
  Intrinsics intrinsics = Intrinsics::kinectV2();
  // Box pose in the camera frame: its centre and axes. The face the tests look at is the box's -z
  // face (towards the camera when the box is unrotated).
  Eigen::Isometry3d box_pose = Eigen::Translation3d(0.0, 0.0, 1.1) * Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m{0.20, 0.15, 0.10};
  double wall_z_m = 1.8;  // a fronto-parallel wall behind; <= 0 for none (no return)
  DepthNoise noise = DepthNoise::KinectV2;
  double lateral_sigma_px = 1.6;  // method.md: lateral noise of the Kinect v2
  // The front face's centre, and its outward normal (towards the camera when unrotated).
  Eigen::Vector3d frontFaceCentre() const { return box_pose * Eigen::Vector3d(0.0, 0.0, -half_extents_m.z()); }
  Eigen::Vector3d frontFaceNormal() const { return box_pose.linear() * Eigen::Vector3d(0.0, 0.0, -1.0); }
};

// Kinect v2 axial noise (Fankhauser et al. 2015), metres, for depth z (m) and incidence angle theta.
double kinectV2AxialSigma_m(double z_m, double theta_rad);

// Renders one frame; FrameTruth carries the exact per-pixel normals and the box pose.
DepthFrame renderSyntheticBoxScene(const SyntheticBoxScene& scene, std::mt19937& rng);

}  // namespace bath
