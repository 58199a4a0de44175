// ROS 2 depth images and camera_info to frames (no DDS needed), the region outline the plan
// publisher sends as a Marker, and the RIHS01 type hashes against the values ROS 2 itself publishes.
#if BATH_HAVE_DDS

#include "devices/dds/ros2_image.h"
#include "devices/dds/ros2_plan_publisher.h"
#include "devices/dds/ros2_type_hash.h"
#include "engine/segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace bath {
namespace {

Ros2CameraInfo info(std::uint32_t w = 8, std::uint32_t h = 6) {
  Ros2CameraInfo c;
  c.frame_id = "cam";
  c.width = w;
  c.height = h;
  c.distortion_model = "plumb_bob";
  c.d = {0, 0, 0, 0, 0};
  c.k = {10.0, 0, 3.5, 0, 11.0, 2.5, 0, 0, 1};
  return c;
}

struct Image16 {
  std::vector<std::uint8_t> bytes;
  Ros2ImageView view;
};

// depth(u, v) = 1000 + 10 u + v millimetres.
Image16 image16(std::uint32_t w = 8, std::uint32_t h = 6, bool big_endian = false) {
  Image16 im;
  im.bytes.resize(static_cast<std::size_t>(w) * h * 2);
  for (std::uint32_t v = 0; v < h; ++v)
    for (std::uint32_t u = 0; u < w; ++u) {
      const auto mm = static_cast<std::uint16_t>(1000 + 10 * u + v);
      std::uint8_t* p = &im.bytes[(v * w + u) * 2];
      p[big_endian ? 1 : 0] = static_cast<std::uint8_t>(mm & 0xff);
      p[big_endian ? 0 : 1] = static_cast<std::uint8_t>(mm >> 8);
    }
  im.view.frame_id = "cam_optical";
  im.view.stamp = {12, 345};
  im.view.width = w;
  im.view.height = h;
  im.view.encoding = "16UC1";
  im.view.big_endian = big_endian;
  im.view.step = w * 2;
  im.view.data = im.bytes.data();
  im.view.data_size = im.bytes.size();
  return im;
}

TEST(Ros2Image, Converts16UC1MillimetresWithTheFrameIdAndStamp) {
  Ros2DepthConverter c;
  std::string error;
  ASSERT_TRUE(c.setCameraInfo(info(), &error)) << error;
  const Image16 im = image16();
  const DepthFramePtr f = c.convert(im.view, Clock::now(), 7, &error);
  ASSERT_TRUE(f) << error;
  EXPECT_FLOAT_EQ(f->at(3, 2), 1.032f);
  EXPECT_EQ(f->frame_id, "cam_optical");
  EXPECT_EQ(f->source_stamp_ns, 12000000345LL);
  EXPECT_EQ(f->sequence, 7u);
  EXPECT_DOUBLE_EQ(f->intrinsics.fy, 11.0);
  EXPECT_FALSE(c.undistorts());
}

TEST(Ros2Image, BigEndianImagesAndZeroDepthAreRead) {
  Ros2DepthConverter c;
  std::string error;
  ASSERT_TRUE(c.setCameraInfo(info(), &error));
  Image16 im = image16(8, 6, true);
  im.bytes[0] = im.bytes[1] = 0;  // pixel (0, 0): no return
  const DepthFramePtr f = c.convert(im.view, Clock::now(), 0, &error);
  ASSERT_TRUE(f) << error;
  EXPECT_FLOAT_EQ(f->at(7, 5), 1.075f);
  EXPECT_TRUE(std::isnan(f->at(0, 0)));
}

TEST(Ros2Image, Reads32FC1MetresAndTreatsNonPositiveAsNoReturn) {
  Ros2DepthConverter c;
  std::string error;
  ASSERT_TRUE(c.setCameraInfo(info(2, 1), &error));
  const float values[2] = {1.25f, -1.0f};
  Ros2ImageView v;
  v.width = 2;
  v.height = 1;
  v.encoding = "32FC1";
  v.step = 8;
  v.data = reinterpret_cast<const std::uint8_t*>(values);
  v.data_size = 8;
  const DepthFramePtr f = c.convert(v, Clock::now(), 0, &error);
  ASSERT_TRUE(f) << error;
  EXPECT_FLOAT_EQ(f->at(0, 0), 1.25f);
  EXPECT_TRUE(std::isnan(f->at(1, 0)));
}

TEST(Ros2Image, BadImagesGiveTheirMessageAndNoFrame) {
  Ros2DepthConverter c;
  std::string error;
  Image16 im = image16();
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error, "image without a usable camera_info: no intrinsics, no frames");
  ASSERT_TRUE(c.setCameraInfo(info(), &error));
  im.view.encoding = "bgr8";
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error,
            "image encoding \"bgr8\" is a colour image; bathassist reads depth only (16UC1 in mm or 32FC1 in m): "
            "give the depth topic, e.g. ros2:/camera/depth/image_rect_raw");
  im.view.encoding = "8UC3";
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error, "image encoding \"8UC3\" is not depth (16UC1 in mm or 32FC1 in m)");
  im = image16(8, 7);
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error, "image is 8x7 but camera_info describes 8x6");
  im = image16();
  im.view.step = 10;
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error, "image step 10 is shorter than a row of 16 bytes");
  im = image16();
  im.view.data_size -= 1;
  EXPECT_FALSE(c.convert(im.view, Clock::now(), 0, &error));
  EXPECT_EQ(error, "image data has 95 bytes, step x height is 96");
}

