// The executed row of Table I can fail: an arm that lags more tracks the object worse, and the
// range finder reads the stand-off along the tool axis.
#include "devices/box_scene.h"
#include "devices/executed_experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace bath {
namespace {

ExecutedExperimentConfig boxRun(double lag_s) {
  ExecutedExperimentConfig c;
  c.camera_spec = "sim:box-moving";
  c.duration_s = 7.0;  // the approach (about 3.4 s), then the plan while the box turns fastest about y
  c.arm.lag_s = lag_s;
  std::string error;
  auto routine = routineForPath("sinusoid", &error);
  EXPECT_TRUE(routine) << error;
  routine->standoff_m = 0.20;
  routine->region_spec = "box:-0.6,0.6,-0.6,0.6,0.5,1.5";
  routine->repetitions = 100;
  c.routine = *routine;
  const auto scene = std::make_shared<BoxScene>(BoxMotion::Moving);
  c.object_face = [scene](double t) {
    FrameTruth truth;
    truth.object_pose = scene->frontFacePose(t);
    truth.object_face_size_m = scene->faceSize_m();
    return objectFace(truth);
  };
  return c;
}

// The normal's share of the error: yaw is dominated by the tool's turns at the ends of a pass,
// which the arm's angular-speed limit sets, not its lag.
double tiltError(const TableOneRow& row) { return row.roll_abs_deg.mean + row.pitch_abs_deg.mean; }

TEST(ExecutedExperiment, AnArmLagging50MsMoreTracksTheObjectWorse) {
  ExecutedExperimentResult fast, slow;
  std::string error;
  ASSERT_TRUE(runExecutedExperiment(boxRun(0.05), &fast, &error)) << error;
  ASSERT_TRUE(runExecutedExperiment(boxRun(0.10), &slow, &error)) << error;
  ASSERT_GT(fast.judged_cycles, 250);
  ASSERT_GT(slow.judged_cycles, 250);
  ASSERT_TRUE(fast.executed.row().yawJudged());
  // The box turns up to 4.7°/s: 50 ms more lag leaves the tool up to 0.23° further behind the face
  // (measured: 0.40° -> 0.46° over roll + pitch). The run is deterministic (simulated clock, seeded
  // noise), so a fixed margin holds.
  const double e_fast = tiltError(fast.executed.row()), e_slow = tiltError(slow.executed.row());
  EXPECT_GT(e_slow, e_fast + 0.03) << "lag 0.05 s: " << e_fast << " deg, lag 0.10 s: " << e_slow << " deg";
  // The HC-SR04 along the tool axis reads about the stand-off.
  EXPECT_NEAR(fast.executed.row().distance_cm.mean, 20.0, 1.0);
  EXPECT_GT(fast.executed.row().distance_cm.count, fast.judged_cycles / 2);
}

// The yaw column: with the tool held along the face's x axis (the paper's frame) the arm's heading
// follows the box; with the tool heading along the sinusoid it turns at each crest of the wave at
// the planner's 1 rad/s and lags behind, which the same column shows as a much larger error.
TEST(ExecutedExperiment, TheToolsHeadingShowsInTheYawColumn) {
  ExecutedExperimentConfig axis = boxRun(0.05), along_path = boxRun(0.05);
  for (ExecutedExperimentConfig* c : {&axis, &along_path}) {
    c->engine.map_rotation = MapRotation::PrincipalAxis;
    c->engine.face_plane_map = true;
  }
  axis.engine.heading = ToolHeading::RegionAxis;
  along_path.engine.heading = ToolHeading::AlongPath;
  ExecutedExperimentResult a, p;
  std::string error;
  ASSERT_TRUE(runExecutedExperiment(axis, &a, &error)) << error;
  ASSERT_TRUE(runExecutedExperiment(along_path, &p, &error)) << error;
  ASSERT_TRUE(a.executed.row().yawJudged());
  ASSERT_TRUE(p.executed.row().yawJudged());
  EXPECT_LT(a.executed.row().yaw_abs_deg.mean, 0.5);
  EXPECT_GT(p.executed.row().yaw_abs_deg.mean, 3.0 * a.executed.row().yaw_abs_deg.mean + 0.5);
  // The plane map's reference follows the turning face's own axis too.
  EXPECT_LT(a.reference.row().yaw_abs_deg.mean, 0.5);
}

TEST(ExecutedExperiment, ARealCameraIsRefused) {
  ExecutedExperimentConfig c = boxRun(0.05);
  c.camera_spec = "pcd:/nonexistent";
  ExecutedExperimentResult r;
  std::string error;
  EXPECT_FALSE(runExecutedExperiment(c, &r, &error));
  EXPECT_FALSE(error.empty());
}

}  // namespace
}  // namespace bath
