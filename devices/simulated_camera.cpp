#include "devices/simulated_camera.h"

#include <cmath>

namespace bath {
namespace {

constexpr double kWallZ_m = 1.8;
constexpr double kBoxFrontZ_m = 1.0;
constexpr double kBoxHalfWidth_m = 0.20;
constexpr double kBoxHalfHeight_m = 0.15;

// Kinect v2 axial noise (Fankhauser et al. 2015) for a ray meeting the surface head-on, in metres.
double axialSigma_m(double z_m) { return (1.5 - 0.5 * z_m + 0.3 * z_m * z_m) * 1e-3; }

}  // namespace

SimulatedBoxCamera::SimulatedBoxCamera(double rate_hz, unsigned seed) : ThreadedCamera(rate_hz), rng_(seed) {}

SimulatedBoxCamera::~SimulatedBoxCamera() { stop(); }

DepthFramePtr SimulatedBoxCamera::produce(std::uint64_t sequence) {
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  frame->sequence = sequence;
  frame->stamp = Clock::now();
  frame->depth_m.resize(static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sigma_box = axialSigma_m(kBoxFrontZ_m);
  const double sigma_wall = axialSigma_m(kWallZ_m);
  for (int v = 0; v < intrinsics_.height; ++v) {
    for (int u = 0; u < intrinsics_.width; ++u) {
      // Where the ray through (u, v) meets the plane of the box front.
      const double x = (u - intrinsics_.cx) * kBoxFrontZ_m / intrinsics_.fx;
      const double y = (v - intrinsics_.cy) * kBoxFrontZ_m / intrinsics_.fy;
      const bool on_box = std::abs(x) <= kBoxHalfWidth_m && std::abs(y) <= kBoxHalfHeight_m;
      const double z = on_box ? kBoxFrontZ_m + sigma_box * unit(rng_) : kWallZ_m + sigma_wall * unit(rng_);
      frame->depth_m[static_cast<std::size_t>(v) * intrinsics_.width + u] = static_cast<float>(z);
    }
  }
  auto truth = std::make_shared<FrameTruth>();
  Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
  box.translation() = Eigen::Vector3d(0.0, 0.0, kBoxFrontZ_m);
  truth->object_pose = box;
  truth->description = "box front face facing the camera at 1.0 m";
  frame->truth = std::move(truth);
  return frame;
}

}  // namespace bath
