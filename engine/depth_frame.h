// The depth frame that every camera produces and the engine consumes: immutable once built,
// shared between threads as std::shared_ptr<const DepthFrame>.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bath {

// Pinhole intrinsics of a depth image, in pixels.
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // Kinect v2 defaults used by the simulated camera (method.md).
  static Intrinsics kinectV2() { return {512, 424, 365.0, 365.0, 256.0, 212.0}; }
  // Kinect v1 / PrimeSense class (the PCL grabber test data).
  static Intrinsics kinectV1() { return {640, 480, 525.0, 525.0, 320.0, 240.0}; }

  bool plausible() const {
    return width > 0 && height > 0 && fx > 0.0 && fy > 0.0 && std::isfinite(fx) && std::isfinite(fy) &&
           std::isfinite(cx) && std::isfinite(cy);
  }
  // Back-projects pixel (u, v) at depth z (metres) to the camera frame.
  Eigen::Vector3d backProject(double u, double v, double z_m) const {
    return {(u - cx) * z_m / fx, (v - cy) * z_m / fy, z_m};
  }
};

// What a simulated source knows to be true about a frame, for evaluation.
struct FrameTruth {
  // Per-pixel unit surface normal in the camera frame, pointing towards the camera;
  // NaN where the pixel sees nothing. Empty when not known.
  std::vector<Eigen::Vector3f> normals;
  // Per-pixel noise-free depth in metres (same layout as DepthFrame::depth_m); empty when not known.
  std::vector<float> depth_m;
  // Pose of the scene's rigid object (camera frame), when there is one (the box scenes).
  std::optional<Eigen::Isometry3d> object_pose;
  // Width and height (m) of the object's face the camera sees, along object_pose's x and y axes
  // (the box's edges): with the pose, the face's own frame that Table I judges poses against.
  std::optional<Eigen::Vector2d> object_face_size_m;
  // Per pixel, what the camera sees there when a simulated arm is in view: 0 = the scene (body,
  // wall, ...), 1 = the arm itself, 2 = the arm's depth shadow (no return). Empty without an arm;
  // normals and depth_m above stay the scene's, as if the arm were not there.
  std::vector<std::uint8_t> robot;
  // Per pixel, the part of the person the scene's own surface there belongs to: a BodyPart value
  // (engine/body_part.h; 0 = not the body), as `normals` the scene's, not the arm's. Empty when the
  // scene does not label its parts.
  std::vector<std::uint8_t> body_part;
  std::string description;
};

using Clock = std::chrono::steady_clock;

// Depth resolution of structured-light sensors of the Kinect v1 / PrimeSense class: disparity in
// 1/8 pixel over f·b ≈ 580 px · 7.5 cm gives steps of about 2.85e-3 · z² (z in metres). Measured
// on the PCL grabber boxes: 1.9 mm steps at 0.82 m (2.8e-3 · z²).
inline constexpr float kStructuredLightDepthStepPerM2 = 2.85e-3f;

struct DepthFrame {
  Intrinsics intrinsics;
  // Row-major depth in metres; NaN where the sensor gave no return.
  std::vector<float> depth_m;
  Clock::time_point stamp{};   // monotonic time of capture
  std::uint64_t sequence = 0;  // increases by one per produced frame of a source
  std::shared_ptr<const FrameTruth> truth;  // null when the source has no ground truth
  // Step between neighbouring depth values the sensor can report at depth z: depth_step_per_m2 · z²
  // (metres). 0 = steps too fine to matter (time of flight, simulation). Set by the camera readers.
  float depth_step_per_m2 = 0.0f;
  // Where the frame came from when the source names it (a ROS 2 camera's header): the optical
  // frame id and the sensor's own stamp (nanoseconds of the sender's clock, 0 = unknown). The
  // monotonic `stamp` above stays the time of arrival, which is what staleness is judged on.
  std::string frame_id;
  std::int64_t source_stamp_ns = 0;
  // Per pixel, 1 where this frame did not see the depth it holds: the self-filter's band over the
  // arm, filled in from the surface around it so that segmentation can join the body across the arm
  // (devices/robot_self_filter.h). Such a pixel is never part of a region. Empty = every depth seen.
  std::vector<std::uint8_t> unobserved;

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  float at(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * intrinsics.width + u]; }
  static constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();
};

using DepthFramePtr = std::shared_ptr<const DepthFrame>;

}  // namespace bath
