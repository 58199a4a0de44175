// Accuracy and robustness of the local-surface pose on synthetic frames with Kinect v2 noise.
#include "engine/surface_pose.h"
#include "engine/synthetic_box_scene.h"
#include "unit/perception_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace bath {
namespace {

using test::angleDeg;

using test::project;

struct ErrorStats {
  Eigen::Vector3d sum_deg = Eigen::Vector3d::Zero();
  int count = 0;
  int invalid = 0;
  Eigen::Vector3d mean() const { return sum_deg / std::max(count, 1); }
};

// Poses on a grid over the front face (away from its edges), compared with the exact face.
void accumulateFaceErrors(const SyntheticBoxScene& scene, const DepthFrame& frame, SurfacePoseEstimator& est,
                          ErrorStats* stats) {
  const Eigen::Vector3d n_true = scene.frontFaceNormal();
  const Eigen::Vector3d centre = scene.frontFaceCentre();
  const Eigen::Vector3d ax = scene.box_pose.linear().col(0), ay = scene.box_pose.linear().col(1);
  const Eigen::Vector2d dir(0.6, 0.8);
  for (double a = -0.6; a <= 0.61; a += 0.3) {
    for (double b = -0.6; b <= 0.61; b += 0.3) {
      const Eigen::Vector3d p = centre + a * scene.half_extents_m.x() * ax + b * scene.half_extents_m.y() * ay;
      const Eigen::Vector2d pixel = project(frame.intrinsics, p);
      const SurfacePose pose = est.estimate(frame, nullptr, pixel, dir);
      if (!pose.valid()) {
        ++stats->invalid;
        continue;
      }
      const Eigen::Vector3d t_true = test::liftDirection(frame.intrinsics, pixel, dir, centre, n_true);
      stats->sum_deg += test::perAxisErrorDeg(toolFrame(n_true, t_true), pose.tool_cam.rotation());
      ++stats->count;
    }
  }
}

TEST(SurfacePose, FlatPlaneWithoutNoiseGivesTheExactNormalAndPoint) {
  SyntheticBoxScene scene;
  scene.noise = DepthNoise::None;
  std::mt19937 rng(1);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  SurfacePoseEstimator est;
  const Eigen::Vector2d pixel(260.0, 200.0);
  const SurfacePose pose = est.estimate(frame, nullptr, pixel, {1.0, 0.0});
  ASSERT_TRUE(pose.valid()) << pose.reason;
  EXPECT_LT(angleDeg(pose.normal_cam, -Eigen::Vector3d::UnitZ()), 0.05);
  EXPECT_NEAR(pose.point_cam.z(), 1.0, 1e-4);
  EXPECT_NEAR(pose.point_cam.x(), (260.0 - 256.0) / 365.0, 1e-4);
  EXPECT_LT(angleDeg(pose.tangent_cam, Eigen::Vector3d::UnitX()), 0.05);
  EXPECT_GT(pose.points_used, 100);
}

TEST(SurfacePose, StaticBoxAtOneMetreWithKinectV2NoiseHasMeanErrorBelowHalfADegreePerAxis) {
  SyntheticBoxScene scene;  // front face at 1.0 m, facing the camera
  SurfacePoseEstimator est;
  std::mt19937 rng(2);
  ErrorStats stats;
  for (int f = 0; f < 10; ++f) accumulateFaceErrors(scene, renderSyntheticBoxScene(scene, rng), est, &stats);
  EXPECT_EQ(stats.invalid, 0);
  const Eigen::Vector3d mean = stats.mean();
  std::printf("mean abs error roll %.3f pitch %.3f yaw %.3f deg over %d poses\n", mean.x(), mean.y(), mean.z(), stats.count);
  EXPECT_LT(mean.x(), 0.5) << "roll";
  EXPECT_LT(mean.y(), 0.5) << "pitch";
  EXPECT_LT(mean.z(), 0.5) << "yaw";

}

TEST(SurfacePose, MovingBoxRotatedAboutYAndZHasMeanErrorBelowHalfADegreePerAxis) {
  SurfacePoseEstimator est;
  std::mt19937 rng(3);
  ErrorStats stats;
  for (int f = 0; f < 12; ++f) {
    // The paper's second experiment: the box turned about y and z while it is watched.
    const double yaw_y = (-30.0 + 5.0 * f) * std::numbers::pi / 180.0;
    const double roll_z = (20.0 - 3.0 * f) * std::numbers::pi / 180.0;
    SyntheticBoxScene scene;
    scene.box_pose = Eigen::Translation3d(0.02 * f - 0.1, 0.0, 1.1) * Eigen::AngleAxisd(yaw_y, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll_z, Eigen::Vector3d::UnitZ());
    accumulateFaceErrors(scene, renderSyntheticBoxScene(scene, rng), est, &stats);
  }
  EXPECT_EQ(stats.invalid, 0);
  const Eigen::Vector3d mean = stats.mean();
  std::printf("mean abs error roll %.3f pitch %.3f yaw %.3f deg over %d poses\n", mean.x(), mean.y(), mean.z(), stats.count);
  EXPECT_LT(mean.x(), 0.5) << "roll";
  EXPECT_LT(mean.y(), 0.5) << "pitch";
  EXPECT_LT(mean.z(), 0.5) << "yaw";
}

// Windows centred on the face within one window radius of its silhouette: half of each window sees
// the wall 0.7 m behind.
TEST(SurfacePose, WindowStraddlingTheDepthJumpToTheWallIsOffByLessThanFiveDegrees) {
  SyntheticBoxScene scene;
  SurfacePoseEstimator est;
  std::mt19937 rng(4);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  const Eigen::Vector3d c = scene.frontFaceCentre();
  const double hx = scene.half_extents_m.x(), hy = scene.half_extents_m.y();
  int checked = 0;
  for (double inset : {0.002, 0.008, 0.015}) {
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(c + Eigen::Vector3d(hx - inset, 0.0, 0.0)),
                                     Eigen::Vector3d(c + Eigen::Vector3d(-hx + inset, 0.05, 0.0)),
                                     Eigen::Vector3d(c + Eigen::Vector3d(0.03, hy - inset, 0.0)),
                                     Eigen::Vector3d(c + Eigen::Vector3d(-0.05, -hy + inset, 0.0)),
                                     Eigen::Vector3d(c + Eigen::Vector3d(hx - inset, hy - inset, 0.0))}) {
      const SurfacePose pose = est.estimate(frame, nullptr, project(frame.intrinsics, p), {0.0, 1.0});
      ASSERT_TRUE(pose.valid()) << pose.reason;
      EXPECT_LT(angleDeg(pose.normal_cam, scene.frontFaceNormal()), 5.0) << "inset " << inset;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);
}

