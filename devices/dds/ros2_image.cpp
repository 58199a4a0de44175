#include "devices/dds/ros2_image.h"

#include "devices/dds/ros2_samples.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace bath {
namespace {

std::string sizeText(std::uint32_t w, std::uint32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

// Distorts normalised image coordinates with OpenCV's coefficient order, which is what
// CameraInfo.d holds: k1 k2 p1 p2 k3 [k4 k5 k6]; k4..k6 form the rational denominator.
void distort(const std::vector<double>& d, double x, double y, double* xd, double* yd) {
  auto at = [&](std::size_t i) { return i < d.size() ? d[i] : 0.0; };
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double num = 1.0 + at(0) * r2 + at(1) * r4 + at(4) * r6;
  const double den = 1.0 + at(5) * r2 + at(6) * r4 + at(7) * r6;
  const double radial = num / den;
  const double p1 = at(2), p2 = at(3);
  *xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  *yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
}

bool isColourEncoding(const std::string& e) {
  for (const char* colour : {"rgb8", "bgr8", "rgba8", "bgra8", "rgb16", "bgr16", "rgba16", "bgra16", "mono8", "mono16",
                             "yuv422", "yuv422_yuy2", "bayer_rggb8", "bayer_bggr8", "bayer_gbrg8", "bayer_grbg8"})
    if (e == colour) return true;
  return false;
}

}  // namespace

bool Ros2DepthConverter::setCameraInfo(const Ros2CameraInfo& info, std::string* error) {
  auto fail = [&](const std::string& why) {
    have_info_ = false;
    map_.clear();
    if (error) *error = "camera_info: " + why;
    return false;
  };
  if (info.width == 0 || info.height == 0) return fail("zero image size " + sizeText(info.width, info.height));
  const std::uint32_t bx = info.binning_x > 1 ? info.binning_x : 1;  // 0 and 1 both mean no binning
  const std::uint32_t by = info.binning_y > 1 ? info.binning_y : 1;
  const bool full_roi = info.roi_width == 0 || info.roi_height == 0;
  const std::uint32_t roi_w = full_roi ? info.width : info.roi_width;
  const std::uint32_t roi_h = full_roi ? info.height : info.roi_height;
  const std::uint32_t roi_x = full_roi ? 0 : info.roi_x, roi_y = full_roi ? 0 : info.roi_y;
  if (static_cast<std::uint64_t>(roi_x) + roi_w > info.width || static_cast<std::uint64_t>(roi_y) + roi_h > info.height)
    return fail("region of interest outside the " + sizeText(info.width, info.height) + " sensor");
  const auto& k = info.k;
  for (double v : k)
    if (!std::isfinite(v)) return fail("K is not finite");
  if (!(k[0] > 0.0) || !(k[4] > 0.0) || k[1] != 0.0 || k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || k[8] != 1.0)
    return fail("K is not a camera matrix [fx 0 cx; 0 fy cy; 0 0 1]");
  for (double v : info.d)
    if (!std::isfinite(v)) return fail("distortion coefficients are not finite");
  bool zero_distortion = true;
  for (double v : info.d) zero_distortion = zero_distortion && v == 0.0;
  const std::string& model = info.distortion_model;
  if (!zero_distortion) {
    if (model == "plumb_bob") {
      if (info.d.size() != 5) return fail("plumb_bob needs 5 coefficients, got " + std::to_string(info.d.size()));
    } else if (model == "rational_polynomial") {
      if (info.d.size() != 8)
        return fail("rational_polynomial needs 8 coefficients, got " + std::to_string(info.d.size()));
    } else {
      return fail("distortion model \"" + model + "\" is not supported (plumb_bob, rational_polynomial)");
    }
  }
  // The image described is the ROI, binned: K shifts by the ROI origin and scales with binning
  // (as image_geometry does).
  Intrinsics in;
  in.width = static_cast<int>(roi_w / bx);
  in.height = static_cast<int>(roi_h / by);
  in.fx = k[0] / bx;
  in.fy = k[4] / by;
  in.cx = (k[2] - roi_x) / bx;
  in.cy = (k[5] - roi_y) / by;
  if (!in.plausible() || in.width > 16384 || in.height > 16384)
    return fail("implausible image size " + sizeText(static_cast<std::uint32_t>(in.width), static_cast<std::uint32_t>(in.height)));
  map_.clear();
  if (!zero_distortion) {
    // The rectified pixel (u, v) looks along the ray the raw image saw at its distorted position;
    // nearest neighbour, because averaging depths across an edge invents surfaces.
    map_.assign(static_cast<std::size_t>(in.width) * in.height, -1);
    for (int v = 0; v < in.height; ++v)
      for (int u = 0; u < in.width; ++u) {
        double xd = 0.0, yd = 0.0;
        distort(info.d, (u - in.cx) / in.fx, (v - in.cy) / in.fy, &xd, &yd);
        const long su = std::lround(xd * in.fx + in.cx), sv = std::lround(yd * in.fy + in.cy);
        if (su >= 0 && sv >= 0 && su < in.width && sv < in.height)
          map_[static_cast<std::size_t>(v) * in.width + u] = static_cast<std::int32_t>(sv * in.width + su);
      }
  }
  intrinsics_ = in;
  info_frame_id_ = info.frame_id;
  have_info_ = true;
  return true;
}

DepthFramePtr Ros2DepthConverter::convert(const Ros2ImageView& image, Clock::time_point arrival,
                                          std::uint64_t sequence, std::string* error) const {
  auto fail = [&](const std::string& why) -> DepthFramePtr {
    if (error) *error = why;
    return nullptr;
  };
  if (!have_info_) return fail("image without a usable camera_info: no intrinsics, no frames");
  int bytes_per_px = 0;
  if (image.encoding == "16UC1") bytes_per_px = 2;
  else if (image.encoding == "32FC1") bytes_per_px = 4;
  else if (isColourEncoding(image.encoding))
    // Frames carry depth only (engine/depth_frame.h has no colour channel): a colour stream is
    // refused by name rather than read and thrown away.
    return fail("image encoding \"" + image.encoding +
                "\" is a colour image; bathassist reads depth only (16UC1 in mm or 32FC1 in m): give the "
                "depth topic, e.g. ros2:/camera/depth/image_rect_raw");
  else
    return fail("image encoding \"" + image.encoding + "\" is not depth (16UC1 in mm or 32FC1 in m)");
  const auto w = static_cast<std::uint32_t>(intrinsics_.width), h = static_cast<std::uint32_t>(intrinsics_.height);
  if (image.width != w || image.height != h)
    return fail("image is " + sizeText(image.width, image.height) + " but camera_info describes " + sizeText(w, h));
  if (static_cast<std::uint64_t>(image.step) < static_cast<std::uint64_t>(w) * bytes_per_px)
    return fail("image step " + std::to_string(image.step) + " is shorter than a row of " +
                std::to_string(w * static_cast<std::uint32_t>(bytes_per_px)) + " bytes");
  if (image.data == nullptr || static_cast<std::uint64_t>(image.data_size) < static_cast<std::uint64_t>(image.step) * h)
    return fail("image data has " + std::to_string(image.data_size) + " bytes, step x height is " +
                std::to_string(static_cast<std::uint64_t>(image.step) * h));
  const bool swap = image.big_endian != (DDSRT_ENDIAN == DDSRT_BIG_ENDIAN);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<float> raw(n);
  for (std::uint32_t v = 0; v < h; ++v) {
    const std::uint8_t* row = image.data + static_cast<std::size_t>(v) * image.step;
    for (std::uint32_t u = 0; u < w; ++u) {
      float z = DepthFrame::kNoReturn;
      if (bytes_per_px == 2) {
        std::uint16_t mm = 0;
        std::memcpy(&mm, row + u * 2, 2);
        if (swap) mm = static_cast<std::uint16_t>((mm >> 8) | (mm << 8));
        if (mm != 0) z = static_cast<float>(mm) * 1e-3f;
      } else {
        std::uint32_t bits = 0;
        std::memcpy(&bits, row + u * 4, 4);
        if (swap) bits = __builtin_bswap32(bits);
        float m = 0.0f;
        std::memcpy(&m, &bits, 4);
        if (std::isfinite(m) && m > 0.0f) z = m;
      }
      raw[static_cast<std::size_t>(v) * w + u] = z;
    }
  }
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  if (map_.empty()) {
    frame->depth_m = std::move(raw);
  } else {
    frame->depth_m.resize(n);
    for (std::size_t i = 0; i < n; ++i) frame->depth_m[i] = map_[i] < 0 ? DepthFrame::kNoReturn : raw[static_cast<std::size_t>(map_[i])];
  }
  frame->stamp = arrival;
  frame->sequence = sequence;
  frame->frame_id = image.frame_id.empty() ? info_frame_id_ : image.frame_id;
  frame->source_stamp_ns = image.stamp.ns();
  return frame;
}

std::string cameraInfoTopicFor(const std::string& image_topic) {
  const std::size_t slash = image_topic.rfind('/');
  return (slash == std::string::npos ? std::string() : image_topic.substr(0, slash + 1)) + "camera_info";
}

namespace ros2 {

bool decodeSerialized(const std::uint8_t* data, std::size_t size, const std::uint32_t* ops, void* sample,
                      std::string* why) {
  auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  // Encapsulation identifier (big-endian on the wire): 0x0000 CDR_BE, 0x0001 CDR_LE; then 2 option bytes.
  if (size < 4) return fail("shorter than the 4-byte encapsulation header");
  if (size - 4 > 0x7fffffffu) return fail("implausibly large message");
  const unsigned id = (static_cast<unsigned>(data[0]) << 8) | data[1];
  if (id != 0x0000 && id != 0x0001) return fail("not XCDR1 (unknown encapsulation identifier)");
  const bool little_endian = id == 0x0001;
  const bool bswap = little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  // normalize() byte-swaps in place and reads 8-byte values: a private, aligned copy.
  std::vector<std::uint64_t> aligned((size - 4 + 7) / 8 + 1, 0);
  std::memcpy(aligned.data(), data + 4, size - 4);
  auto* payload = reinterpret_cast<char*>(aligned.data());
  const auto payload_size = static_cast<std::uint32_t>(size - 4);
  std::uint32_t offset = 0;
  if (!dds_stream_normalize_data(payload, &offset, payload_size, bswap, DDS_DATA_REPRESENTATION_XCDR1, ops))
    return fail("malformed");
  dds_istream_t is;
  dds_istream_init(&is, payload_size, payload, DDS_DATA_REPRESENTATION_XCDR1);
  dds_stream_read(&is, static_cast<char*>(sample), ops);
  dds_istream_fini(&is);
  return true;
}

}  // namespace ros2

std::optional<Ros2ImageOwned> decodeImage(const std::uint8_t* data, std::size_t size, std::string* error) {
  const std::uint32_t* ops = sensor_msgs_msg_dds__Image__desc.m_ops;
  sensor_msgs_msg_dds__Image_ msg{};
  std::string why;
  if (!ros2::decodeSerialized(data, size, ops, &msg, &why)) {
    if (error) *error = "sensor_msgs/Image: " + why;
    return std::nullopt;
  }
  Ros2ImageOwned out;
  out.view = ros2::imageView(msg);
  out.bytes.assign(msg.data._buffer, msg.data._buffer + msg.data._length);
  out.view.data = out.bytes.data();
  dds_stream_free_sample(&msg, ops);
  return out;
}

std::optional<Ros2CameraInfo> decodeCameraInfo(const std::uint8_t* data, std::size_t size, std::string* error) {
  const std::uint32_t* ops = sensor_msgs_msg_dds__CameraInfo__desc.m_ops;
  sensor_msgs_msg_dds__CameraInfo_ msg{};
  std::string why;
  if (!ros2::decodeSerialized(data, size, ops, &msg, &why)) {
    if (error) *error = "sensor_msgs/CameraInfo: " + why;
    return std::nullopt;
  }
  Ros2CameraInfo info = ros2::cameraInfo(msg);
  dds_stream_free_sample(&msg, ops);
  return info;
}

}  // namespace bath
