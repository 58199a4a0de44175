// The truth under a tool over a sponge-sized patch (engine/frame_truth_probe.h): on a faceted
// surface the single pixel's normal is its facet's, the patch's is the surface's; pixels of another
// surface (behind an edge) do not count.
#include "engine/frame_truth_probe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace bath {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A plane at 1 m facing the camera whose per-pixel normals are facets tilted ±12° about y in
// alternate pixel columns, as a coarse mesh's seen closer; optionally a steep surface 0.5 m behind
// from 4 pixels right of the centre on.
DepthFramePtr facetedFrame(bool wall_on_right) {
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = {256, 192, 240.0, 240.0, 128.0, 96.0};
  const std::size_t n = 256 * 192;
  frame->depth_m.assign(n, 1.0f);
  auto truth = std::make_shared<FrameTruth>();
  truth->normals.resize(n);
  truth->depth_m.assign(n, 1.0f);
  const float s = static_cast<float>(std::sin(12.0 * kDeg)), c = static_cast<float>(std::cos(12.0 * kDeg));
  for (int v = 0; v < 192; ++v)
    for (int u = 0; u < 256; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * 256 + static_cast<std::size_t>(u);
      truth->normals[i] = Eigen::Vector3f(u % 2 ? s : -s, 0.0f, -c);
      if (wall_on_right && u >= 132) {
        truth->normals[i] = Eigen::Vector3f(0.8f, 0.0f, -0.6f);  // a steep surface 0.5 m behind
        truth->depth_m[i] = 1.5f;
      }
    }
  frame->truth = truth;
  return frame;
}

Pose toolAbove(double x_m) {
  Pose p;
  p.position = Eigen::Vector3d(x_m, 0.0, 0.8);
  p.orientation = Eigen::Quaterniond::Identity();  // the tool's z axis along the camera's: at the plane
  return p;
}

double tiltDeg(const Eigen::Vector3d& n) { return std::acos(std::min(1.0, -n.z())) / kDeg; }

TEST(TruthPatch, APatchAveragesTheFacetsThatOnePixelCannot) {
  const auto frame = facetedFrame(false);
  const auto pixel = truthUnderTool(*frame, toolAbove(0.0), 0.2, Eigen::Isometry3d::Identity());
  const auto patch = truthUnderTool(*frame, toolAbove(0.0), 0.2, Eigen::Isometry3d::Identity(), 0.03);
  ASSERT_TRUE(pixel && patch);
  EXPECT_NEAR(tiltDeg(pixel->normal), 12.0, 0.01);  // the facet's
  EXPECT_LT(tiltDeg(patch->normal), 1.0);           // the plane's, up to the facets left uneven at the disc's rim
  ASSERT_TRUE(patch->point);
  EXPECT_NEAR(patch->point->z(), 1.0, 1e-6);
}

TEST(TruthPatch, PixelsOfAnotherSurfaceBehindAnEdgeDoNotCount) {
  const auto frame = facetedFrame(true);
  // The disc of 3 cm (7 pixels) reaches past u = 132, where the steep surface lies 0.5 m behind.
  const auto patch = truthUnderTool(*frame, toolAbove(0.0), 0.2, Eigen::Isometry3d::Identity(), 0.03);
  ASSERT_TRUE(patch);
  EXPECT_LT(tiltDeg(patch->normal), 1.5);  // its 53° would drag the mean far off
}

TEST(TruthPatch, WithoutNoiseFreeDepthThePixelsNormalStays) {
  auto frame = std::const_pointer_cast<DepthFrame>(facetedFrame(false));
  auto truth = std::make_shared<FrameTruth>(*frame->truth);
  truth->depth_m.clear();
  frame->truth = truth;
  const auto patch = truthUnderTool(*frame, toolAbove(0.0), 0.2, Eigen::Isometry3d::Identity(), 0.03);
  ASSERT_TRUE(patch);
  EXPECT_NEAR(tiltDeg(patch->normal), 12.0, 0.01);
  EXPECT_FALSE(patch->point);
}

}  // namespace
}  // namespace bath
