// Segmentation of the body region: box filter, external mask, nearest surface in a rectangle, the
// back preset, and the reasons given when a region is empty or implausible.
#include "engine/segmentation.h"
#include "engine/synthetic_box_scene.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace bath {
namespace {

using test::fillRect;
using test::flatFrame;

// Pixel box of the synthetic box's front face, computed from its corners.
PixelBox faceBox(const SyntheticBoxScene& s) {
  const Eigen::Vector3d c = s.frontFaceCentre();
  const Eigen::Vector3d half(s.half_extents_m.x(), s.half_extents_m.y(), 0.0);
  const Eigen::Vector2d lo = test::project(s.intrinsics, c - half), hi = test::project(s.intrinsics, c + half);
  PixelBox b;
  b.u_min = static_cast<int>(std::ceil(lo.x()));
  b.u_max = static_cast<int>(std::floor(hi.x()));
  b.v_min = static_cast<int>(std::ceil(lo.y()));
  b.v_max = static_cast<int>(std::floor(hi.y()));
  return b;
}

TEST(Segmentation, RegionSpecsParseAndBadSpecsSayWhatIsWrong) {
  std::string error;
  auto box = parseRegionSpec("box:-0.3,0.3,-0.2,0.2,0.5,1.2", &error);
  ASSERT_TRUE(box) << error;
  EXPECT_EQ(box->kind, RegionKind::Box);
  EXPECT_DOUBLE_EQ(box->box_min.z(), 0.5);
  EXPECT_DOUBLE_EQ(box->box_max.y(), 0.2);
  auto rect = parseRegionSpec("rect:300,200,100,50", &error);
  ASSERT_TRUE(rect) << error;
  EXPECT_EQ(rect->rect_u0, 100);
  EXPECT_EQ(rect->rect_v1, 200);
  EXPECT_TRUE(parseRegionSpec("preset:back", &error));
  for (const char* bad : {"box:1,2,3", "box:0,1,0,1,1,0", "rect:1,2,3,x", "rect:-1,0,5,5", "preset:front", "blob:1",
                          "nonsense", "mask:x.png"}) {
    error.clear();
    EXPECT_FALSE(parseRegionSpec(bad, &error)) << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(Segmentation, CameraFrameBoxKeepsExactlyTheBoxFaceInFrontOfTheWall) {
  SyntheticBoxScene scene;
  scene.noise = DepthNoise::None;
  std::mt19937 rng(1);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_min = {-0.5, -0.5, 0.5};
  spec.box_max = {0.5, 0.5, 1.3};
  Segmenter seg(spec);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  const PixelBox expected = faceBox(scene);
  EXPECT_EQ(out.bbox.u_min, expected.u_min);
  EXPECT_EQ(out.bbox.u_max, expected.u_max);
  EXPECT_EQ(out.bbox.v_min, expected.v_min);
  EXPECT_EQ(out.bbox.v_max, expected.v_max);
  EXPECT_EQ(out.pixel_count, expected.width() * expected.height());
  EXPECT_NEAR(out.centroid_px.x(), 256.0, 0.6);
  EXPECT_NEAR(out.centroid_px.y(), 212.0, 0.6);
}

TEST(Segmentation, BaseFrameBoxUsesTheCameraExtrinsics) {
  SyntheticBoxScene scene;
  scene.noise = DepthNoise::None;
  std::mt19937 rng(1);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  SegmenterConfig config;
  // Camera 1.5 m above the base looking down: the face at camera z = 1.0 is at base z = 0.5.
  config.camera_to_base = Eigen::Translation3d(0.0, 0.0, 1.5) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_frame = BoxFrame::Base;
  spec.box_min = {-0.5, -0.5, 0.4};
  spec.box_max = {0.5, 0.5, 0.6};
  Segmenter seg(spec, config);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  const PixelBox expected = faceBox(scene);
  EXPECT_EQ(out.pixel_count, expected.width() * expected.height());
  // The same box in camera coordinates would catch nothing.
  spec.box_frame = BoxFrame::Camera;
  seg.setSpec(spec);
  EXPECT_EQ(seg.run(frame).status, RegionStatus::Empty);
  EXPECT_STRNE(seg.result().reason, "");
}

TEST(Segmentation, ExternalMaskKeepsOnlyMaskedPixelsWithDepth) {
  DepthFrame frame = flatFrame(64, 48, 1.0f);
  frame.depth_m[10 * 64 + 20] = DepthFrame::kNoReturn;  // a hole inside the mask
  RegionSpec spec;
  spec.kind = RegionKind::Mask;
  spec.mask_width = 64;
  spec.mask_height = 48;
  spec.mask.assign(64 * 48, 0);
  for (int v = 5; v < 25; ++v)
    for (int u = 10; u < 40; ++u) spec.mask[static_cast<std::size_t>(v) * 64 + u] = 255;
  SegmenterConfig config;
  config.min_pixels = 50;
  Segmenter seg(spec, config);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  EXPECT_EQ(out.pixel_count, 20 * 30 - 1);
  EXPECT_EQ(out.bbox.u_min, 10);
  EXPECT_EQ(out.bbox.u_max, 39);
  EXPECT_EQ(out.bbox.v_max, 24);
  EXPECT_FALSE(out.inside(20, 10));
}

TEST(Segmentation, MaskOfTheWrongSizeIsRejectedWithAReason) {
  const DepthFrame frame = flatFrame(64, 48, 1.0f);
  RegionSpec spec;
  spec.kind = RegionKind::Mask;
  spec.mask_width = 32;
  spec.mask_height = 48;
  spec.mask.assign(32 * 48, 1);
  Segmenter seg(spec);
  EXPECT_EQ(seg.run(frame).status, RegionStatus::BadInput);
  EXPECT_NE(std::string(seg.result().reason).find("size"), std::string::npos);
}

TEST(Segmentation, RectanglePicksTheNearestConnectedSurfaceNotTheWallBehind) {
  DepthFrame frame = flatFrame(160, 120, 2.0f);
  fillRect(&frame, 40, 30, 100, 90, 1.0f);  // the body
  fillRect(&frame, 60, 50, 61, 51, 0.6f);   // a two-by-two speck of noise in front
  RegionSpec spec;
  spec.kind = RegionKind::Rect;
  spec.rect_u0 = 20;
  spec.rect_v0 = 20;
  spec.rect_u1 = 130;
  spec.rect_v1 = 100;
  Segmenter seg(spec);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  EXPECT_EQ(out.pixel_count, 61 * 61 - 4);
  EXPECT_EQ(out.bbox.u_min, 40);
  EXPECT_EQ(out.bbox.v_max, 90);
  EXPECT_FALSE(out.inside(60, 50));
  EXPECT_FALSE(out.inside(25, 25));  // wall
}

TEST(Segmentation, RectangleStopsAtItsBordersAndFollowsASlopedSurface) {
  DepthFrame frame = flatFrame(160, 120, 2.0f);
  // A surface sloping away 2 mm per pixel (a back seen at an angle) is still one surface.
  for (int v = 10; v < 110; ++v)
    for (int u = 10; u < 150; ++u) frame.depth_m[static_cast<std::size_t>(v) * 160 + u] = 0.9f + 0.002f * u;
  RegionSpec spec;
  spec.kind = RegionKind::Rect;
  spec.rect_u0 = 30;
  spec.rect_v0 = 20;
  spec.rect_u1 = 120;
  spec.rect_v1 = 80;
  Segmenter seg(spec);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  EXPECT_EQ(out.pixel_count, 91 * 61);
  EXPECT_EQ(out.bbox.u_min, 30);
  EXPECT_EQ(out.bbox.u_max, 120);
}

TEST(Segmentation, EmptyAndTinyRegionsAreInvalidWithAReason) {
  DepthFrame frame = flatFrame(64, 48, 1.0f);
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_min = {-1, -1, 2.0};
  spec.box_max = {1, 1, 3.0};
  Segmenter seg(spec);
  EXPECT_EQ(seg.run(frame).status, RegionStatus::Empty);
  EXPECT_EQ(seg.result().pixel_count, 0);
  EXPECT_TRUE(seg.result().bbox.empty());
  fillRect(&frame, 5, 5, 9, 9, 2.5f);  // 25 pixels: not a body part
  EXPECT_EQ(seg.run(frame).status, RegionStatus::TooSmall);
  EXPECT_EQ(seg.result().pixel_count, 25);
  EXPECT_STRNE(seg.result().reason, "");
  seg.setSpec({});
  EXPECT_FALSE(seg.run(frame).valid());
}

TEST(Segmentation, FrameWhoseSizeDisagreesWithItsIntrinsicsIsBadInput) {
  DepthFrame frame = flatFrame(64, 48, 1.0f);
  frame.depth_m.resize(10);
  RegionSpec spec;
  spec.kind = RegionKind::Rect;
  spec.rect_u1 = 10;
  spec.rect_v1 = 10;
  Segmenter seg(spec);
  EXPECT_EQ(seg.run(frame).status, RegionStatus::BadInput);
}

// A person seen from behind at 1 m in front of a wall: torso, a narrower neck and head above, arms
// hanging beside the torso with a gap, and a bath edge far below in the foreground.
DepthFrame backScene() {
  DepthFrame frame = flatFrame(512, 424, 2.5f);
  test::fillRounded(&frame, 196, 120, 316, 330, 1.0f, 0.06f);  // torso 121 px (0.33 m) wide, rounded
  fillRect(&frame, 241, 95, 271, 119, 1.01f);  // neck
  fillRect(&frame, 231, 40, 281, 94, 1.015f);  // head
  fillRect(&frame, 160, 130, 190, 320, 1.0f);  // left arm, 5 px gap to the torso
  fillRect(&frame, 322, 130, 352, 320, 1.0f);  // right arm
  fillRect(&frame, 100, 400, 140, 410, 0.8f);  // a small near object (tap): near but not the body
  return frame;
}

TEST(Segmentation, BackPresetKeepsTheTorsoWithoutHeadNeckOrArms) {
  const DepthFrame frame = backScene();
  RegionSpec spec;
  spec.kind = RegionKind::BackPreset;
  Segmenter seg(spec);
  const Segmentation& out = seg.run(frame);
  ASSERT_TRUE(out.valid()) << out.reason;
  EXPECT_EQ(out.bbox.u_min, 196);
  EXPECT_EQ(out.bbox.u_max, 316);
  EXPECT_EQ(out.bbox.v_min, 120);
  EXPECT_EQ(out.bbox.v_max, 330);
  EXPECT_EQ(out.pixel_count, 121 * 211);
  EXPECT_FALSE(out.inside(256, 60));   // head
  EXPECT_FALSE(out.inside(175, 200));  // arm
}

TEST(Segmentation, BackPresetWithNobodyThereIsInvalid) {
  const DepthFrame frame = flatFrame(512, 424, DepthFrame::kNoReturn);
  RegionSpec spec;
  spec.kind = RegionKind::BackPreset;
  Segmenter seg(spec);
  EXPECT_FALSE(seg.run(frame).valid());
  EXPECT_STRNE(seg.result().reason, "");
}

}  // namespace
}  // namespace bath
