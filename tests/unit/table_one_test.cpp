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

TEST(TableOne, ANormalTiltedAboutTheTangentShowsAsRollErrorOnly) {
  // Tool frame x = tangent: tilting the normal about the tangent turns the frame about its x axis.
  const Eigen::Vector3d true_normal(0.0, 0.0, -1.0);
  const Eigen::Vector3d tangent(1.0, 0.0, 0.0);
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(2.0 * kRad, tangent) * true_normal;
  SurfacePose pose;
  pose.status = PoseStatus::Valid;
  pose.tool_cam.orientation = Eigen::Quaterniond(toolFrame(tilted, tangent));
  pose.tool_cam.position = Eigen::Vector3d(0.0, 0.0, 1.0) + 0.2 * tilted;
  TableOne table;
  ASSERT_TRUE(table.addPose(pose, true_normal, Eigen::Vector3d(0.0, 0.0, 1.0)));
  EXPECT_NEAR(table.row().roll_abs_deg.mean, 2.0, 1e-9);
  EXPECT_NEAR(table.row().pitch_abs_deg.mean, 0.0, 1e-9);
  EXPECT_NEAR(table.row().yaw_abs_deg.mean, 0.0, 1e-9);
  // The perpendicular distance from the true plane: 0.2 m along a normal 2° off.
  EXPECT_NEAR(table.row().distance_cm.mean, 20.0 * std::cos(2.0 * kRad), 1e-9);
}

TEST(TableOne, TheTruthFrameKeepsTheReferenceTangentAndTakesTheTrueNormal) {
  const Eigen::Matrix3d reference = toolFrame(Eigen::Vector3d(0.05, 0.0, -1.0).normalized(), Eigen::Vector3d::UnitY());
  const Eigen::Matrix3d truth = TableOne::truthFrame(Eigen::Vector3d(0.0, 0.0, -1.0), reference);
  EXPECT_TRUE(truth.col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_GT(truth.col(0).dot(reference.col(0)), 0.999);
}

TEST(TableOne, InvalidPosesAndUnknownTruthAreNotCompared) {
  TableOne table;
  SurfacePose invalid;  // zero value: invalid
  EXPECT_FALSE(table.addPose(invalid, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()));
  SurfacePose valid;
  valid.status = PoseStatus::Valid;
  EXPECT_FALSE(table.addPose(valid, Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Zero()));
  EXPECT_EQ(table.row().samples(), 0);
  // A comparison without a range reading counts for the angles, not the distance.
  table.add(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), std::nan(""));
  EXPECT_EQ(table.row().samples(), 1);
  EXPECT_EQ(table.row().distance_cm.count, 0);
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
