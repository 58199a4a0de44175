// The per-frame job as the streaming engine uses it: update(frame) at the camera rate, then
// poseAt(q, direction) every control cycle.
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/synthetic_box_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

PathFitterConfig boxConfig() {
  PathFitterConfig config;
  config.region.kind = RegionKind::Box;
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  return config;
}

DepthFramePtr boxFrame(unsigned seed = 1) {
  SyntheticBoxScene scene;
  std::mt19937 rng(seed);
  return std::make_shared<DepthFrame>(renderSyntheticBoxScene(scene, rng));
}

TEST(PathFitter, BeforeTheFirstFrameEveryPoseIsInvalidWithAReason) {
  PathFitter fitter(boxConfig(), *makeLibraryPath("sinusoid", nullptr));
  const SurfacePose pose = fitter.poseAt({0.5, 0.5}, {1.0, 0.0});
  EXPECT_FALSE(pose.valid());
  EXPECT_STRNE(pose.reason, "");
  fitter.update(nullptr);
  EXPECT_EQ(fitter.validPreviewCount(), 0);
  EXPECT_FALSE(fitter.current().valid());
}

TEST(PathFitter, PreviewCoversTheWholePathWithValidPosesOnTheBoxFace) {
  PathFitter fitter(boxConfig(), *makeLibraryPath("sinusoid", nullptr));
  fitter.update(boxFrame(), 0.25);
  ASSERT_TRUE(fitter.segmentation().valid()) << fitter.segmentation().reason;
  ASSERT_EQ(fitter.preview().size(), 256u);
  EXPECT_EQ(fitter.validPreviewCount(), 256);
  EXPECT_DOUBLE_EQ(fitter.previewFractions().front(), 0.0);
  EXPECT_DOUBLE_EQ(fitter.previewFractions().back(), 1.0);
  // The first and last preview poses sit at the path's ends, mapped into the bounding box.
  const PixelBox& b = fitter.segmentation().bbox;
  const Eigen::Vector2d start = fitter.path().at(0.0);
  EXPECT_NEAR(fitter.preview().front().pixel.x(), b.u_min + start.x() * (b.u_max - b.u_min), 1e-9);
  EXPECT_NEAR(fitter.preview().front().pixel.y(), b.v_min + start.y() * (b.v_max - b.v_min), 1e-9);
  for (const SurfacePose& p : fitter.preview()) {
    EXPECT_NEAR(p.point_cam.z(), 1.0, 0.01);
    EXPECT_GT(-p.normal_cam.z(), std::cos(2.0 * std::numbers::pi / 180.0));
  }
  EXPECT_TRUE(fitter.current().valid());
}

TEST(PathFitter, PoseAtTheCurrentFractionMatchesTheCurrentPose) {
  PathFitter fitter(boxConfig(), *makeLibraryPath("sinusoid", nullptr));
  fitter.update(boxFrame(), 0.4);
  const SurfacePose a = fitter.current();
  const SurfacePose b = fitter.poseAtFraction(0.4);
  const SurfacePose c = fitter.poseAt(fitter.path().at(0.4), fitter.path().tangentAt(0.4));
  ASSERT_TRUE(a.valid() && b.valid() && c.valid());
  EXPECT_LT((a.tool_cam.position - b.tool_cam.position).norm(), 1e-12);
  EXPECT_LT((b.tool_cam.position - c.tool_cam.position).norm(), 1e-12);
  // The tangent follows the path direction: reversing the direction reverses it.
  const SurfacePose back = fitter.poseAt(fitter.path().at(0.4), -fitter.path().tangentAt(0.4));
  ASSERT_TRUE(back.valid());
  EXPECT_LT((back.tangent_cam + c.tangent_cam).norm(), 1e-9);
}

TEST(PathFitter, LosingTheRegionInvalidatesEveryPoseUntilItComesBack) {
  PathFitter fitter(boxConfig(), *makeLibraryPath("sinusoid", nullptr));
  fitter.update(boxFrame(), 0.0);
  ASSERT_EQ(fitter.validPreviewCount(), 256);
  // Nothing in the box: the body left the bath.
  auto empty = std::make_shared<DepthFrame>(*boxFrame());
  std::fill(empty->depth_m.begin(), empty->depth_m.end(), 2.5f);
  fitter.update(empty, 0.0);
  EXPECT_EQ(fitter.validPreviewCount(), 0);
  const SurfacePose lost = fitter.poseAt({0.5, 0.5}, {1, 0});
  EXPECT_FALSE(lost.valid());
  EXPECT_EQ(lost.status, PoseStatus::NoRegion);
  EXPECT_STRNE(lost.reason, "");
  fitter.update(boxFrame(2), 0.0);
  EXPECT_EQ(fitter.validPreviewCount(), 256);
}

TEST(PathFitter, PosesAreExpressedInTheBaseFrameWithTheStandoff) {
  PathFitterConfig config = boxConfig();
  config.pose.standoff_m = 0.2;
  config.pose.camera_to_base = Eigen::Translation3d(0.0, 0.0, 1.5) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  PathFitter fitter(config, *makeLibraryPath("sinusoid", nullptr));
  fitter.update(boxFrame(), 0.5);
  const SurfacePose& p = fitter.current();
  ASSERT_TRUE(p.valid()) << p.reason;
  EXPECT_NEAR(p.tool_base.position.z(), 1.5 - (p.point_cam.z() - 0.2 * -p.normal_cam.z()), 1e-9);
  EXPECT_NEAR((p.tool_base.position - config.pose.camera_to_base * p.tool_cam.position).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace bath
