// The self-filter (devices/robot_self_filter.h) on a flat wall 1 m away with the arm drawn in front
// of it: every arm pixel is masked, at the pose interpolated at the frame's stamp; hidden pixels
// keep their last unhidden depth for the memory age and no longer, or near the tool while the wall
// round them keeps still (the ring rule); a frame newer than the newest robot pose by more than
// 0.1 s is refused with its reason, one from before the first pose is dropped without a fault.
#include "devices/back_scene.h"
#include "devices/robot_renderer.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_camera.h"
#include "engine/segmentation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bath {
namespace {

using std::chrono::milliseconds;

class SelfFilterRig {
 public:
  SelfFilterRig() {
    std::string error;
    model = RobotModel::load(RobotModel::defaultPath(), &error);
    EXPECT_NE(model, nullptr) << error;
  }
  static Pose tool(double x, double y) {
    Pose p;
    p.position = Eigen::Vector3d(x, y, 0.8);
    return p;
  }
  // The wall (`wall_m` away) with the arm drawn for `t` (no noise), and the truth labels in *labels.
  DepthFramePtr frame(Clock::time_point stamp, const Pose& t, std::vector<std::uint8_t>* labels, float wall_m = 1.0f) {
    const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
    std::vector<float> depth(n, wall_m);
    std::vector<Eigen::Vector3f> normals(n, Eigen::Vector3f(0, 0, -1));
    RobotRenderer renderer(model, RobotMount{}, k);
    renderer.composite(t, &depth, &normals, labels);
    auto f = std::make_shared<DepthFrame>();
    f->intrinsics = k;
    f->depth_m = std::move(depth);
    f->stamp = stamp;
    return f;
  }
  Intrinsics k = Intrinsics::kinectV2();
  std::shared_ptr<const RobotModel> model;
  const Clock::time_point t0{std::chrono::seconds(100)};
};

TEST(SelfFilter, masks_every_arm_pixel_at_the_pose_interpolated_at_the_frames_stamp) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilter filter(rig.model);
  // The tool moves 40 cm in 0.1 s between two recorded poses; the frame is taken half-way.
  filter.recordPose(rig.t0, SelfFilterRig::tool(-0.2, 0.0));
  filter.recordPose(rig.t0 + milliseconds(100), SelfFilterRig::tool(0.2, 0.0));
  std::vector<std::uint8_t> truth;
  const SelfFilterResult r = filter.filter(rig.frame(rig.t0 + milliseconds(50), SelfFilterRig::tool(0.0, 0.0), &truth));
  ASSERT_TRUE(r.ok) << r.reason;
  std::size_t arm = 0, missed = 0, wall_hidden = 0, wall = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == kTruthRobot) {
      ++arm;
      if (filter.labels()[i] == kLabelBody) ++missed;
      EXPECT_FALSE(r.frame->depth_m[i] < 0.9f) << "an arm pixel reached the mapper at " << i;
    } else if (truth[i] == kTruthBody) {
      ++wall;
      wall_hidden += filter.labels()[i] != kLabelBody;
    }
  }
  EXPECT_GT(arm, 3000u);
  EXPECT_EQ(missed, 0u);
  // The padding hides a rim of the wall around the arm, not the wall.
  EXPECT_LT(static_cast<double>(wall_hidden) / static_cast<double>(wall), 0.2);
  // Where the tool was at the older pose (x = -0.2), nothing is masked: the newer pose was not used
  // either (the sponge would be at x = +0.2).
  const auto pixelOf = [&](double x) { return static_cast<std::size_t>(212 * 512 + std::lround(365.0 * x / 0.8 + 256.0)); };
  EXPECT_EQ(filter.labels()[pixelOf(-0.2)], kLabelBody);
  EXPECT_EQ(filter.labels()[pixelOf(0.2)], kLabelBody);
  EXPECT_NE(filter.labels()[pixelOf(0.0)], kLabelBody);
}

TEST(SelfFilter, a_frame_newer_than_the_newest_robot_pose_by_over_a_tenth_of_a_second_is_refused) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilter filter(rig.model);
  std::vector<std::uint8_t> truth;
  SelfFilterResult r = filter.filter(rig.frame(rig.t0, SelfFilterRig::tool(0.0, 0.0), &truth));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("no robot pose"), std::string::npos) << r.reason;
  filter.recordPose(rig.t0, SelfFilterRig::tool(0.0, 0.0));
  r = filter.filter(rig.frame(rig.t0 + milliseconds(90), SelfFilterRig::tool(0.0, 0.0), &truth));
  EXPECT_TRUE(r.ok) << r.reason;
  r = filter.filter(rig.frame(rig.t0 + milliseconds(200), SelfFilterRig::tool(0.0, 0.0), &truth));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.skip);
  EXPECT_EQ(r.frame, nullptr);
  EXPECT_EQ(r.reason, "self-filter: the newest robot pose is 0.20 s older than the frame (at most 0.10 s)");
}

