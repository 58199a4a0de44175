// The back preset on the scenes a carer meets: the simulated seated person (the stool below the
// hips and the upper arms at the shoulders must stay out, the region must hold steady while they
// breathe and sway), real frames with people (still found) and without (refused with a reason),
// flat things the size of a back, and a second person stepping nearer while the first is being
// washed.
#include "devices/back_scene.h"
#include "devices/box_scene.h"
#include "devices/image_grabber_sequence.h"
#include "devices/pcd_sequence.h"
#include "devices/simulated_camera.h"
#include "engine/body_part.h"
#include "engine/segmentation.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace bath {
namespace {

const std::string kData = BATH_SHARED_DATA_DIR;

RegionSpec backPreset() {
  RegionSpec spec;
  spec.kind = RegionKind::BackPreset;
  return spec;
}

// First image row of the stool in sim:back. From devices/back_scene.cpp: the stool's top is at body
// height 0.81 m and its back face 0.97 m from the camera, whose eye is at 1.20 m.
int stoolTopRow(const Intrinsics& k) { return static_cast<int>(std::floor(k.cy + k.fy * (1.20 - 0.81) / 0.97)); }

// Widest row of the mask over its median row. The simulated person's arms hang apart from the body
// and join the shoulders above the armpits: taken in, they make those rows 1.6-1.8 times the median.
double widestRowOverMedian(const Segmentation& s) {
  std::vector<int> widths;
  for (int v = 0; v < s.height; ++v) {
    int count = 0;
    for (int u = 0; u < s.width; ++u) count += s.inside(u, v) ? 1 : 0;
    if (count > 0) widths.push_back(count);
  }
  if (widths.empty()) return 0.0;
  std::sort(widths.begin(), widths.end());
  return static_cast<double>(widths.back()) / widths[widths.size() / 2];
}

// Share of the mask's pixels the scene's truth labels as an arm (upper arm, forearm or hand).
double armShareOfMask(const Segmentation& s, const FrameTruth& truth) {
  if (truth.body_part.size() != s.mask.size() || s.pixel_count == 0) return 1.0;
  int arm = 0;
  for (std::size_t i = 0; i < s.mask.size(); ++i) {
    if (s.mask[i] == 0) continue;
    const auto part = static_cast<BodyPart>(truth.body_part[i]);
    arm += part == BodyPart::LeftUpperArm || part == BodyPart::RightUpperArm || part == BodyPart::LeftForearm ||
                   part == BodyPart::RightForearm || part == BodyPart::LeftHand || part == BodyPart::RightHand
               ? 1
               : 0;
  }
  return static_cast<double>(arm) / s.pixel_count;
}

int maskedRowsFrom(const Segmentation& s, int v_from) {
  int count = 0;
  for (int v = std::max(v_from, 0); v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) count += s.inside(u, v) ? 1 : 0;
  return count;
}

TEST(BackPreset, SimulatedSeatedPersonLeavesOutTheStoolAndHoldsSteady) {
  std::string error;
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  ASSERT_TRUE(scene) << error;
  SimulatedCamera camera(std::move(scene), 30.0, 1);
  Segmenter seg(backPreset());
  // 200 frames = 6.7 s: more than a breath (4 s), and the sway moves the back by a few centimetres.
  constexpr int kFrames = 200;
  std::vector<double> change;
  int previous = 0;
  double worst_arm_share = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    const DepthFramePtr frame = camera.renderFrame(static_cast<std::uint64_t>(i));
    const Segmentation& s = seg.run(*frame);
    ASSERT_TRUE(s.valid()) << "frame " << i << ": " << s.reason;
    // The stool seat below the hips never inside (before, every other frame took it in: ~40,000
    // points instead of ~28,000).
    ASSERT_EQ(maskedRowsFrom(s, stoolTopRow(frame->intrinsics) - 3), 0) << "frame " << i;
    EXPECT_GT(s.pixel_count, 20000) << "frame " << i;  // the whole back, not a part of it
    // The upper arms stay out where they join the shoulders (and where they touch the flanks).
    EXPECT_LT(widestRowOverMedian(s), 1.25) << "frame " << i;
    ASSERT_TRUE(frame->truth);
    worst_arm_share = std::max(worst_arm_share, armShareOfMask(s, *frame->truth));
    if (previous > 0) change.push_back(std::abs(s.pixel_count - previous) / static_cast<double>(previous));
    previous = s.pixel_count;
  }
  std::sort(change.begin(), change.end());
  EXPECT_LT(change.back(), 0.03) << "largest frame-to-frame change of the point count";
  EXPECT_LT(change[change.size() / 2], 0.01) << "median frame-to-frame change";
  // Against the scene's own labels: hardly an arm pixel in the back (with the upper arms taken in
  // at the shoulders up to 9.5 % of the mask; now none).
  EXPECT_LT(worst_arm_share, 0.01) << "largest share of arm pixels in the back";
}

TEST(BackPreset, RoomWithBoxesIsNoBack) {
  const std::string dir = kData + "/pcl_grabber_boxes";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " missing";
  auto sequence = ImageGrabberSequence::open(dir, nullptr);
  ASSERT_TRUE(sequence);
  Segmenter seg(backPreset());
  for (std::size_t i = 0; i < sequence->size(); ++i) {
    auto frame = sequence->read(i, nullptr);
    ASSERT_TRUE(frame);
    const Segmentation& s = seg.run(*frame);
    EXPECT_EQ(s.status, RegionStatus::NotABack) << "frame " << i << ": " << s.pixel_count << " points";
    EXPECT_EQ(std::string(s.reason).rfind("no back found: ", 0), 0u) << s.reason;
  }
}

