// The arm in the camera's view, on the method engine over the simulated box with the arm drawn
// into every frame: with the self-filter no pose is ever fitted on the arm's own pixels (without it
// some are: the check can fail); an arm that stops reporting its pose halts the engine with the
// reason, never an unfiltered frame; a target hidden longer than the surface memory keeps is
// refused with its reason, and no pose lands on the arm meanwhile.
#include "devices/box_scene.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "engine/engine_factory.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <chrono>

namespace bath {
namespace {

// The simulated arm, whose pose reports can fall silent while it stays connected (a robot driver
// that stops publishing its joint states).
class SilenceableArm final : public Arm {
 public:
  explicit SilenceableArm(SimulatedArmConfig config) : sim(std::move(config)) {}
  std::string description() const override { return "simulated arm whose pose reports can stop"; }
  bool start(std::string* error) override { return sim.start(error); }
  void stop() override { sim.stop(); }
  void command(const ArmCommand& cmd) override { sim.command(cmd); }
  ArmFeedback feedback(Clock::time_point now) override {
    ArmFeedback f = sim.feedback(now);
    if (silent) f.executed_valid = false;
    return f;
  }
  ArmCommand lastCommand() const override { return sim.lastCommand(); }
  SimulatedArm sim;
  bool silent = false;
};

class ArmViewRig {
 public:
  explicit ArmViewRig(bool self_filter, RobotSelfFilterConfig filter_config = {})
      : camera_(std::make_unique<BoxScene>(BoxMotion::Static), 30.0, 7, NoiseMode::KinectV2), arm_(armConfig()) {
    std::string error;
    auto model = RobotModel::load(RobotModel::defaultPath(), &error);
    EXPECT_NE(model, nullptr) << error;
    camera_.setRobot(model, RobotMount{}, [this](Clock::time_point t, Pose* p) { return arm_.sim.executedAt(t, p); });
    EXPECT_TRUE(arm_.start(&error)) << error;
    engine_ = makeMethodEngine(EngineConfig{}, [this] { return frame_; }, &arm_);
    if (self_filter) engine_->setSelfFilter(std::make_unique<RobotSelfFilter>(model, filter_config));
    auto routine = routineForPath("sinusoid", &error);
    routine->duration_s = 30.0;
    // The paper's Cartesian region around the face, deep enough to take in the arm before it: the
    // body-shaped back preset has no body to find in a box that the arm cuts across.
    routine->region_spec = "box:-0.3,0.3,-0.25,0.25,0.5,1.5";
    engine_->loadRoutine(*routine);
    engine_->start();
  }
  SimulatedArmConfig armConfig() {
    SimulatedArmConfig c;
    // Beside the box's face, low: the arm (which reaches in from the upper right) leaves it in view.
    c.initial_pose.position = Eigen::Vector3d(-0.1, 0.25, 0.8);
    c.surface = [this] { return frame_; };
    return c;
  }
  void cycle() {
    now_ += std::chrono::milliseconds(10);
    if (cycles_++ % 3 == 0) frame_ = camera_.renderFrame(sequence_++, now_);
    engine_->runCycle(now_);
    while (auto e = engine_->popEvent()) events.push_back(*e);
  }
  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 100.0); ++i) cycle();
  }
  bool sawEvent(const std::string& text) const {
    for (const auto& e : events)
      if (e.message.find(text) != std::string::npos) return true;
    return false;
  }
  double commandedSpeed() const { return arm_.lastCommand().linear_velocity_m_s.norm(); }

  Engine& engine() { return *engine_; }
  SilenceableArm& arm() { return arm_; }
  std::vector<EngineEvent> events;

 private:
  SimulatedCamera camera_;
  SilenceableArm arm_;
  std::unique_ptr<Engine> engine_;
  DepthFramePtr frame_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  std::uint64_t sequence_ = 0;
  std::uint64_t cycles_ = 0;
};

TEST(ArmInView, WithTheSelfFilterNoPoseIsFittedOnTheArmAndWithoutItSomeAre) {
  ArmViewRig filtered(true);
  filtered.run(8.0);
  const ArmViewFigures on = filtered.engine().armViewFigures();
  EXPECT_GT(on.poses_judged, 30u);
  EXPECT_EQ(on.poses_on_robot_pixels, 0u);
  EXPECT_EQ(on.filter_faults, 0u);
  EXPECT_GT(on.target_cycles, 0u);

  ArmViewRig unfiltered(false);
  unfiltered.run(8.0);
  const ArmViewFigures off = unfiltered.engine().armViewFigures();
  EXPECT_GT(off.poses_judged, 10u);
  EXPECT_GT(off.poses_on_robot_pixels, off.poses_judged / 10) << "the arm hides the target: poses on it are expected";
}

TEST(ArmInView, AnArmThatStopsReportingItsPoseHaltsTheEngineWithTheReason) {
  ArmViewRig rig(true);
  for (int i = 0; i < 1000 && !(rig.commandedSpeed() > 0.01); ++i) rig.cycle();
  ASSERT_GT(rig.commandedSpeed(), 0.01) << "the arm never got moving";
  rig.arm().silent = true;
  rig.run(0.1 + 0.034 + 0.3 + 0.05);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_TRUE(rig.sawEvent("self-filter: the newest robot pose is")) << "no halt said why";
  EngineSnapshot s;
  ASSERT_TRUE(rig.engine().snapshot(&s));
  EXPECT_NE(s.message.find("robot pose"), std::string::npos) << s.message;
  EXPECT_GE(rig.engine().armViewFigures().filter_faults, 1u);
  // It stays halted while the poses stay away: the plan does not move on past "unseen" ground.
  const double progress = s.progress;
  rig.run(1.0);
  ASSERT_TRUE(rig.engine().snapshot(&s));
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_EQ(s.progress, progress);
}

TEST(ArmInView, ATargetHiddenLongerThanTheMemoryKeepsIsRefusedWithTheReasonAndNoPoseLandsOnTheArm) {
  RobotSelfFilterConfig config;
  config.memory_max_age_s = 0.2;  // shorter than the sponge takes to pass over a window
  config.ring_max_age_s = 0.3;    // and so is what the ring rule keeps (the box keeps still)
  config.max_remembered_fraction = 1.0;
  ArmViewRig rig(true, config);
  rig.run(8.0);
  EXPECT_TRUE(rig.sawEvent("hidden by the arm for")) << "no refusal said the arm hid the target";
  const ArmViewFigures f = rig.engine().armViewFigures();
  EXPECT_GT(f.hidden_refusals + f.hidden_cycles, 0u);
  EXPECT_EQ(f.poses_on_robot_pixels, 0u);
}

}  // namespace
}  // namespace bath