TEST(SelfFilter, a_frame_from_before_the_first_robot_pose_is_dropped_and_no_fault_but_a_gap_later_is_one) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilterConfig config;
  RobotSelfFilter filter(rig.model, config);
  std::vector<std::uint8_t> truth;
  // The camera's first frame was taken 0.13 s before the engine's first cycle recorded a pose.
  for (int ms = 0; ms <= 300; ms += 10) filter.recordPose(rig.t0 + milliseconds(ms), SelfFilterRig::tool(0.0, 0.0));
  SelfFilterResult r = filter.filter(rig.frame(rig.t0 - milliseconds(130), SelfFilterRig::tool(0.0, 0.0), &truth));
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.skip) << r.reason;
  EXPECT_TRUE(filter.filter(rig.frame(rig.t0 + milliseconds(50), SelfFilterRig::tool(0.0, 0.0), &truth)).ok);
  // Once the history has moved on (5 s at 100 Hz), a frame older than all it keeps is a fault: the
  // camera is late, not early.
  for (int ms = 310; ms <= 6000; ms += 10) filter.recordPose(rig.t0 + milliseconds(ms), SelfFilterRig::tool(0.0, 0.0));
  r = filter.filter(rig.frame(rig.t0 + milliseconds(200), SelfFilterRig::tool(0.0, 0.0), &truth));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.skip);
  EXPECT_NE(r.reason.find("the oldest robot pose kept is"), std::string::npos) << r.reason;
}

TEST(SelfFilter, a_hidden_pixel_keeps_its_last_depth_for_the_memory_age_and_then_the_window_is_refused) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilterConfig config;
  config.max_remembered_fraction = 1.0;  // this test is about the age
  config.ring_check = false;              // ... alone (the ring rule's tests are below)
  RobotSelfFilter filter(rig.model, config);
  std::vector<std::uint8_t> truth;
  // First the arm is off to the side, and the wall under the centre is seen (here 0.95 m away).
  filter.recordPose(rig.t0, SelfFilterRig::tool(0.3, 0.3));
  auto seen = std::const_pointer_cast<DepthFrame>(rig.frame(rig.t0, SelfFilterRig::tool(0.3, 0.3), &truth));
  const std::size_t centre = 212 * 512 + 256;
  for (long dv = -30; dv <= 30; ++dv)
    for (long du = -30; du <= 30; ++du) seen->depth_m[static_cast<std::size_t>(static_cast<long>(centre) + dv * 512 + du)] = 0.95f;
  ASSERT_TRUE(filter.filter(seen).ok);
  // Then the tool comes over it and stays.
  const Pose over = SelfFilterRig::tool(0.0, 0.0);
  for (int ms = 100; ms <= 1600; ms += 100) filter.recordPose(rig.t0 + milliseconds(ms), over);
  SelfFilterResult r = filter.filter(rig.frame(rig.t0 + milliseconds(500), over, &truth));
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NE(filter.labels()[centre], kLabelBody);
  EXPECT_FLOAT_EQ(r.frame->depth_m[centre], 0.95f);  // remembered, not the arm's 0.63 m
  EXPECT_TRUE(filter.remembered()[centre]);
  Pose target = over;  // the surface 0.2 m along the tool's z: the wall
  HiddenWindow w = filter.checkWindow(target, 0.2);
  EXPECT_TRUE(w.ok) << w.reason;
  EXPECT_GT(w.hidden_fraction, 0.9);
  EXPECT_GT(w.remembered_fraction, 0.9);
  // 1.5 s after it was last seen, past the 1 s memory: no depth, and the window is refused.
  r = filter.filter(rig.frame(rig.t0 + milliseconds(1500), over, &truth));
  ASSERT_TRUE(r.ok) << r.reason;
  // It is not the remembered 0.95 m any more: the wall either side of the arm fills it in for the
  // segmentation, marked unobserved (never part of a region).
  EXPECT_FALSE(filter.remembered()[centre]);
  EXPECT_EQ(r.frame->unobserved[centre], 1);
  EXPECT_NEAR(r.frame->depth_m[centre], 1.0f, 1e-3f);
  w = filter.checkWindow(target, 0.2);
  EXPECT_FALSE(w.ok);
  EXPECT_EQ(w.reason, "hidden by the arm for 1.5 s (the surface memory keeps 1.0 s)");
}