// The box turned 30° about y shows a side face meeting the front one at a 90° crease.
TEST(SurfacePose, WindowStraddlingTheCreaseToASideFaceIsOffByLessThanFiveDegrees) {
  SyntheticBoxScene scene;
  scene.box_pose = Eigen::Translation3d(0.0, 0.0, 1.1) * Eigen::AngleAxisd(30.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY());
  SurfacePoseEstimator est;
  std::mt19937 rng(5);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  const Eigen::Vector3d ax = scene.box_pose.linear().col(0);
  const Eigen::Vector3d ay = scene.box_pose.linear().col(1);
  double worst = 0.0;
  for (double inset : {0.004, 0.008, 0.012, 0.02}) {
    for (double side : {-1.0, 1.0}) {
      for (double b : {-0.05, 0.0, 0.05}) {
        const Eigen::Vector3d p = scene.frontFaceCentre() + side * (scene.half_extents_m.x() - inset) * ax + b * ay;
        const SurfacePose pose = est.estimate(frame, nullptr, project(frame.intrinsics, p), {0.0, 1.0});
        ASSERT_TRUE(pose.valid()) << pose.reason << " at inset " << inset;
        worst = std::max(worst, angleDeg(pose.normal_cam, scene.frontFaceNormal()));
      }
    }
  }
  EXPECT_LT(worst, 5.0);
}

TEST(SurfacePose, WindowOverAHoleIsInvalidWithAReasonInsteadOfAMadeUpPose) {
  SyntheticBoxScene scene;
  std::mt19937 rng(6);
  DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  // A 40 x 40 pixel hole (an arm occluding, a black towel) around (256, 212).
  test::fillRect(&frame, 236, 192, 275, 231, DepthFrame::kNoReturn);
  SurfacePoseEstimator est;
  const SurfacePose pose = est.estimate(frame, nullptr, {256.0, 212.0}, {1.0, 0.0});
  EXPECT_FALSE(pose.valid());
  EXPECT_EQ(pose.status, PoseStatus::NoDepth);
  EXPECT_STRNE(pose.reason, "");
  // Near the hole's rim a few pixels remain: still too few to trust.
  const SurfacePose rim = est.estimate(frame, nullptr, {238.0, 212.0}, {1.0, 0.0});
  EXPECT_TRUE(rim.valid() || rim.status == PoseStatus::TooFewPoints) << rim.reason;
}

TEST(SurfacePose, PointOutsideTheImageIsInvalid) {
  SyntheticBoxScene scene;
  scene.noise = DepthNoise::None;
  std::mt19937 rng(1);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  SurfacePoseEstimator est;
  EXPECT_EQ(est.estimate(frame, nullptr, {-5.0, 10.0}, {1.0, 0.0}).status, PoseStatus::OutsideImage);
  EXPECT_EQ(est.estimate(frame, nullptr, {10.0, 900.0}, {1.0, 0.0}).status, PoseStatus::OutsideImage);
  EXPECT_EQ(est.estimate(frame, nullptr, {NAN, 10.0}, {1.0, 0.0}).status, PoseStatus::OutsideImage);
}

