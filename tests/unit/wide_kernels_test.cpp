// The AVX2/FMA variants of the perception loops give what the portable four-lane loops give: the
// same masks bit for bit, and the same poses up to float rounding.
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/simd_lanes.h"
#include "engine/synthetic_box_scene.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>
#include <random>

namespace bath {
namespace {

bool cpuRunsWideKernels() {
#if defined(__x86_64__)
  return simd::cpuHasAvx2Fma();
#else
  return false;
#endif
}

// A turned box with Kinect v2 noise, as in the bench.
DepthFrame turnedBox(int i, std::mt19937& rng) {
  SyntheticBoxScene scene;
  scene.half_extents_m = {0.25, 0.30, 0.10};
  const double phase = 2.0 * std::numbers::pi * i / 8;
  scene.box_pose = Eigen::Translation3d(0.03 * std::sin(phase), 0.0, 1.1) *
                   Eigen::AngleAxisd(0.25 * std::sin(phase), Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(0.15 * std::cos(phase), Eigen::Vector3d::UnitZ());
  return renderSyntheticBoxScene(scene, rng);
}

PathFitterConfig boxConfig(bool wide) {
  PathFitterConfig config;
  config.region.kind = RegionKind::Box;
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  config.segmenter.use_avx2 = wide;
  config.pose.use_avx2 = wide;
  return config;
}

TEST(WideKernels, BoxFilterAndEdgeMaskAreBitIdentical) {
  if (!cpuRunsWideKernels()) GTEST_SKIP() << "this CPU has no AVX2/FMA: only the portable loops run";
  std::mt19937 rng(11);
  for (int i = 0; i < 4; ++i) {
    DepthFrame frame = turnedBox(i, rng);
    // Odd-sized holes so that rows end inside and outside an eight-pixel step.
    test::fillRect(&frame, 201, 150, 213, 157, DepthFrame::kNoReturn);
    Segmenter wide(boxConfig(true).region, boxConfig(true).segmenter);
    Segmenter portable(boxConfig(false).region, boxConfig(false).segmenter);
    const Segmentation& a = wide.run(frame);
    const Segmentation& b = portable.run(frame);
    ASSERT_TRUE(a.valid()) << a.reason;
    EXPECT_EQ(a.mask, b.mask);
    EXPECT_EQ(a.pixel_count, b.pixel_count);
    SurfacePoseConfig wide_pose, portable_pose;
    portable_pose.use_avx2 = false;
    Segmentation ea, eb;
    SurfacePoseEstimator(wide_pose).maskEdges(frame, a, &ea);
    SurfacePoseEstimator(portable_pose).maskEdges(frame, b, &eb);
    EXPECT_EQ(ea.mask, eb.mask);
    int kept = 0;
    for (std::uint8_t m : ea.mask) kept += m;
    EXPECT_GT(kept, a.pixel_count / 2);
    EXPECT_LT(kept, a.pixel_count) << "the hole's rim and the face's border are edges";
  }
}

TEST(WideKernels, PreviewPosesAgreeWithThePortableLoop) {
  if (!cpuRunsWideKernels()) GTEST_SKIP() << "this CPU has no AVX2/FMA: only the portable loops run";
  auto path = makeLibraryPath("sinusoid", nullptr);
  ASSERT_TRUE(path);
  PathFitter wide(boxConfig(true), *path);
  PathFitter portable(boxConfig(false), *path);
  std::mt19937 rng(12);
  for (int i = 0; i < 4; ++i) {
    auto frame = std::make_shared<const DepthFrame>(turnedBox(i, rng));
    wide.update(frame, 0.3);
    portable.update(frame, 0.3);
    ASSERT_EQ(wide.preview().size(), portable.preview().size());
    ASSERT_EQ(wide.validPreviewCount(), portable.validPreviewCount());
    EXPECT_GT(wide.validPreviewCount(), 200);
    for (std::size_t k = 0; k < wide.preview().size(); ++k) {
      const SurfacePose& a = wide.preview()[k];
      const SurfacePose& b = portable.preview()[k];
      ASSERT_EQ(a.valid(), b.valid()) << k;
      if (!a.valid()) continue;
      // FMA rounds differently: a point right on the ball's surface may fall either side.
      EXPECT_LE(std::abs(a.points_used - b.points_used), 2) << k;
      EXPECT_LT(test::angleDeg(a.normal_cam, b.normal_cam), 0.01) << k;
      EXPECT_LT((a.point_cam - b.point_cam).norm(), 1e-5) << k;
    }
  }
}

}  // namespace
}  // namespace bath
