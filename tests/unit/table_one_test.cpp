// Table I statistics on synthetic truth: known orientation and distance errors must come out as
// known mean absolute errors and standard deviations.
#include "engine/pose.h"
#include "engine/table_one.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace bath {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

Eigen::Matrix3d rpy(double roll_deg, double pitch_deg, double yaw_deg) {
  return (Eigen::AngleAxisd(yaw_deg * kRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * kRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_deg * kRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(TableOne, RollPitchYawRecoversTheZyxAnglesARotationWasBuiltFrom) {
  const RollPitchYaw a = rollPitchYaw(rpy(12.0, -30.0, 150.0));
  EXPECT_NEAR(a.roll_rad / kRad, 12.0, 1e-9);
  EXPECT_NEAR(a.pitch_rad / kRad, -30.0, 1e-9);
  EXPECT_NEAR(a.yaw_rad / kRad, 150.0, 1e-9);
}

TEST(TableOne, AngleDifferenceWrapsAcrossPlusMinus180Degrees) {
  EXPECT_NEAR(angleDifference_rad(179.0 * kRad, -179.0 * kRad) / kRad, -2.0, 1e-9);
  EXPECT_NEAR(angleDifference_rad(-179.0 * kRad, 179.0 * kRad) / kRad, 2.0, 1e-9);
}

TEST(TableOne, KnownAngleErrorsGiveKnownMeanAbsoluteErrorsAndSpreads) {
  TableOne table;
  // Roll errors alternate +1° / -3° (|e| = 1, 3: mean 2), pitch +0.5° always, yaw 0; the truth
  // frame is a typical tool frame looking along +z with the path heading 40° in the image.
  for (int i = 0; i < 10; ++i) {
    const double roll_error = i % 2 == 0 ? 1.0 : -3.0;
    table.add(rpy(roll_error, 0.5, 40.0), rpy(0.0, 0.0, 40.0), 0.20 + (i % 2 == 0 ? 0.01 : -0.01));
  }
  const TableOneRow& row = table.row();
  EXPECT_EQ(row.samples(), 10);
  EXPECT_NEAR(row.roll_abs_deg.mean, 2.0, 1e-9);
  EXPECT_NEAR(row.roll_abs_deg.stddev(), std::sqrt(10.0 / 9.0), 1e-9);  // |e| - 2 = ±1, n - 1 = 9
  EXPECT_NEAR(row.pitch_abs_deg.mean, 0.5, 1e-9);
  EXPECT_NEAR(row.pitch_abs_deg.stddev(), 0.0, 1e-9);
  EXPECT_NEAR(row.yaw_abs_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(row.distance_cm.mean, 20.0, 1e-9);
  EXPECT_NEAR(row.distance_cm.stddev(), std::sqrt(10.0 / 9.0), 1e-9);
}

// A box face seen straight on at 1 m (normal towards the camera), 0.4 m x 0.3 m, optionally turned
// about the optical axis.
ObjectFace faceTurned(double about_z_deg) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(about_z_deg * kRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  FrameTruth truth;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  truth.object_pose = pose;
  truth.object_face_size_m = Eigen::Vector2d(0.4, 0.3);
  return *objectFace(truth);
}

// The reference pose a perfect fit would give on `face` at canonical heading `d`, with its tangent
// then turned by `yaw_deg` about the tool axis and its normal tilted by `tilt_deg` about the tangent.
SurfacePose perfectPose(const ObjectFace& face, const Eigen::Vector2d& d, double yaw_deg, double tilt_deg) {
  const Eigen::Vector3d t = TableOne::faceTangent(face, d);
  const Eigen::Vector3d turned = Eigen::AngleAxisd(yaw_deg * kRad, face.normal) * t;
  const Eigen::Vector3d normal = Eigen::AngleAxisd(tilt_deg * kRad, turned) * face.normal;
  SurfacePose pose;
  pose.status = PoseStatus::Valid;
  pose.tool_cam.orientation = Eigen::Quaterniond(toolFrame(normal, turned));
  pose.tool_cam.position = face.centre + 0.2 * normal;
  return pose;
}

TEST(TableOne, ANormalTiltedAboutTheTangentShowsAsRollErrorOnly) {
  const ObjectFace face = faceTurned(0.0);
  TableOne table;
  ASSERT_TRUE(table.addPose(perfectPose(face, Eigen::Vector2d::UnitX(), 0.0, 2.0), face, Eigen::Vector2d::UnitX()));
  EXPECT_NEAR(table.row().roll_abs_deg.mean, 2.0, 1e-9);
  EXPECT_NEAR(table.row().pitch_abs_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(table.row().yaw_abs_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(table.row().normal_error_deg.front(), 2.0, 1e-4);
  // The perpendicular distance from the true plane: 0.2 m along a normal 2° off.
  EXPECT_NEAR(table.row().distance_cm.mean, 20.0 * std::cos(2.0 * kRad), 1e-9);
}

TEST(TableOne, ANormalTiltedAcrossTheTangentShowsAsPitchError) {
  // Tilted about the tool's y axis (the normal leans along the path): pitch, not roll.
  const ObjectFace face = faceTurned(0.0);
  const Eigen::Vector2d d = Eigen::Vector2d::UnitX();
  SurfacePose pose = perfectPose(face, d, 0.0, 0.0);
  const Eigen::Matrix3d r = pose.tool_cam.rotation() * Eigen::AngleAxisd(2.0 * kRad, Eigen::Vector3d::UnitY());
  pose.tool_cam.orientation = Eigen::Quaterniond(r);
  TableOne table;
  ASSERT_TRUE(table.addPose(pose, face, d));
  EXPECT_NEAR(table.row().pitch_abs_deg.mean, 2.0, 1e-9);
  EXPECT_NEAR(table.row().roll_abs_deg.mean, 0.0, 1e-9);
}

TEST(TableOne, ATangentTurnedBy3DegreesGivesAYawErrorOf3Degrees) {
  // Along a sinusoid-like set of headings on a face turned 10° in the image: a perfect fit scores 0,
  // the same fit with its tangent turned by 3° scores 3° of yaw, whatever the heading.
  const ObjectFace face = faceTurned(10.0);
  TableOne perfect, yawed;
  for (int i = 0; i < 36; ++i) {
    const double a = i * 10.0 * kRad;
    const Eigen::Vector2d d(std::cos(a), 0.6 * std::sin(a));
    ASSERT_TRUE(perfect.addPose(perfectPose(face, d, 0.0, 0.0), face, d));
    ASSERT_TRUE(yawed.addPose(perfectPose(face, d, i % 2 ? 3.0 : -3.0, 0.0), face, d));
  }
  EXPECT_LT(perfect.row().yaw_abs_deg.mean, 1e-6);
  EXPECT_NEAR(yawed.row().yaw_abs_deg.mean, 3.0, 0.1);
  EXPECT_LT(yawed.row().roll_abs_deg.mean, 0.1);
  EXPECT_LT(yawed.row().pitch_abs_deg.mean, 0.1);
}

TEST(TableOne, AMapThatDoesNotTurnWithTheObjectShowsTheObjectsTurnAsYaw) {
  // The truth is the object's frame: a pose fitted as if the box had not turned (its tangent along
  // the unturned edges) is off by the box's 15° about the optical axis.
  const ObjectFace still = faceTurned(0.0), turned = faceTurned(15.0);
  TableOne table;
  const Eigen::Vector2d d(1.0, 0.3);
  ASSERT_TRUE(table.addPose(perfectPose(still, d, 0.0, 0.0), turned, d));
  EXPECT_NEAR(table.row().yaw_abs_deg.mean, 15.0, 1e-6);
}

TEST(TableOne, TheFaceTangentFollowsTheFacesOwnEdgesAndSize) {
  const ObjectFace face = faceTurned(90.0);  // the face's x edge along the camera's y axis
  EXPECT_TRUE(TableOne::faceTangent(face, Eigen::Vector2d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // A canonical diagonal is the face's diagonal: 0.4 m along x, 0.3 m along y.
  const Eigen::Vector3d diagonal = TableOne::faceTangent(faceTurned(0.0), Eigen::Vector2d(1.0, 1.0));
  EXPECT_TRUE(diagonal.isApprox(Eigen::Vector3d(0.8, 0.6, 0.0), 1e-12));
  FrameTruth no_object;
  EXPECT_FALSE(objectFace(no_object).has_value());
}

TEST(TableOne, ANormalOnlyTruthKeepsTheJudgedTangentAndDoesNotJudgeYaw) {
  const Eigen::Matrix3d reference = toolFrame(Eigen::Vector3d(0.05, 0.0, -1.0).normalized(), Eigen::Vector3d::UnitY());
  const Eigen::Matrix3d truth = TableOne::normalOnlyTruthFrame(Eigen::Vector3d(0.0, 0.0, -1.0), reference);
  EXPECT_TRUE(truth.col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_GT(truth.col(0).dot(reference.col(0)), 0.999);
  TableOne table;
  table.add(reference, truth, 0.2, false);
  EXPECT_EQ(table.row().samples(), 1);
  EXPECT_FALSE(table.row().yawJudged());
  EXPECT_NE(TableOne::formatRow("x", table.row()).find("n/a"), std::string::npos);
  EXPECT_NE(TableOne::jsonFields(table.row()).find("\"yaw_mae_deg\":null"), std::string::npos);
}

TEST(TableOne, NormalErrorPercentilesAreNearestRank) {
  TableOne table;
  for (int i = 1; i <= 100; ++i)
    table.add(toolFrame(Eigen::AngleAxisd(i * 0.1 * kRad, Eigen::Vector3d::UnitX()) * -Eigen::Vector3d::UnitZ(),
                        Eigen::Vector3d::UnitX()),
              toolFrame(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()), std::nan(""));
  EXPECT_NEAR(table.row().normalErrorQuantile_deg(0.5), 5.0, 1e-3);
  EXPECT_NEAR(table.row().normalErrorQuantile_deg(0.95), 9.5, 1e-3);
  EXPECT_NEAR(table.row().normalErrorQuantile_deg(1.0), 10.0, 1e-3);
}

TEST(TableOne, InvalidPosesAndUnknownTruthAreNotCompared) {
  TableOne table;
  SurfacePose invalid;  // zero value: invalid
  EXPECT_FALSE(table.addPose(invalid, faceTurned(0.0), Eigen::Vector2d::UnitX()));
  SurfacePose valid;
  valid.status = PoseStatus::Valid;
  EXPECT_FALSE(table.addPoseNormalOnly(valid, Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Zero()));
  EXPECT_FALSE(table.addPose(valid, faceTurned(0.0), Eigen::Vector2d::Zero()));  // no heading
  EXPECT_EQ(table.row().samples(), 0);
  // A comparison without a range reading counts for the angles, not the distance.
  table.add(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), std::nan(""));
  EXPECT_EQ(table.row().samples(), 1);
  EXPECT_EQ(table.row().distance_cm.count, 0);
}

TEST(TableOne, AHeadingLagOnASteepFlankIsYawNotRollOrPitch) {
  // The sim:back spikes (issue 16): at a turn of the path the executed tool heading lags the
  // reference's by up to 90°; where the surface is steep (a flank tilted 35°) differences of the
  // base-frame Euler angles turned that lag into ~70° of "roll" and "pitch". About the truth's own
  // axes the same pose is a pure yaw error, and with a normal-only truth (no object frame) no error.
  const Eigen::Vector3d flank = Eigen::AngleAxisd(35.0 * kRad, Eigen::Vector3d::UnitY()) * -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d along(1.0, 0.0, 0.0), across(0.0, 1.0, 0.0);
  const Eigen::Matrix3d truth = toolFrame(flank, along), lagging = toolFrame(flank, across);
  const RollPitchYaw a = rollPitchYaw(lagging), b = rollPitchYaw(truth);
  const double euler_roll_deg = std::abs(angleDifference_rad(a.roll_rad, b.roll_rad)) / kRad;
  const double euler_pitch_deg = std::abs(angleDifference_rad(a.pitch_rad, b.pitch_rad)) / kRad;
  EXPECT_GT(euler_roll_deg + euler_pitch_deg, 60.0);  // what the old comparison reported
  TableOne table;
  table.add(lagging, truth, 0.2);
  EXPECT_LT(table.row().roll_abs_deg.mean, 1e-6);
  EXPECT_LT(table.row().pitch_abs_deg.mean, 1e-6);
  EXPECT_NEAR(table.row().yaw_abs_deg.mean, 90.0, 1e-6);
  TableOne normal_only;
  normal_only.add(lagging, TableOne::normalOnlyTruthFrame(flank, lagging), 0.2, false);
  EXPECT_LT(normal_only.row().roll_abs_deg.mean + normal_only.row().pitch_abs_deg.mean, 1e-6);
}

TEST(TableOne, BeatingThePaperNeedsEveryFigureAtLeastAsGood) {
  const PaperTableOneRow* paper = paperTableOne("static-box");
  ASSERT_NE(paper, nullptr);
  EXPECT_EQ(paperTableOne("person"), nullptr);
  TableOne good;
  for (int i = 0; i < 4; ++i) good.add(rpy(0.1, 0.1, 40.1), rpy(0, 0, 40), 0.2 + 0.001 * (i % 2));
  EXPECT_TRUE(TableOne::beatsPaper(good.row(), *paper, 20.0));
  TableOne bad_pitch;
  for (int i = 0; i < 4; ++i) bad_pitch.add(rpy(0.1, 1.0, 40.1), rpy(0, 0, 40), 0.2);
  EXPECT_FALSE(TableOne::beatsPaper(bad_pitch.row(), *paper, 20.0));
  TableOne far;
  for (int i = 0; i < 4; ++i) far.add(rpy(0.1, 0.1, 40.1), rpy(0, 0, 40), 0.205);
  EXPECT_FALSE(TableOne::beatsPaper(far.row(), *paper, 20.0));  // 20.5 cm is farther off than 20.18
}

}  // namespace
}  // namespace bath