TEST(SurfacePose, NormalPointsTowardsTheCameraAndTangentFollowsThePathDirection) {
  SyntheticBoxScene scene;
  scene.box_pose = Eigen::Translation3d(0.0, 0.0, 1.1) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX());
  std::mt19937 rng(7);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  SurfacePoseEstimator est;
  const Eigen::Vector2d pixel = project(frame.intrinsics, scene.frontFaceCentre());
  for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(-1, -1)}) {
    const SurfacePose pose = est.estimate(frame, nullptr, pixel, dir);
    ASSERT_TRUE(pose.valid()) << pose.reason;
    EXPECT_LT(pose.normal_cam.dot(pose.point_cam), 0.0);
    EXPECT_NEAR(pose.tangent_cam.dot(pose.normal_cam), 0.0, 1e-9);
    // The tangent, projected back into the image, heads where the path heads.
    const Eigen::Vector2d ahead = project(frame.intrinsics, pose.point_cam + 0.01 * pose.tangent_cam) -
                                  project(frame.intrinsics, pose.point_cam);
    EXPECT_GT(ahead.normalized().dot(dir.normalized()), 0.99);
    // Tool frame: z = -n, x = t, right-handed and orthonormal.
    const Eigen::Matrix3d r = pose.tool_cam.rotation();
    EXPECT_LT((r.col(2) + pose.normal_cam).norm(), 1e-9);
    EXPECT_LT((r.col(0) - pose.tangent_cam).norm(), 1e-9);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-9);
  }
}

TEST(SurfacePose, WindowCoversTheSamePatchInMetresAtAnyDistance) {
  SurfacePoseEstimator est;
  std::mt19937 rng(8);
  auto pointsAt = [&](double z) {
    SyntheticBoxScene scene;
    scene.noise = DepthNoise::None;
    scene.box_pose = Eigen::Translation3d(0.0, 0.0, z + 0.1) * Eigen::Isometry3d::Identity();
    const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
    const SurfacePose pose = est.estimate(frame, nullptr, {256.0, 212.0}, {1.0, 0.0});
    EXPECT_TRUE(pose.valid()) << pose.reason;
    return static_cast<double>(pose.points_used);
  };
  const double near_points = pointsAt(0.8);
  const double far_points = pointsAt(1.6);
  // Twice as far, the same 2.5 cm disk covers a quarter of the pixels.
  EXPECT_NEAR(far_points / near_points, 0.25, 0.04);
}

TEST(SurfacePose, FixedPixelWindowTakesEveryPixelOfItsSquareAtAnyDistance) {
  // The bench's like-for-like window: (2k+1)^2 pixels whatever the depth, no ball test.
  SurfacePoseConfig config;
  config.fixed_window_half_px = 5;
  SurfacePoseEstimator fixed(config);
  SurfacePoseEstimator ball;
  std::mt19937 rng(9);
  for (double z : {0.8, 1.6}) {
    SyntheticBoxScene scene;
    scene.noise = DepthNoise::None;
    scene.box_pose = Eigen::Translation3d(0.0, 0.0, z + 0.1) * Eigen::Isometry3d::Identity();
    const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
    const SurfacePose pose = fixed.estimate(frame, nullptr, {256.0, 212.0}, {1.0, 0.0});
    ASSERT_TRUE(pose.valid()) << pose.reason;
    EXPECT_EQ(pose.points_used, 121) << "at " << z << " m";
    EXPECT_LT(angleDeg(pose.normal_cam, -Eigen::Vector3d::UnitZ()), 0.05);
    // The ball of the method holds another number of pixels (it shrinks with distance).
    EXPECT_NE(ball.estimate(frame, nullptr, {256.0, 212.0}, {1.0, 0.0}).points_used, 121);
  }
}

TEST(SurfacePose, StandoffAndExtrinsicsPlaceTheToolInTheBaseFrame) {
  SyntheticBoxScene scene;
  scene.noise = DepthNoise::None;
  std::mt19937 rng(9);
  const DepthFrame frame = renderSyntheticBoxScene(scene, rng);
  SurfacePoseConfig config;
  config.standoff_m = 0.2;
  // Camera 1.5 m above the base, looking straight down (camera z = base -z).
  config.camera_to_base = Eigen::Translation3d(0.3, 0.0, 1.5) * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  SurfacePoseEstimator est(config);
  const SurfacePose pose = est.estimate(frame, nullptr, {256.0, 212.0}, {1.0, 0.0});
  ASSERT_TRUE(pose.valid()) << pose.reason;
  EXPECT_NEAR(pose.tool_cam.position.z(), 0.8, 1e-4);  // 0.2 m in front of the face at 1.0 m
  EXPECT_NEAR(pose.tool_base.position.z(), 0.7, 1e-4);
  EXPECT_NEAR(pose.tool_base.position.x(), 0.3, 1e-4);
  // The tool points at the face: downwards in the base frame.
  EXPECT_LT((pose.tool_base.rotation().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6);
}

}  // namespace
}  // namespace bath
