// The arm's body (devices/robot_model.h, robot_raster.h, robot_renderer.h) and the pose history
// (engine/pose_history.h): the shipped URDF reads, bad ones are one-line errors, the IK puts the
// joints where the links' lengths allow, the arm is drawn where it stands with its depth shadow.
#include "devices/robot_model.h"
#include "devices/robot_raster.h"
#include "devices/robot_renderer.h"
#include "engine/pose_history.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace bath {
namespace {

std::string shippedUrdf() {
  std::ifstream in(RobotModel::defaultPath());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string parseError(const std::string& text) {
  std::string error;
  EXPECT_EQ(RobotModel::parse(text, "test.urdf", &error), nullptr);
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  return error;
}

Pose toolAt(const Eigen::Vector3d& p) {
  Pose t;
  t.position = p;  // identity orientation: the tool's z axis along the camera's, towards the scene
  return t;
}

TEST(RobotModel, the_shipped_urdf_is_a_five_link_chain_with_shapes) {
  const std::string text = shippedUrdf();
  ASSERT_FALSE(text.empty()) << RobotModel::defaultPath();
  std::string error;
  const auto model = RobotModel::parse(text, "shipped", &error);
  ASSERT_NE(model, nullptr) << error;
  EXPECT_EQ(model->links()[kBaseLink].name, "base_link");
  EXPECT_EQ(model->links()[kToolLink].name, "sponge_tool");
  EXPECT_NEAR(model->upperArmLength_m(), 0.50, 1e-9);
  EXPECT_NEAR(model->forearmLength_m(), 0.45, 1e-9);
  for (const auto& link : model->links()) EXPECT_FALSE(link.shapes.empty()) << link.name;
}

TEST(RobotModel, bad_files_are_one_line_errors) {
  std::string error;
  EXPECT_EQ(RobotModel::load("/nonexistent/arm.urdf", &error), nullptr);
  EXPECT_EQ(error, "robot model /nonexistent/arm.urdf: cannot be read");
  EXPECT_NE(parseError("not xml at all <").find("not valid URDF"), std::string::npos);
  std::string text = shippedUrdf();
  std::string mesh = text;
  mesh.replace(mesh.find("<sphere radius=\"0.04\"/>"), 23, "<mesh filename=\"wrist.stl\"/>");
  EXPECT_NE(parseError(mesh).find("mesh"), std::string::npos);
  std::string negative = text;
  negative.replace(negative.find("radius=\"0.045\""), 14, "radius=\"-0.045\"");
  EXPECT_NE(parseError(negative).find("not finite, positive"), std::string::npos);
  const std::string short_chain =
      "<robot name=\"r\"><link name=\"a\"><collision><geometry><sphere radius=\"0.1\"/></geometry></collision></link>"
      "<link name=\"b\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>";
  EXPECT_NE(parseError(short_chain).find("a chain of 2 links"), std::string::npos);
}

TEST(RobotModel, the_ik_keeps_the_link_lengths_and_puts_the_tool_where_it_was_asked) {
  std::string error;
  const auto model = RobotModel::parse(shippedUrdf(), "shipped", &error);
  ASSERT_NE(model, nullptr) << error;
  const RobotMount mount;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 0.0, 0.8), Eigen::Vector3d(-0.15, 0.2, 0.8), Eigen::Vector3d(0.1, -0.2, 0.82)}) {
    const RobotPosture posture = solvePosture(*model, mount, toolAt(p));
    EXPECT_TRUE(posture.reachable) << p.transpose();
    const Eigen::Vector3d s = posture.link_in_camera[kUpperArmLink].translation();
    const Eigen::Vector3d e = posture.link_in_camera[kForearmLink].translation();
    const Eigen::Vector3d w = posture.link_in_camera[kWristLink].translation();
    EXPECT_NEAR((e - s).norm(), 0.50, 1e-9);
    EXPECT_NEAR((w - e).norm(), 0.45, 1e-9);
    EXPECT_NEAR((w - (p - Eigen::Vector3d(0, 0, 0.13))).norm(), 0.0, 1e-9);  // the wrist 13 cm behind the tool
    EXPECT_NEAR((posture.link_in_camera[kToolLink].translation() - p).norm(), 0.0, 1e-12);
    // The upper arm and forearm frames point along their links.
    EXPECT_NEAR(posture.link_in_camera[kUpperArmLink].linear().col(2).dot((e - s).normalized()), 1.0, 1e-9);
  }
  // Out of reach: drawn stretched, and said so.
  EXPECT_FALSE(solvePosture(*model, mount, toolAt(Eigen::Vector3d(-1.5, 1.0, 0.5))).reachable);
}

