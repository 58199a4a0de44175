// Fuzzes the ROS 2 camera's input: serialized sensor_msgs/CameraInfo and sensor_msgs/Image as any
// node on the network could send them, through decoding, the camera_info rules (undistortion map
// included) and the conversion to a frame. The first two bytes (little-endian) are the length of
// the CameraInfo message; the Image message follows it.
#include "devices/dds/ros2_image.h"
#include "fuzz_input.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t info_size = std::min<std::size_t>(data[0] | (static_cast<std::size_t>(data[1]) << 8), size - 2);
  const std::size_t split = 2 + info_size;
  std::string error;
  const auto info = bath::decodeCameraInfo(data + 2, info_size, &error);
  if (!info && error.empty()) std::abort();
  const auto image = bath::decodeImage(data + split, size - split, &error);
  if (!image && error.empty()) std::abort();
  if (!info || !image) return 0;
  // Keep the undistortion map small: the fuzzer's sizes are arbitrary.
  if (static_cast<std::uint64_t>(info->width) * info->height > 1u << 16) return 0;
  bath::Ros2DepthConverter converter;
  if (!converter.setCameraInfo(*info, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  const bath::DepthFramePtr frame = converter.convert(image->view, bath::Clock::now(), 0, &error);
  if (!frame) {
    if (error.empty()) std::abort();
    return 0;
  }
  if (frame->depth_m.size() != static_cast<std::size_t>(frame->width()) * frame->height()) std::abort();
  for (float z : frame->depth_m)
    if (!std::isnan(z) && !(z > 0.0f && std::isfinite(z))) std::abort();
  return 0;
}
