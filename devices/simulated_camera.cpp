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

void SimulatedCamera::setRobot(std::shared_ptr<const RobotModel> model, RobotMount mount, ToolPoseAt tool_at) {
  std::shared_ptr<ArmView> view;
  if (model && tool_at) view.reset(new ArmView{RobotRenderer(std::move(model), std::move(mount), intrinsics_), std::move(tool_at)});
  std::lock_guard lock(arm_view_mutex_);
  arm_view_.swap(view);
}

DepthFramePtr SimulatedCamera::renderFrame(std::uint64_t sequence) { return renderFrame(sequence, Clock::now()); }

DepthFramePtr SimulatedCamera::renderFrame(std::uint64_t sequence, Clock::time_point stamp) {
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  frame->sequence = sequence;
  frame->stamp = stamp;
  auto truth = std::make_shared<FrameTruth>();
  renderer_.clear();
  scene_->render(static_cast<double>(sequence) / rate_hz_, renderer_, truth.get());
  const std::vector<float>* clean_depth = &renderer_.depth_m();
  const std::vector<Eigen::Vector3f>* clean_normals = &renderer_.normals();
  Pose tool;
  std::shared_ptr<ArmView> arm;
  {
    std::lock_guard lock(arm_view_mutex_);
    arm = arm_view_;
  }
  if (arm && armVisible() && arm->tool_at(frame->stamp, &tool)) {
    // The truth stays the scene's; the arm goes into the image the sensor sees.
    composite_depth_ = renderer_.depth_m();
    composite_normals_ = renderer_.normals();
    arm->renderer.composite(tool, &composite_depth_, &composite_normals_, &truth->robot);
    clean_depth = &composite_depth_;
    clean_normals = &composite_normals_;
  }
  if (noise_ == NoiseMode::KinectV2)
    noise_model_.apply(intrinsics_, *clean_depth, *clean_normals, &frame->depth_m);
  else
    frame->depth_m = *clean_depth;
  truth->normals = renderer_.normals();
  truth->depth_m = renderer_.depth_m();
  truth->body_part = renderer_.labels();
  frame->truth = std::move(truth);
  return frame;
}

SimulatedBoxCamera::SimulatedBoxCamera(double rate_hz, unsigned seed)
    : SimulatedCamera(std::make_unique<BoxScene>(BoxMotion::Static), rate_hz, seed) {}

}  // namespace bath