TEST(Ros2Image, BadCameraInfoIsRefusedAndDropsTheOldOne) {
  Ros2DepthConverter c;
  std::string error;
  ASSERT_TRUE(c.setCameraInfo(info(), &error));
  Ros2CameraInfo bad = info();
  bad.k[0] = 0.0;
  EXPECT_FALSE(c.setCameraInfo(bad, &error));
  EXPECT_EQ(error, "camera_info: K is not a camera matrix [fx 0 cx; 0 fy cy; 0 0 1]");
  EXPECT_FALSE(c.haveCameraInfo());
  bad = info();
  bad.distortion_model = "equidistant";
  bad.d = {0.1, 0, 0, 0};
  EXPECT_FALSE(c.setCameraInfo(bad, &error));
  EXPECT_EQ(error, "camera_info: distortion model \"equidistant\" is not supported (plumb_bob, rational_polynomial)");
  bad = info();
  bad.d = {0.1, 0.0};
  EXPECT_FALSE(c.setCameraInfo(bad, &error));
  EXPECT_EQ(error, "camera_info: plumb_bob needs 5 coefficients, got 2");
  bad = info();
  bad.distortion_model = "rational_polynomial";
  bad.d = {0.1, 0, 0, 0, 0};
  EXPECT_FALSE(c.setCameraInfo(bad, &error));
  EXPECT_EQ(error, "camera_info: rational_polynomial needs 8 coefficients, got 5");
  // Zero coefficients under any model name mean no distortion.
  bad = info();
  bad.distortion_model = "equidistant";
  bad.d = {0, 0, 0, 0};
  EXPECT_TRUE(c.setCameraInfo(bad, &error)) << error;
}

TEST(Ros2Image, BinningAndRoiScaleAndShiftTheIntrinsics) {
  Ros2DepthConverter c;
  std::string error;
  Ros2CameraInfo i = info(16, 12);
  i.k = {20.0, 0, 8.0, 0, 22.0, 6.0, 0, 0, 1};
  i.binning_x = i.binning_y = 2;
  i.roi_x = 2;
  i.roi_y = 0;
  i.roi_width = 12;
  i.roi_height = 12;
  ASSERT_TRUE(c.setCameraInfo(i, &error)) << error;
  EXPECT_EQ(c.intrinsics().width, 6);
  EXPECT_EQ(c.intrinsics().height, 6);
  EXPECT_DOUBLE_EQ(c.intrinsics().fx, 10.0);
  EXPECT_DOUBLE_EQ(c.intrinsics().cx, 3.0);
  EXPECT_DOUBLE_EQ(c.intrinsics().cy, 3.0);
}

