// The plan for RViz2: publishes what the engine plans, read from its snapshot on this object's own
// thread at a modest rate (never from the engine's real-time cycle), as ROS 2 messages over DDS:
//   rt/<ns>/preview_path   nav_msgs/Path               the fitted preview path (tool poses)
//   rt/<ns>/preview_poses  geometry_msgs/PoseArray     the same poses, for RViz2's arrow display
//   rt/<ns>/target         geometry_msgs/PoseStamped   the current target (while it is valid)
//   rt/<ns>/region         visualization_msgs/Marker   the body region's outline (LINE_STRIP)
//   rt/tf_static           tf2_msgs/TFMessage          base_frame -> the camera's frame (camera_to_base)
// Everything is in base_frame. The region is segmented on this thread from the camera's newest
// frame with the routine's region spec, as the engine segments it; its outline is each row's
// first and last region pixel, every few rows, down the left side and up the right.
// Plan topics: reliable, volatile, keep-last 1 (the newest plan is all RViz2 needs). tf_static:
// reliable, transient-local, keep-last 1, as tf2_ros's StaticTransformBroadcaster, so RViz2
// started later still gets the transform. Every endpoint carries its RIHS01 type hash. The Marker
// goes out in the layout of the ROS 2 the lab runs (Humble's, or Iron's and later's).
#pragma once

#include "devices/dds/ros2_type_hash.h"
#include "engine/depth_frame.h"
#include "engine/engine_snapshot.h"

#include <dds/dds.h>

#include <Eigen/Geometry>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bath {

struct Segmentation;
class Segmenter;

struct Ros2PlanOptions {
  int domain_id = 0;
  std::string ns = "/bathassist";
  std::string base_frame = "base_link";  // the frame of the engine's poses
  // The child of the transform; empty = the frame id of the camera's images (bathassist_camera
  // when they have none), or no transform at all without a frame source.
  std::string camera_frame;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  double rate_hz = 5.0;
  Ros2Layout marker_layout = ros2LayoutFromEnvironment();
  // The region outline: every how many image rows a point is taken on each side.
  int outline_row_step = 4;
};

// The outline of a segmented region in the camera frame: per row (every `row_step`, and the last
// row), the first and last region pixel with a finite depth, down the left side and back up the
// right, closed. Empty when the region is not valid or spans fewer than two such rows.
std::vector<Eigen::Vector3d> regionOutline(const Segmentation& seg, const DepthFrame& frame, int row_step);

class Ros2PlanPublisher {
 public:
  // Fills *snapshot with the engine's newest; false when there is none yet.
  using SnapshotSource = std::function<bool(EngineSnapshot*)>;
  // The camera's newest frame (may be null); without one no region is published.
  using FrameSource = std::function<DepthFramePtr()>;
  static std::unique_ptr<Ros2PlanPublisher> open(const Ros2PlanOptions& options, SnapshotSource source,
                                                 std::string* error, FrameSource frames = {});
  ~Ros2PlanPublisher();
  void start();
  void stop();
  // The region to outline (engine/segmentation.h spelling); empty or unparsable = no region.
  // Thread-safe; takes effect at the next round.
  void setRegionSpec(const std::string& spec);
  // One round of publishing from the newest snapshot and frame (what the thread does rate_hz
  // times a second).
  void publishOnce();
  std::uint64_t rounds() const { return rounds_.load(std::memory_order_relaxed); }
  std::uint64_t regionsPublished() const { return regions_.load(std::memory_order_relaxed); }

 private:
  Ros2PlanPublisher(const Ros2PlanOptions& options, SnapshotSource source, FrameSource frames);
  void publishStaticTransform(const std::string& camera_frame);
  void publishPlan();
  void publishRegion(const DepthFramePtr& frame);

  Ros2PlanOptions options_;
  SnapshotSource source_;
  FrameSource frames_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t path_writer_ = 0;
  dds_entity_t poses_writer_ = 0;
  dds_entity_t target_writer_ = 0;
  dds_entity_t region_writer_ = 0;
  dds_entity_t tf_writer_ = 0;
  // The Marker's descriptor under the ROS 2 type name, in the chosen layout (kept alive here).
  std::unique_ptr<dds_topic_descriptor_t> marker_desc_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> rounds_{0};
  std::atomic<std::uint64_t> regions_{0};
  std::uint64_t last_cycle_ = ~std::uint64_t{0};
  // Region state: the spec (guarded), and the publishing thread's own segmenter.
  std::mutex region_mutex_;
  std::string region_spec_;
  bool region_spec_changed_ = false;
  std::unique_ptr<Segmenter> segmenter_;
  std::uint64_t last_frame_ = ~std::uint64_t{0};
  Clock::time_point last_frame_stamp_{};
  std::vector<Eigen::Vector3d> outline_;  // of the newest frame segmented (camera frame)
  bool region_shown_ = false;
  bool tf_sent_ = false;
};

}  // namespace bath
