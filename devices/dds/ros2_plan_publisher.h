// The plan for RViz2: publishes what the engine plans, read from its snapshot on this object's own
// thread at a modest rate (never from the engine's real-time cycle), as ROS 2 messages over DDS:
//   rt/<ns>/preview_path   nav_msgs/Path             the fitted preview path (tool poses)
//   rt/<ns>/preview_poses  geometry_msgs/PoseArray   the same poses, for RViz2's arrow display
//   rt/<ns>/target         geometry_msgs/PoseStamped the current target (while it is valid)
//   rt/tf_static           tf2_msgs/TFMessage        base_frame -> camera_frame (camera_to_base)
// Plan topics: reliable, volatile, keep-last 1 (the newest plan is all RViz2 needs). tf_static:
// reliable, transient-local, keep-last 1, as tf2_ros's StaticTransformBroadcaster, so RViz2
// started later still gets the transform. Every endpoint carries its RIHS01 type hash.
#pragma once

#include "engine/engine_snapshot.h"

#include <dds/dds.h>

#include <Eigen/Geometry>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace bath {

struct Ros2PlanOptions {
  int domain_id = 0;
  std::string ns = "/bathassist";
  std::string base_frame = "base_link";  // the frame of the engine's poses
  std::string camera_frame;              // empty = publish no transform
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  double rate_hz = 5.0;
};

class Ros2PlanPublisher {
 public:
  // Fills *snapshot with the engine's newest; false when there is none yet.
  using SnapshotSource = std::function<bool(EngineSnapshot*)>;
  static std::unique_ptr<Ros2PlanPublisher> open(const Ros2PlanOptions& options, SnapshotSource source,
                                                 std::string* error);
  ~Ros2PlanPublisher();
  void start();
  void stop();
  // One round of publishing from the newest snapshot (what the thread does rate_hz times a second).
  void publishOnce();
  std::uint64_t rounds() const { return rounds_.load(std::memory_order_relaxed); }

 private:
  Ros2PlanPublisher(const Ros2PlanOptions& options, SnapshotSource source)
      : options_(options), source_(std::move(source)) {}
  void publishStaticTransform();

  Ros2PlanOptions options_;
  SnapshotSource source_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t path_writer_ = 0;
  dds_entity_t poses_writer_ = 0;
  dds_entity_t target_writer_ = 0;
  dds_entity_t tf_writer_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> rounds_{0};
  std::uint64_t last_cycle_ = ~std::uint64_t{0};
};

}  // namespace bath
