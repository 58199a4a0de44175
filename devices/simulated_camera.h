// The simulated depth camera: Kinect v2 geometry looking at a scene, with sensor noise.
#pragma once

#include "devices/camera.h"

#include <random>

namespace bath {

// A first scene: a box about 1 m away in front of a wall, seen by a Kinect v2.
class SimulatedBoxCamera final : public ThreadedCamera {
 public:
  explicit SimulatedBoxCamera(double rate_hz = 30.0, unsigned seed = 1);
  ~SimulatedBoxCamera() override;
  std::string description() const override { return "simulated box"; }
  Intrinsics intrinsics() const override { return intrinsics_; }

 protected:
  DepthFramePtr produce(std::uint64_t sequence) override;

 private:
  Intrinsics intrinsics_ = Intrinsics::kinectV2();
  std::mt19937 rng_;
};

}  // namespace bath