TEST(RobotRaster, draws_a_padded_sphere_at_its_depth_and_clears_what_it_drew) {
  const Intrinsics k{128, 96, 100.0, 100.0, 64.0, 48.0};
  std::string error;
  const auto model = RobotModel::parse(shippedUrdf(), "shipped", &error);
  ASSERT_NE(model, nullptr) << error;
  RobotRaster raster(k);
  RobotPosture posture;
  for (auto& t : posture.link_in_camera) t = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -1.0));  // behind
  posture.link_in_camera[kWristLink] = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 1.0));
  raster.draw(*model, posture, 0.0, 0.0, false);
  const float centre = raster.depth_m()[48 * 128 + 64];
  EXPECT_NEAR(centre, 1.0 - 0.04, 0.002);  // the wrist sphere, radius 4 cm
  raster.draw(*model, posture, 0.0, 0.02, false);  // padded by 2 cm
  EXPECT_NEAR(raster.depth_m()[48 * 128 + 64], 1.0 - 0.06, 0.002);
  posture.link_in_camera[kWristLink] = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -1.0));
  raster.draw(*model, posture, 0.0, 0.0, false);
  EXPECT_TRUE(std::isnan(raster.depth_m()[48 * 128 + 64]));
  EXPECT_TRUE(raster.rect().empty());
}

TEST(RobotRenderer, the_arm_occludes_the_scene_and_casts_a_depth_shadow_beside_it) {
  const Intrinsics k = Intrinsics::kinectV2();
  std::string error;
  const auto model = RobotModel::parse(shippedUrdf(), "shipped", &error);
  ASSERT_NE(model, nullptr) << error;
  RobotRenderer renderer(model, RobotMount{}, k);
  const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
  std::vector<float> depth(n, 1.0f);
  std::vector<Eigen::Vector3f> normals(n, Eigen::Vector3f(0, 0, -1));
  std::vector<std::uint8_t> labels;
  renderer.composite(toolAt(Eigen::Vector3d(0.0, 0.0, 0.8)), &depth, &normals, &labels);
  const std::size_t centre = 212 * 512 + 256;
  EXPECT_EQ(labels[centre], kTruthRobot);
  EXPECT_NEAR(depth[centre], 0.63, 0.003);  // the wrist sphere (radius 4 cm, 13 cm behind the tool at 0.8 m)
  std::size_t robot = 0, shadow = 0;
  for (std::size_t i = 0; i < n; ++i) {
    robot += labels[i] == kTruthRobot;
    if (labels[i] == kTruthShadow) {
      ++shadow;
      EXPECT_TRUE(std::isnan(depth[i]));
    }
  }
  EXPECT_GT(robot, 3000u);
  EXPECT_GT(shadow, 50u);
  // The shadow lies on the side away from the illuminator (-x of the arm's edge), a few pixels wide:
  // left of the sponge's left edge on its row, not right of its right edge.
  int left = 256, right = 256;
  while (labels[212 * 512 + left - 1] == kTruthRobot) --left;
  while (labels[212 * 512 + right + 1] == kTruthRobot) ++right;
  EXPECT_EQ(labels[212 * 512 + left - 1], kTruthShadow);
  EXPECT_EQ(labels[212 * 512 + right + 1], kTruthBody);
}

TEST(PoseHistory, interpolates_between_the_poses_around_a_stamp_and_never_takes_a_newer_one) {
  PoseHistory h(8);
  const Clock::time_point t0{std::chrono::seconds(10)};
  EXPECT_EQ(h.at(t0).status, PoseLookup::Empty);
  Pose a, b;
  a.position = Eigen::Vector3d(0.0, 0.0, 0.8);
  b.position = Eigen::Vector3d(0.1, 0.0, 0.8);
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  ASSERT_TRUE(h.push(t0, a));
  ASSERT_TRUE(h.push(t0 + std::chrono::milliseconds(100), b));
  EXPECT_FALSE(h.push(t0 + std::chrono::milliseconds(50), a));  // out of order
  const PoseAtStamp mid = h.at(t0 + std::chrono::milliseconds(25));
  EXPECT_EQ(mid.status, PoseLookup::Interpolated);
  EXPECT_NEAR(mid.pose.position.x(), 0.025, 1e-9);
  EXPECT_NEAR(mid.pose.orientation.angularDistance(a.orientation), 0.05, 1e-9);
  const PoseAtStamp late = h.at(t0 + std::chrono::milliseconds(250));
  EXPECT_EQ(late.status, PoseLookup::Extrapolated);
  EXPECT_NEAR(late.lag_s, 0.15, 1e-9);
  EXPECT_NEAR(late.pose.position.x(), 0.1, 1e-12);
  EXPECT_EQ(h.at(t0 - std::chrono::milliseconds(1)).status, PoseLookup::TooOld);
  EXPECT_NEAR(h.at(t0 - std::chrono::milliseconds(30)).lag_s, 0.03, 1e-9);
  // The ring keeps the newest: after ten more samples the first ones are gone.
  for (int i = 2; i < 12; ++i) h.push(t0 + std::chrono::milliseconds(100 * i), a);
  EXPECT_EQ(h.size(), 8u);
  EXPECT_EQ(h.at(t0 + std::chrono::milliseconds(150)).status, PoseLookup::TooOld);
}

}  // namespace
}  // namespace bath