TEST(SelfFilter, a_window_mostly_from_memory_is_refused_with_its_reason) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilterConfig config;
  config.max_remembered_fraction = 0.5;
  RobotSelfFilter filter(rig.model, config);
  std::vector<std::uint8_t> truth;
  filter.recordPose(rig.t0, SelfFilterRig::tool(0.3, 0.3));
  ASSERT_TRUE(filter.filter(rig.frame(rig.t0, SelfFilterRig::tool(0.3, 0.3), &truth)).ok);
  filter.recordPose(rig.t0 + milliseconds(100), SelfFilterRig::tool(0.0, 0.0));
  ASSERT_TRUE(filter.filter(rig.frame(rig.t0 + milliseconds(100), SelfFilterRig::tool(0.0, 0.0), &truth)).ok);
  const HiddenWindow w = filter.checkWindow(SelfFilterRig::tool(0.0, 0.0), 0.2);
  EXPECT_FALSE(w.ok);
  EXPECT_NE(w.reason.find("of the window would come from memory (at most 50 %)"), std::string::npos) << w.reason;
}

// The ring rule: the tool comes over the middle of the wall and holds there for 3 s. While the wall
// round it keeps still the memory under the tool outlives the 1 s age and the window stays valid;
// when the wall moves 4 mm nearer at 1.5 s (a breath), the memory follows the ring; when it (the
// body) moves 3 cm nearer, the ring disagrees with the keyframes from before, the memory older than
// 1 s is dropped and the window is refused, naming the motion. A ring rule that only raised the age
// limit would pass the first part and fail the others.
struct HeldTool {
  bool window_ok_at_3s = false;
  bool remembered_at_3s = false;
  float depth_at_3s = 0.0f;  // what the mapper gets under the tool
  std::string reason_at_3s;
};

HeldTool holdTheToolOverTheWall(float moved_to_m) {
  SelfFilterRig rig;
  RobotSelfFilterConfig config;
  RobotSelfFilter filter(rig.model, config);
  std::vector<std::uint8_t> truth;
  const Pose aside = SelfFilterRig::tool(0.3, 0.3), over = SelfFilterRig::tool(0.0, 0.0);
  HeldTool out;
  float last_depth = 0.0f;
  for (int ms = 0; ms <= 3000; ms += 66) {
    const Clock::time_point t = rig.t0 + milliseconds(ms);
    const Pose& tool = ms < 100 ? aside : over;
    filter.recordPose(t, tool);
    const SelfFilterResult r = filter.filter(rig.frame(t, tool, &truth, ms < 1500 ? 1.0f : moved_to_m));
    EXPECT_TRUE(r.ok) << r.reason;
    if (!r.ok) return out;
    last_depth = r.frame->depth_m[212 * 512 + 256];
  }
  const HiddenWindow w = filter.checkWindow(over, 0.2);
  out.window_ok_at_3s = w.ok;
  out.reason_at_3s = w.reason;
  out.remembered_at_3s = filter.remembered()[212 * 512 + 256];
  out.depth_at_3s = last_depth;
  return out;
}

TEST(SelfFilter, the_memory_under_a_held_tool_outlives_its_age_only_while_the_skin_round_it_keeps_still) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  const HeldTool still = holdTheToolOverTheWall(1.0f);
  EXPECT_TRUE(still.window_ok_at_3s) << still.reason_at_3s;
  EXPECT_TRUE(still.remembered_at_3s);
  EXPECT_FLOAT_EQ(still.depth_at_3s, 1.0f);
  const HeldTool breath = holdTheToolOverTheWall(0.996f);
  EXPECT_TRUE(breath.window_ok_at_3s) << breath.reason_at_3s;
  EXPECT_TRUE(breath.remembered_at_3s);
  EXPECT_NEAR(breath.depth_at_3s, 0.996f, 1e-4f);
  const HeldTool moved = holdTheToolOverTheWall(0.97f);
  EXPECT_FALSE(moved.window_ok_at_3s);
  EXPECT_FALSE(moved.remembered_at_3s);
  EXPECT_NE(moved.reason_at_3s.find("and the skin round it moved 30 mm since"), std::string::npos) << moved.reason_at_3s;
}