TEST(BackPreset, RealPeopleAreStillFound) {
  const std::string five = kData + "/pcl_people/five_people.pcd";
  const std::string profile = kData + "/pcl_people/tutorials_template_alignment_person.pcd";
  if (!std::filesystem::exists(five) || !std::filesystem::exists(profile)) GTEST_SKIP() << "pcl_people missing";
  std::string error;
  {
    auto sequence = PcdSequence::open(five, &error);
    ASSERT_TRUE(sequence) << error;
    auto frame = sequence->read(0, &error);
    ASSERT_TRUE(frame) << error;
    Segmenter seg(backPreset());
    const Segmentation& s = seg.run(*frame);
    ASSERT_TRUE(s.valid()) << s.reason;
    // The nearest of the five, at the right edge (about u 460..605): a torso's worth of points.
    EXPECT_GT(s.bbox.u_min, 440);
    EXPECT_GT(s.pixel_count, 15000);
  }
  {
    auto sequence = PcdSequence::open(profile, &error);
    ASSERT_TRUE(sequence) << error;
    auto frame = sequence->read(0, &error);
    ASSERT_TRUE(frame) << error;
    Segmenter seg(backPreset());
    const Segmentation& s = seg.run(*frame);
    ASSERT_TRUE(s.valid()) << s.reason;
    EXPECT_GT(s.pixel_count, 20000);
  }
}

SegmenterConfig roundnessRequired() {
  SegmenterConfig config;
  config.back_min_roundness = 0.006;
  return config;
}

TEST(BackPreset, FlatBoardTheSizeOfABackIsNoBackWhenRoundnessIsRequired) {
  // A board 0.33 m x 0.58 m at 1 m in front of a wall, like the rounded torso of the segmentation
  // tests but flat: size alone takes it.
  DepthFrame frame = test::flatFrame(512, 424, 2.5f);
  test::fillRect(&frame, 196, 120, 316, 330, 1.0f);
  EXPECT_TRUE(Segmenter(backPreset()).run(frame).valid());
  Segmenter seg(backPreset(), roundnessRequired());
  const Segmentation& s = seg.run(frame);
  EXPECT_EQ(s.status, RegionStatus::NotABack);
  EXPECT_NE(std::string(s.reason).find("flat"), std::string::npos) << s.reason;
  // The same board turned 20 degrees about the vertical is just as flat.
  for (int v = 120; v <= 330; ++v)
    for (int u = 196; u <= 316; ++u)
      frame.depth_m[static_cast<std::size_t>(v) * 512 + u] = 1.0f + 0.364f * (u - 256) / 365.0f;
  EXPECT_EQ(seg.run(frame).status, RegionStatus::NotABack);
  // Rounded like a torso, it is a back.
  test::fillRounded(&frame, 196, 120, 316, 330, 1.0f, 0.06f);
  EXPECT_TRUE(seg.run(frame).valid()) << seg.result().reason;
}

TEST(BackPreset, WallOrTableWiderThanABackIsNoBack) {
  // A rounded surface 1.2 m across at 1 m (438 px): no back is that wide.
  DepthFrame frame = test::flatFrame(512, 424, 2.5f);
  test::fillRounded(&frame, 37, 100, 475, 330, 1.0f, 0.1f);
  Segmenter seg(backPreset());
  const Segmentation& s = seg.run(frame);
  EXPECT_EQ(s.status, RegionStatus::NotABack);
  EXPECT_NE(std::string(s.reason).find("wider"), std::string::npos) << s.reason;
}

TEST(BackPreset, SimulatedBoxIsNoBackWhenRoundnessIsRequired) {
  SimulatedCamera camera(std::make_unique<BoxScene>(BoxMotion::Moving), 30.0, 1);
  Segmenter seg(backPreset(), roundnessRequired());
  for (int i = 0; i < 30; i += 3) {
    const Segmentation& s = seg.run(*camera.renderFrame(static_cast<std::uint64_t>(i) * 10));
    EXPECT_FALSE(s.valid()) << "frame " << i << ": " << s.pixel_count << " points taken for a back";
  }
}

// Person A (being washed) moves 3 px per frame to the right; from frame 10 person B, larger, stands
// nearer on the left. The region follows A and never jumps to B.
TEST(BackPreset, FollowsThePersonItFoundWhenAnotherStepsNearer) {
  Segmenter seg(backPreset());
  for (int i = 0; i < 30; ++i) {
    DepthFrame frame = test::flatFrame(512, 424, 2.5f);
    const int a0 = 250 + 3 * i;
    test::fillRounded(&frame, a0, 120, a0 + 110, 330, 1.1f, 0.06f);
    if (i >= 10) test::fillRounded(&frame, 40, 90, 200, 360, 0.9f, 0.06f);
    const Segmentation& s = seg.run(frame);
    ASSERT_TRUE(s.valid()) << "frame " << i << ": " << s.reason;
    EXPECT_EQ(s.bbox.u_min, a0) << "frame " << i;
    EXPECT_EQ(s.bbox.u_max, a0 + 110) << "frame " << i;
  }
  // Started afresh (a new spec), the nearer, larger person is the one found.
  seg.setSpec(backPreset());
  DepthFrame frame = test::flatFrame(512, 424, 2.5f);
  test::fillRounded(&frame, 300, 120, 410, 330, 1.1f, 0.06f);
  test::fillRounded(&frame, 40, 90, 200, 360, 0.9f, 0.06f);
  const Segmentation& s = seg.run(frame);
  ASSERT_TRUE(s.valid()) << s.reason;
  EXPECT_EQ(s.bbox.u_min, 40);
}

}  // namespace
}  // namespace bath
