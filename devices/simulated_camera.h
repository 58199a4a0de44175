// The simulated depth camera: Kinect v2 geometry looking at a scene, with sensor noise and the
// ground truth (per-pixel normals, the object pose) attached to every frame.
#pragma once

#include "devices/camera.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/sim_scene.h"

#include <memory>

namespace bath {

class SimulatedCamera : public ThreadedCamera {
 public:
  SimulatedCamera(std::unique_ptr<SimScene> scene, double rate_hz = 30.0, unsigned seed = 1,
                  NoiseMode noise = NoiseMode::KinectV2);
  ~SimulatedCamera() override;
  std::string description() const override { return scene_->description(); }
  Intrinsics intrinsics() const override { return intrinsics_; }

  // Renders frame `sequence` (scene time = sequence / rate) on the caller's thread: the
  // thread-free entry point for tests and benchmarks. Not to be mixed with a running camera.
  DepthFramePtr renderFrame(std::uint64_t sequence);

 protected:
  DepthFramePtr produce(std::uint64_t sequence) override { return renderFrame(sequence); }

 private:
  std::unique_ptr<SimScene> scene_;
  Intrinsics intrinsics_ = Intrinsics::kinectV2();
  NoiseMode noise_;
  DepthRenderer renderer_;
  KinectNoiseModel noise_model_;
  double rate_hz_;
};

// The first scene the GUI used, kept under its old name: the static box.
class SimulatedBoxCamera final : public SimulatedCamera {
 public:
  explicit SimulatedBoxCamera(double rate_hz = 30.0, unsigned seed = 1);
};

}  // namespace bath