// Rectified pixel (u, v) samples the raw image where the model puts that ray; with the pattern
// depth = 1000 + 10 u + v mm the depth says which raw pixel was taken.
void expectUndistortion(const std::string& model, const std::vector<double>& d) {
  Ros2DepthConverter c;
  std::string error;
  Ros2CameraInfo i = info(40, 30);
  i.k = {40.0, 0, 19.5, 0, 40.0, 14.5, 0, 0, 1};
  i.distortion_model = model;
  i.d = d;
  ASSERT_TRUE(c.setCameraInfo(i, &error)) << error;
  EXPECT_TRUE(c.undistorts());
  const Image16 im = image16(40, 30);
  const DepthFramePtr f = c.convert(im.view, Clock::now(), 0, &error);
  ASSERT_TRUE(f) << error;
  for (int v = 0; v < 30; v += 3)
    for (int u = 0; u < 40; u += 3) {
      const double x = (u - 19.5) / 40.0, y = (v - 14.5) / 40.0, r2 = x * x + y * y;
      const double k4 = d.size() > 5 ? d[5] : 0.0, k5 = d.size() > 6 ? d[6] : 0.0, k6 = d.size() > 7 ? d[7] : 0.0;
      const double radial =
          (1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2) / (1 + k4 * r2 + k5 * r2 * r2 + k6 * r2 * r2 * r2);
      const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
      const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
      const long su = std::lround(xd * 40.0 + 19.5), sv = std::lround(yd * 40.0 + 14.5);
      if (su < 0 || sv < 0 || su >= 40 || sv >= 30) {
        EXPECT_TRUE(std::isnan(f->at(u, v)));
      } else {
        EXPECT_NEAR(f->at(u, v), (1000.0 + 10.0 * su + sv) * 1e-3, 1e-6) << u << "," << v;
      }
    }
}

TEST(Ros2Image, PlumbBobIsUndistorted) { expectUndistortion("plumb_bob", {0.3, -0.1, 0.01, -0.005, 0.02}); }
TEST(Ros2Image, RationalPolynomialIsUndistorted) {
  expectUndistortion("rational_polynomial", {0.3, -0.1, 0.01, -0.005, 0.02, 0.1, 0.01, 0.001});
}

TEST(Ros2Image, CameraInfoTopicIsTheSibling) {
  EXPECT_EQ(cameraInfoTopicFor("/camera/depth/image_rect_raw"), "/camera/depth/camera_info");
  EXPECT_EQ(cameraInfoTopicFor("/depth/image_raw"), "/depth/camera_info");
}

