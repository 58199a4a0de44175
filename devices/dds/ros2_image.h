// ROS 2 depth images to DepthFrames: sensor_msgs/Image (16UC1 millimetres, 32FC1 metres) with the
// matching sensor_msgs/CameraInfo (K, plumb_bob or rational_polynomial distortion, binning, ROI).
// Plain structs in, so the rules are testable without DDS; Ros2Camera fills them from samples.
#pragma once

#include "engine/depth_frame.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bath {

struct Ros2Stamp {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::int64_t ns() const { return static_cast<std::int64_t>(sec) * 1000000000LL + nanosec; }
};

// A view of one sensor_msgs/Image; `data` is not owned.
struct Ros2ImageView {
  Ros2Stamp stamp;
  std::string frame_id;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::string encoding;
  bool big_endian = false;
  std::uint32_t step = 0;  // bytes per row
  const std::uint8_t* data = nullptr;
  std::size_t data_size = 0;
};

struct Ros2CameraInfo {
  Ros2Stamp stamp;
  std::string frame_id;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::string distortion_model;
  std::vector<double> d;
  std::array<double, 9> k{};
  std::uint32_t binning_x = 0;
  std::uint32_t binning_y = 0;
  std::uint32_t roi_x = 0, roi_y = 0, roi_width = 0, roi_height = 0;
};

// Turns images into frames under the newest CameraInfo. Not thread-safe; one per camera.
class Ros2DepthConverter {
 public:
  // Accepts a CameraInfo: intrinsics of the image it describes (binning and ROI applied) and, when
  // the distortion is not zero, the pixel map that undistorts. false and *error when unusable
  // (K not a camera matrix, an unknown distortion model with non-zero coefficients, ...); the
  // previous CameraInfo is then dropped too, so no frame is made under a description that is
  // known to be wrong.
  bool setCameraInfo(const Ros2CameraInfo& info, std::string* error);
  bool haveCameraInfo() const { return have_info_; }
  // The intrinsics of the frames produced (after undistortion, the pinhole K).
  const Intrinsics& intrinsics() const { return intrinsics_; }
  bool undistorts() const { return !map_.empty(); }

  // One frame from an image, or null and *error: no CameraInfo yet, a size that differs from the
  // CameraInfo, an encoding other than 16UC1 / 32FC1, rows shorter than `step` says, data
  // shorter than height · step. Depth values of 0, negative or not finite are "no return".
  DepthFramePtr convert(const Ros2ImageView& image, Clock::time_point arrival, std::uint64_t sequence,
                        std::string* error) const;

 private:
  bool have_info_ = false;
  Intrinsics intrinsics_;
  std::string info_frame_id_;
  // Row-major source pixel index for every output pixel (-1 = outside the image); empty = identity.
  std::vector<std::int32_t> map_;
};

// Decoding of serialized messages exactly as they come off the wire (4-byte encapsulation header,
// XCDR1 either endianness), validated the way the Cyclone reader validates incoming data. For the
// fuzz target and tests; the camera itself receives samples Cyclone already decoded.
struct Ros2ImageOwned {
  Ros2ImageView view;
  std::vector<std::uint8_t> bytes;  // view.data points here
};
std::optional<Ros2ImageOwned> decodeImage(const std::uint8_t* data, std::size_t size, std::string* error);
std::optional<Ros2CameraInfo> decodeCameraInfo(const std::uint8_t* data, std::size_t size, std::string* error);

// The CameraInfo topic that belongs to an image topic (image_transport's convention: a sibling
// named camera_info), e.g. /camera/depth/image_rect_raw -> /camera/depth/camera_info.
std::string cameraInfoTopicFor(const std::string& image_topic);

}  // namespace bath