TEST(SelfFilter, the_ring_rule_keeps_no_memory_past_its_own_limit) {
  SelfFilterRig rig;
  ASSERT_NE(rig.model, nullptr);
  RobotSelfFilterConfig config;
  config.ring_max_age_s = 2.0;
  RobotSelfFilter filter(rig.model, config);
  std::vector<std::uint8_t> truth;
  const Pose aside = SelfFilterRig::tool(0.3, 0.3), over = SelfFilterRig::tool(0.0, 0.0);
  bool ok_at_1_8 = false;
  for (int ms = 0; ms <= 2500; ms += 33) {
    const Clock::time_point t = rig.t0 + milliseconds(ms);
    const Pose& tool = ms < 100 ? aside : over;
    filter.recordPose(t, tool);
    ASSERT_TRUE(filter.filter(rig.frame(t, tool, &truth)).ok);
    if (ms == 1815) ok_at_1_8 = filter.checkWindow(over, 0.2).ok;
  }
  EXPECT_TRUE(ok_at_1_8);
  const HiddenWindow w = filter.checkWindow(over, 0.2);
  EXPECT_FALSE(w.ok);
  EXPECT_EQ(w.reason, "hidden by the arm for 2.4 s (the surface memory keeps 1.0 s, up to 2.0 s while the skin keeps still)");
}

// sim:back with the arm drawn in and held still over the back (a halt: what it hides has not been
// seen since it came, or longer than the memory keeps), at twelve places across the back: the
// forearm's band runs from the tool over the body to the right shoulder. Filled in across the band
// (marked unobserved), the back preset finds the whole back at every place (95 % of the arm-free
// back is in the region or hidden by the arm) and never takes a filled pixel; with the fill off
// (fill_max_px = 0) the band cuts the body's rows and the back is lost or loses a part of itself
// beyond the band at some places (the check can fail).
int validBacksWithTheArmOver(int fill_max_px, std::size_t* filled_in_region) {
  std::string error;
  auto model = RobotModel::load(RobotModel::defaultPath(), &error);
  EXPECT_TRUE(model) << error;
  if (!model) return -1;
  int valid = 0;
  *filled_in_region = 0;
  const Clock::time_point t0{std::chrono::hours(1)};
  auto free_scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  EXPECT_TRUE(free_scene) << error;
  if (!free_scene) return -1;
  SimulatedCamera free_camera(std::move(free_scene), 30.0, 3);
  Segmenter free_segmenter(*parseRegionSpec("preset:back", &error));
  const Segmentation free_back = free_segmenter.run(*free_camera.renderFrame(1, t0));
  EXPECT_TRUE(free_back.valid()) << free_back.reason;
  for (double y : {-0.10, 0.02, 0.14})
    for (double x : {-0.12, -0.04, 0.04, 0.12}) {
      auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
      EXPECT_TRUE(scene) << error;
      if (!scene) return -1;
      Pose tool;
      tool.position = Eigen::Vector3d(x, y, 0.78);
      SimulatedCamera camera(std::move(scene), 30.0, 3);
      camera.setRobot(model, RobotMount{}, [&](Clock::time_point, Pose* p) {
        *p = tool;
        return true;
      });
      RobotSelfFilterConfig config;
      config.fill_max_px = fill_max_px;
      RobotSelfFilter filter(model, config);
      Segmenter segmenter(*parseRegionSpec("preset:back", &error));
      filter.recordPose(t0, tool);
      const SelfFilterResult r = filter.filter(camera.renderFrame(1, t0));
      EXPECT_TRUE(r.ok) << r.reason;
      if (!r.ok) return -1;
      const Segmentation& seg = segmenter.run(*r.frame);
      if (!seg.valid()) continue;
      // Of the back without the arm, what this region holds or the arm hides.
      std::size_t back = 0, kept = 0;
      for (std::size_t j = 0; j < seg.mask.size(); ++j) {
        *filled_in_region += seg.mask[j] && r.frame->unobserved[j];
        if (!free_back.mask[j]) continue;
        ++back;
        kept += seg.mask[j] || filter.labels()[j] != kLabelBody;
      }
      valid += static_cast<double>(kept) / static_cast<double>(back) >= 0.95 ? 1 : 0;
    }
  return valid;
}

TEST(SelfFilter, filled_in_across_the_arms_band_the_back_holds_together_and_without_the_fill_it_comes_apart) {
  std::size_t filled_in_region = 0;
  const int with_fill = validBacksWithTheArmOver(200, &filled_in_region);
  EXPECT_EQ(with_fill, 12) << "places with the whole back, of 12";
  EXPECT_EQ(filled_in_region, 0u) << "filled-in pixels taken into the region";
  const int without_fill = validBacksWithTheArmOver(0, &filled_in_region);
  EXPECT_LE(without_fill, 9) << "without the fill the band should cut the back at a quarter of the places or more";
}

}  // namespace
}  // namespace bath
