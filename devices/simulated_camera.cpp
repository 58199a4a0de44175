#include "devices/simulated_camera.h"

#include "devices/box_scene.h"

namespace bath {

SimulatedCamera::SimulatedCamera(std::unique_ptr<SimScene> scene, double rate_hz, unsigned seed, NoiseMode noise)
    : ThreadedCamera(rate_hz),
      scene_(std::move(scene)),
      noise_(noise),
      renderer_(intrinsics_),
      noise_model_(seed),
      rate_hz_(rate_hz) {}

SimulatedCamera::~SimulatedCamera() { stop(); }

DepthFramePtr SimulatedCamera::renderFrame(std::uint64_t sequence) {
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  frame->sequence = sequence;
  frame->stamp = Clock::now();
  auto truth = std::make_shared<FrameTruth>();
  renderer_.clear();
  scene_->render(static_cast<double>(sequence) / rate_hz_, renderer_, truth.get());
  if (noise_ == NoiseMode::KinectV2)
    noise_model_.apply(intrinsics_, renderer_.depth_m(), renderer_.normals(), &frame->depth_m);
  else
    frame->depth_m = renderer_.depth_m();
  truth->normals = renderer_.normals();
  truth->depth_m = renderer_.depth_m();
  frame->truth = std::move(truth);
  return frame;
}

SimulatedBoxCamera::SimulatedBoxCamera(double rate_hz, unsigned seed)
    : SimulatedCamera(std::make_unique<BoxScene>(BoxMotion::Static), rate_hz, seed) {}

}  // namespace bath
