// The simulated camera's speed-ups keep its pictures: the noise model and the renderer give, bit for
// bit, what they gave before they were made faster (a fingerprint of each output, taken with the
// earlier code on the same inputs), so the figures measured on sim:* scenes stay comparable.
#include "devices/back_scene.h"
#include "devices/box_scene.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/simulated_camera.h"
#include "engine/segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

using namespace bath;

namespace {

// FNV-1a over the bit patterns (every NaN of the renderer and the model is the same quiet NaN).
std::uint64_t fingerprint(const float* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &data[i], sizeof bits);
    if (std::isnan(data[i])) bits = 0x7fc00000u;
    for (int b = 0; b < 4; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  return h;
}

std::uint64_t fingerprint(const std::vector<float>& v) { return fingerprint(v.data(), v.size()); }

std::uint64_t fingerprint(const std::vector<Eigen::Vector3f>& v) {
  std::uint64_t h = 1469598103934665603ull;
  for (const Eigen::Vector3f& n : v) h = fingerprint(n.data(), 3, h);
  return h;
}

// A clean image with every case the model tells apart: a tilted plane (incidence from head-on to
// grazing across the image), a step and a hole (depth edges), pixels too near and too far.
void cleanScene(const Intrinsics& k, std::vector<float>* depth, std::vector<Eigen::Vector3f>* normals) {
  const auto n = static_cast<std::size_t>(k.width) * k.height;
  depth->assign(n, std::numeric_limits<float>::quiet_NaN());
  normals->assign(n, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float t = static_cast<float>(u) / static_cast<float>(k.width);
      if (v > 400 || (u > 100 && u < 120 && v > 100 && v < 140)) continue;  // a hole and a missing strip
      float z = 0.8f + 1.6f * t + (v > 212 ? 0.1f : 0.0f);                   // a step across the middle
      if (v < 12) z = 0.3f;                                                   // nearer than the sensor sees
      if (v > 390) z = 5.0f;                                                  // farther
      (*depth)[i] = z;
      const float tilt = 1.5f * t;  // 0 .. 86 degrees from the viewing axis
      (*normals)[i] = Eigen::Vector3f(std::sin(tilt), 0.0f, -std::cos(tilt));
    }
}

}  // namespace

TEST(SimCameraEquality, noise_model_output_is_bit_for_bit_what_it_was) {
  const Intrinsics k = Intrinsics::kinectV2();
  std::vector<float> depth, out;
  std::vector<Eigen::Vector3f> normals;
  cleanScene(k, &depth, &normals);
  KinectNoiseModel model(7);
  model.apply(k, depth, normals, &out);
  const std::uint64_t first = fingerprint(out);
  model.apply(k, depth, normals, &out);  // the generator goes on: a second, different picture
  const std::uint64_t second = fingerprint(out);
  EXPECT_NE(first, second);
  EXPECT_EQ(first, 0x7d6838e7ec92e929ull) << std::hex << first;
  EXPECT_EQ(second, 0xcf020779c092b803ull) << std::hex << second;
}

TEST(SimCameraEquality, rendered_depth_and_normals_are_bit_for_bit_what_they_were) {
  DepthRenderer r(Intrinsics::kinectV2());
  BoxScene(BoxMotion::Moving).render(1.7, r, nullptr);
  EXPECT_EQ(fingerprint(r.depth_m()), 0xdfd07d5837d8106ull) << std::hex << fingerprint(r.depth_m());
  EXPECT_EQ(fingerprint(r.normals()), 0xf3c5fba074278d43ull) << std::hex << fingerprint(r.normals());
  std::string error;
  auto back = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(back) << error;
  r.clear();
  back->render(2.3, r, nullptr);
  EXPECT_EQ(fingerprint(r.depth_m()), 0x58b6c1b4d18cb673ull) << std::hex << fingerprint(r.depth_m());
  EXPECT_EQ(fingerprint(r.normals()), 0xa39642c2cfe80a2ull) << std::hex << fingerprint(r.normals());
  // Drawing the same scene again after a clear gives the same picture (nothing left over).
  r.clear();
  back->render(2.3, r, nullptr);
  EXPECT_EQ(fingerprint(r.depth_m()), 0x58b6c1b4d18cb673ull) << std::hex << fingerprint(r.depth_m());
}

TEST(SimCameraEquality, simulated_back_frames_are_bit_for_bit_what_they_were) {
  std::string error;
  auto back = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(back) << error;
  SimulatedCamera camera(std::move(back), 30.0, 3);
  std::uint64_t h = 0;
  for (std::uint64_t s = 0; s < 3; ++s) h ^= fingerprint(camera.renderFrame(s * 17)->depth_m) + s;
  EXPECT_EQ(h, 0x93c92f9bc7feccb7ull) << std::hex << h;
}

TEST(SimCameraEquality, back_preset_masks_on_simulated_frames_are_what_they_were) {
  std::string error;
  auto back = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(back) << error;
  SimulatedCamera camera(std::move(back), 30.0, 5);
  RegionSpec spec;
  spec.kind = RegionKind::BackPreset;
  Segmenter segmenter(spec);
  std::uint64_t h = 1469598103934665603ull;
  int valid = 0;
  for (std::uint64_t s = 0; s < 6; ++s) {
    const Segmentation& seg = segmenter.run(*camera.renderFrame(s * 11));
    valid += seg.valid() ? 1 : 0;
    for (std::uint8_t m : seg.mask) {
      h ^= m;
      h *= 1099511628211ull;
    }
    h ^= static_cast<std::uint64_t>(seg.pixel_count);
  }
  EXPECT_EQ(valid, 6);
  // Changed on purpose when the back preset began to leave the upper arms out at the shoulders.
  EXPECT_EQ(h, 0x7cd081a74fb22339ull) << std::hex << h;
}
