// Generated ROS 2 samples (idlc C types) to the plain structs of ros2_image.h, and the generic
// decoding of a serialized sample. Private to devices/dds (the generated header lives there).
#pragma once

#include "devices/dds/ros2_image.h"
#include "ros2_msgs.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace bath::ros2 {

inline Ros2ImageView imageView(const sensor_msgs_msg_dds__Image_& m) {
  Ros2ImageView v;
  v.stamp = {m.header.stamp.sec, m.header.stamp.nanosec};
  v.frame_id = m.header.frame_id ? m.header.frame_id : "";
  v.width = m.width;
  v.height = m.height;
  v.encoding = m.encoding ? m.encoding : "";
  v.big_endian = m.is_bigendian != 0;
  v.step = m.step;
  v.data = m.data._buffer;
  v.data_size = m.data._length;
  return v;
}

inline Ros2CameraInfo cameraInfo(const sensor_msgs_msg_dds__CameraInfo_& m) {
  Ros2CameraInfo c;
  c.stamp = {m.header.stamp.sec, m.header.stamp.nanosec};
  c.frame_id = m.header.frame_id ? m.header.frame_id : "";
  c.width = m.width;
  c.height = m.height;
  c.distortion_model = m.distortion_model ? m.distortion_model : "";
  c.d.assign(m.d._buffer, m.d._buffer + m.d._length);
  for (int i = 0; i < 9; ++i) c.k[static_cast<std::size_t>(i)] = m.k[i];
  c.binning_x = m.binning_x;
  c.binning_y = m.binning_y;
  c.roi_x = m.roi.x_offset;
  c.roi_y = m.roi.y_offset;
  c.roi_width = m.roi.width;
  c.roi_height = m.roi.height;
  return c;
}

// A ROS 2 stamp now: system-clock time, as ROS 2 nodes stamp (MoveIt Servo halts on stale stamps).
inline void stampNow(builtin_interfaces_msg_dds__Time_* stamp) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch()).count();
  stamp->sec = static_cast<int32_t>(ns / 1000000000LL);
  stamp->nanosec = static_cast<uint32_t>(ns % 1000000000LL);
}

// Decodes a serialized sample (encapsulation header + XCDR1) of the type described by `ops` into
// *sample (zero-initialised by the caller; free it with dds_stream_free_sample). false and a
// reason when it is not well-formed.
bool decodeSerialized(const std::uint8_t* data, std::size_t size, const std::uint32_t* ops, void* sample,
                      std::string* why);

}  // namespace bath::ros2
