// The simulated depth camera: Kinect v2 geometry looking at a scene, with sensor noise and the
// ground truth (per-pixel normals, the object pose) attached to every frame.
#pragma once

#include "devices/camera.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/robot_renderer.h"
#include "devices/sim_scene.h"

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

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
  // The same with the capture stamp given (a test's own clock; the arm is drawn as it was then).
  DepthFramePtr renderFrame(std::uint64_t sequence, Clock::time_point stamp);

  // The arm in view: its model, where its base stands, and the tool pose it executes (camera frame)
  // at a given time; false from `tool_at` = no pose known, nothing drawn. Any thread, any time (the
  // camera thread picks it up at its next frame); a null model takes the arm out of view.
  using ToolPoseAt = std::function<bool(Clock::time_point, Pose*)>;
  void setRobot(std::shared_ptr<const RobotModel> model, RobotMount mount, ToolPoseAt tool_at);
  // Off: the arm is not drawn (for comparison runs); on by default.
  void setArmVisible(bool visible) { arm_visible_.store(visible, std::memory_order_relaxed); }
  bool armVisible() const { return arm_visible_.load(std::memory_order_relaxed); }

 protected:
  DepthFramePtr produce(std::uint64_t sequence) override { return renderFrame(sequence); }

 private:
  std::unique_ptr<SimScene> scene_;
  Intrinsics intrinsics_ = Intrinsics::kinectV2();
  NoiseMode noise_;
  DepthRenderer renderer_;
  KinectNoiseModel noise_model_;
  double rate_hz_;
  struct ArmView {
    RobotRenderer renderer;
    ToolPoseAt tool_at;
  };
  // Swapped whole by setRobot(), drawn by the camera's thread only; the mutex guards the pointer
  // alone (held for a copy of it, never while drawing).
  std::shared_ptr<ArmView> arm_view_;
  mutable std::mutex arm_view_mutex_;
  std::atomic<bool> arm_visible_{true};
  std::vector<float> composite_depth_;              // scratch: the scene with the arm drawn in
  std::vector<Eigen::Vector3f> composite_normals_;
};

// The first scene the GUI used, kept under its old name: the static box.
class SimulatedBoxCamera final : public SimulatedCamera {
 public:
  explicit SimulatedBoxCamera(double rate_hz = 30.0, unsigned seed = 1);
};

}  // namespace bath
