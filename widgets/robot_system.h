// The devices and the engine the window drives: one camera, one arm, and the streaming engine thread
// between them. Changing a device rebuilds the engine, and is only allowed while nothing moves.
#pragma once

#include "devices/arm.h"
#include "devices/camera.h"
#include "devices/session_recorder.h"
#include "engine/engine.h"

#include <memory>
#include <mutex>
#include <string>

namespace bath {

class Ros2PlanPublisher;

// The window's setting (QSettings key) that asks for the plan to be published to ROS 2.
inline constexpr const char* kPublishPlanSetting = "devices/publishPlanToRos2";

class RobotSystem {
 public:
  // Opens the devices; a device that cannot be opened is left out and devicesProblem() says why.
  RobotSystem(const std::string& camera_spec, const std::string& arm_spec);
  ~RobotSystem();
  RobotSystem(const RobotSystem&) = delete;
  RobotSystem& operator=(const RobotSystem&) = delete;

  Engine& engine() { return *engine_; }
  const Engine& engine() const { return *engine_; }
  Camera* camera() const { return camera_.get(); }
  Arm* arm() const { return arm_.get(); }
  const std::string& cameraSpec() const { return camera_spec_; }
  const std::string& armSpec() const { return arm_spec_; }
  // Records every run into the sessions database (opened at defaultSessionDbPath()); also the source
  // of the live plots.
  SessionRecorder& recorder() { return *recorder_; }
  // Why runs are not recorded (the database could not be opened); empty when they are.
  const std::string& sessionsProblem() const { return sessions_problem_; }
  // Why a device is missing, for a person; empty when both are there.
  const std::string& devicesProblem() const { return problem_; }

  // True when the arm is still or the engine has no arm: a device may be changed.
  bool idle() const;
  // Replaces the camera (or the arm); false with *error when not idle or the device cannot be opened
  // (then the previous one is kept).
  bool setCamera(const std::string& spec, std::string* error);
  // Recordings (seq:, pcd:) opened from now on start over by themselves at their end.
  void setLoopRecordings(bool loop) { camera_options_.loop = loop ? LoopMode::Loop : LoopMode::Once; }
  bool loopRecordings() const { return camera_options_.loop == LoopMode::Loop; }
  bool setArm(const std::string& spec, std::string* error);

  // The plan for RViz2 (devices/dds/ros2_plan_publisher.h): published while the camera or the arm
  // is ROS 2, or when asked for (the Devices menu, remembered by the window). The publisher runs
  // on its own thread; the GUI only hands it copies through offerPlan().
  bool planPublishedByItself() const;
  // false and *error when the publisher cannot be opened (or this build has no DDS).
  bool setPublishPlan(bool on, std::string* error);
  bool publishingPlan() const { return plan_ != nullptr; }
  // Why the plan is not published although it should be; empty otherwise.
  const std::string& planProblem() const { return plan_problem_; }
  // The newest engine snapshot and the routine's region spec, for the publisher's next round.
  // Cheap (a copy under a lock the publisher holds only as long); never waits on DDS.
  void offerPlan(const EngineSnapshot& snapshot, const std::string& region_spec);

 private:
  void rebuildEngine();
  void reopenPlanPublisher();

  std::string camera_spec_;
  CameraOptions camera_options_;
  std::string arm_spec_;
  std::string problem_;
  std::string sessions_problem_;
  std::unique_ptr<SessionRecorder> recorder_;  // outlives every engine (their thread feeds its sink)
  std::unique_ptr<Camera> camera_;
  std::unique_ptr<Arm> arm_;
  std::unique_ptr<Engine> engine_;
  bool plan_wanted_ = false;
  std::string plan_problem_;
  std::mutex plan_mutex_;  // plan_snapshot_, plan_ready_
  EngineSnapshot plan_snapshot_;
  bool plan_ready_ = false;
  std::unique_ptr<Ros2PlanPublisher> plan_;  // last member: stopped and destroyed first
};

}  // namespace bath