// Little-endian XCDR1 writer for the decode tests.
struct Cdr {
  std::vector<std::uint8_t> b{0x00, 0x01, 0x00, 0x00};
  void align(std::size_t n) {
    while ((b.size() - 4) % n) b.push_back(0);
  }
  template <typename T>
  void put(T v) {
    align(sizeof(T));
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
};

TEST(Ros2Image, DecodesSerializedImageAndCameraInfo) {
  Cdr img;
  img.put<std::int32_t>(5);
  img.put<std::uint32_t>(6);
  img.str("cam");
  img.put<std::uint32_t>(1);  // height
  img.put<std::uint32_t>(2);  // width
  img.str("16UC1");
  img.put<std::uint8_t>(0);
  img.put<std::uint32_t>(4);
  img.put<std::uint32_t>(4);
  for (std::uint8_t x : {0xe8, 0x03, 0xd0, 0x07}) img.put<std::uint8_t>(x);  // 1000 mm, 2000 mm
  std::string error;
  auto image = decodeImage(img.b.data(), img.b.size(), &error);
  ASSERT_TRUE(image) << error;
  EXPECT_EQ(image->view.encoding, "16UC1");
  EXPECT_EQ(image->view.stamp.ns(), 5000000006LL);

  Cdr ci;
  ci.put<std::int32_t>(5);
  ci.put<std::uint32_t>(6);
  ci.str("cam");
  ci.put<std::uint32_t>(1);
  ci.put<std::uint32_t>(2);
  ci.str("plumb_bob");
  ci.put<std::uint32_t>(0);  // d: empty
  const double k[9] = {2, 0, 0.5, 0, 2, 0, 0, 0, 1};
  for (double x : k) ci.put<double>(x);
  for (int i = 0; i < 21; ++i) ci.put<double>(0.0);  // r, p
  for (int i = 0; i < 6; ++i) ci.put<std::uint32_t>(0);  // binning, roi
  ci.put<std::uint8_t>(0);
  auto c = decodeCameraInfo(ci.b.data(), ci.b.size(), &error);
  ASSERT_TRUE(c) << error;
  Ros2DepthConverter conv;
  ASSERT_TRUE(conv.setCameraInfo(*c, &error)) << error;
  const DepthFramePtr f = conv.convert(image->view, Clock::now(), 0, &error);
  ASSERT_TRUE(f) << error;
  EXPECT_FLOAT_EQ(f->at(1, 0), 2.0f);

  // Truncated: refused by the validation, not read past its end.
  EXPECT_FALSE(decodeCameraInfo(ci.b.data(), ci.b.size() - 30, &error));
  EXPECT_EQ(error, "sensor_msgs/CameraInfo: malformed");
  img.b[1] = 0x07;
  EXPECT_FALSE(decodeImage(img.b.data(), img.b.size(), &error));
  EXPECT_EQ(error, "sensor_msgs/Image: not XCDR1 (unknown encapsulation identifier)");
}

TEST(Ros2TypeHash, Sha256OfTheStandardVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

// The values ROS 2 (Iron and later) announces, e.g. `ros2 topic info -v` for a talker's chatter.
TEST(Ros2TypeHash, MatchesThePublishedHashes) {
  const std::pair<const char*, const char*> known[] = {
      {"std_msgs/msg/String", "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"},
      {"std_msgs/msg/Header", "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"},
      {"builtin_interfaces/msg/Time", "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
      {"sensor_msgs/msg/Image", "RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47"},
      {"sensor_msgs/msg/CameraInfo", "RIHS01_b3dfd68ff46c9d56c80fd3bd4ed22c7a4ddce8c8348f2f59c299e73118e7e275"},
      {"sensor_msgs/msg/RegionOfInterest", "RIHS01_ad16bcba5f9131dcdba6fbded19f726f5440e3c513b4fb586dd3027eeed8abb1"},
      {"geometry_msgs/msg/PoseStamped", "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8"},
      {"geometry_msgs/msg/PoseArray", "RIHS01_af0cc36d190e104d546d168d6b39df04fa4b4ccecf59cb4c9ed328d3d5004aa0"},
      {"geometry_msgs/msg/TransformStamped", "RIHS01_0a241f87d04668d94099cbb5ba11691d5ad32c2f29682e4eb5653424bd275206"},
      {"nav_msgs/msg/Path", "RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b"},
  };
  for (const auto& [type, hash] : known) EXPECT_EQ(ros2TypeHash(type), hash) << type;
  // Jazzy's Marker (texture and mesh-file fields) hashes as published; Humble's layout differs.
  EXPECT_EQ(ros2TypeHash("visualization_msgs/msg/Marker", Ros2Layout::Jazzy),
            "RIHS01_45b13ccf791f225962bf74e746f9644518855d783a6f42ba0cc14fde2b4f3ce0");
  EXPECT_NE(ros2TypeHash("visualization_msgs/msg/Marker"), ros2TypeHash("visualization_msgs/msg/Marker", Ros2Layout::Jazzy));
  EXPECT_EQ(ros2TypeHash("no_msgs/msg/Nothing"), "");
  EXPECT_EQ(ros2TypeHashUserData("std_msgs/msg/String"),
            "typehash=RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18;");
}

TEST(Ros2TypeHash, TheHashedTextIsTheCanonicalJson) {
  EXPECT_EQ(ros2TypeDescriptionJson("std_msgs/msg/String"),
            "{\"type_description\": {\"type_name\": \"std_msgs/msg/String\", \"fields\": [{\"name\": \"data\", "
            "\"type\": {\"type_id\": 17, \"capacity\": 0, \"string_capacity\": 0, \"nested_type_name\": \"\"}}]}, "
            "\"referenced_type_descriptions\": []}");
}

// The outline of a region: each sampled row's first and last pixel, down the left and up the right.
TEST(Ros2RegionOutline, FollowsTheRowExtentsOfTheRegionAndCloses) {
  DepthFrame f;
  f.intrinsics = {40, 30, 50.0, 50.0, 19.5, 14.5};
  f.depth_m.assign(40 * 30, 1.0f);
  // A region that narrows towards the bottom: row v spans u = 5 + v/2 .. 30 - v/2, rows 4..20.
  Segmentation seg;
  seg.width = 40;
  seg.height = 30;
  seg.mask.assign(40 * 30, 0);
  for (int v = 4; v <= 20; ++v)
    for (int u = 5 + v / 2; u <= 30 - v / 2; ++u) seg.mask[static_cast<std::size_t>(v) * 40 + u] = 1;
  f.depth_m[static_cast<std::size_t>(8) * 40 + 9] = DepthFrame::kNoReturn;  // row 8's first pixel has no depth
  seg.bbox = {7, 28, 4, 20};
  seg.status = RegionStatus::Valid;
  const std::vector<Eigen::Vector3d> outline = regionOutline(seg, f, 4);
  // Rows 4, 8, 12, 16, 20: five down the left, five up the right, and back to the start.
  ASSERT_EQ(outline.size(), 11u);
  EXPECT_TRUE(outline.front().isApprox(f.intrinsics.backProject(7, 4, 1.0)));
  EXPECT_TRUE(outline[1].isApprox(f.intrinsics.backProject(10, 8, 1.0)));  // 9 has no depth
  EXPECT_TRUE(outline[4].isApprox(f.intrinsics.backProject(15, 20, 1.0)));
  EXPECT_TRUE(outline[5].isApprox(f.intrinsics.backProject(20, 20, 1.0)));
  EXPECT_TRUE(outline[9].isApprox(f.intrinsics.backProject(28, 4, 1.0)));
  EXPECT_TRUE(outline.back().isApprox(outline.front()));
  // A step past the height still takes the first and the last row.
  EXPECT_EQ(regionOutline(seg, f, 100).size(), 5u);
  // No valid region, or a frame of another size: no outline.
  seg.status = RegionStatus::TooSmall;
  EXPECT_TRUE(regionOutline(seg, f, 4).empty());
  seg.status = RegionStatus::Valid;
  f.intrinsics.width = 39;
  EXPECT_TRUE(regionOutline(seg, f, 4).empty());
}

TEST(Ros2TypeHash, TheLayoutFollowsRosDistro) {
  EXPECT_EQ(ros2LayoutFor(nullptr), Ros2Layout::Humble);
  EXPECT_EQ(ros2LayoutFor(""), Ros2Layout::Humble);
  EXPECT_EQ(ros2LayoutFor("humble"), Ros2Layout::Humble);
  EXPECT_EQ(ros2LayoutFor("foxy"), Ros2Layout::Humble);
  EXPECT_EQ(ros2LayoutFor("iron"), Ros2Layout::Jazzy);
  EXPECT_EQ(ros2LayoutFor("jazzy"), Ros2Layout::Jazzy);
  EXPECT_EQ(ros2LayoutFor("rolling"), Ros2Layout::Jazzy);
}

}  // namespace
}  // namespace bath

#endif
