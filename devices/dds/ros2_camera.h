// A depth camera under ROS 2 (realsense2_camera, azure_kinect_ros_driver, orbbec_camera, a rosbag2
// replay): subscribes sensor_msgs/Image on rt/<topic> and the sibling sensor_msgs/CameraInfo
// (rt/<namespace>/camera_info) over Cyclone DDS, with the sensor-data QoS ROS 2 drivers use
// (best-effort, volatile, keep-last). Frames are made by Ros2DepthConverter on this camera's own
// thread; the engine reads the newest without waiting.
//
// Status: Running with "waiting for images on ..." until the first frame; Error with the reason
// while images cannot be used (wrong encoding, size differs from camera_info, no camera_info) --
// no frame is published then, so the engine's stale-camera rule halts the arm; Error "stream
// stopped" when no image arrived for stale_after_s; Running again as soon as good frames arrive.
#pragma once

#include "devices/camera.h"
#include "devices/dds/ros2_image.h"

#include <dds/dds.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace bath {

struct Ros2CameraOptions {
  std::string image_topic;  // ROS name, e.g. /camera/depth/image_rect_raw
  std::string info_topic;   // empty = cameraInfoTopicFor(image_topic)
  int domain_id = 0;        // ROS_DOMAIN_ID
  double rate_hz = 30.0;    // nominal, for the stale-camera rule
  double stale_after_s = 0.5;
};

class Ros2Camera final : public Camera {
 public:
  // Null and *error when the DDS participant or the readers cannot be created.
  static std::unique_ptr<Ros2Camera> open(const Ros2CameraOptions& options, std::string* error);
  // Parses "ros2:TOPIC" (domain from ROS_DOMAIN_ID) into options; false and *error when malformed.
  static bool parseSpec(const std::string& spec, Ros2CameraOptions* options, std::string* error);
  ~Ros2Camera() override;

  std::string description() const override;
  Intrinsics intrinsics() const override;
  void start() override;
  void stop() override;
  void setPaused(bool paused) override { paused_ = paused; }
  SourceStatus status() const override;
  DepthFramePtr latest() const override { return slot_.latest(); }
  double nominalRateHz() const override { return options_.rate_hz; }
  void setFrameListener(FrameListener listener) override;

  std::uint64_t framesProduced() const { return frames_.load(std::memory_order_relaxed); }
  std::uint64_t imagesRejected() const { return rejected_.load(std::memory_order_relaxed); }

 private:
  explicit Ros2Camera(const Ros2CameraOptions& options) : options_(options) {}
  void run();
  void takeCameraInfo();
  void takeImage(Clock::time_point now);
  void setStatus(SourceState state, const std::string& message);

  Ros2CameraOptions options_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t image_reader_ = 0;
  dds_entity_t info_reader_ = 0;
  dds_entity_t waitset_ = 0;
  dds_entity_t wake_ = 0;  // guard condition: stop() wakes the thread

  Ros2DepthConverter converter_;  // the camera thread's only
  Ros2CameraInfo last_info_;
  bool have_last_info_ = false;
  std::string info_error_;  // why the newest camera_info is unusable
  Clock::time_point last_image_{};
  bool have_image_ = false;
  // Images before any camera_info are not an error for this long (the first image may be first).
  static constexpr double kInfoGrace_s = 0.5;
  bool waiting_for_info_ = false;
  Clock::time_point first_image_without_info_{};

  LatestSlot<DepthFrame> slot_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> paused_{false};
  std::atomic<std::uint64_t> frames_{0};
  std::atomic<std::uint64_t> rejected_{0};
  mutable std::mutex mutex_;  // status_, intrinsics_, listener_
  SourceStatus status_;
  Intrinsics intrinsics_;
  FrameListener listener_;
};

}  // namespace bath
