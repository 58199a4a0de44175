// The engine cycle end to end without a thread: plane mapper, straight-line motion, simulated arm.
#include "support/engine_rig.h"

#include <gtest/gtest.h>

namespace bath::test {
namespace {

TEST(EngineCycle, TracksTheRoutineAndPublishesTheSnapshot) {
  EngineRig rig;
  rig.run(2.0);
  const EngineSnapshot s = rig.snap();
  EXPECT_EQ(s.state, EngineState::Running);
  EXPECT_TRUE(s.approached);
  EXPECT_GT(s.progress, 0.2);
  EXPECT_TRUE(s.target_valid);
  EXPECT_TRUE(s.executed_valid);
  EXPECT_LT((s.executed.position - s.target.position).norm(), 0.02);
  ASSERT_TRUE(s.preview_path);
  EXPECT_FALSE(s.preview_path->empty());
  EXPECT_EQ(s.routine_name, "straight");
  EXPECT_EQ(s.cycle, 200u);
  EXPECT_GE(s.frames, 50u);  // the rig's camera ticks every 40 ms (10 ms cycles)
}

TEST(EngineCycle, FinishesTheRoutineAndHolds) {
  EngineRig rig(0.5);
  rig.run(3.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Finished);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_NEAR(rig.snap().progress, 1.0, 1e-9);
}

TEST(EngineCycle, PauseHaltsAndStartResumesWhereItPaused) {
  EngineRig rig;
  rig.run(1.0);
  rig.engine().pause();
  rig.run(1.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Paused);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  const double paused_progress = rig.snap().progress;
  rig.engine().start();
  rig.run(1.0);
  EXPECT_EQ(rig.engine().state(), EngineState::Running);
  EXPECT_GT(rig.snap().progress, paused_progress);
}

TEST(EngineCycle, LoadingARoutineWhileMovingIsRefused) {
  EngineRig rig;
  rig.run(1.0);
  rig.engine().loadRoutine(testRoutine());
  rig.cycle();
  bool refused = false;
  while (auto ev = rig.engine().popEvent())
    refused = refused || (ev->kind == EngineEventKind::CommandRefused && ev->message.find("load") != std::string::npos);
  EXPECT_TRUE(refused);
  EXPECT_EQ(rig.engine().state(), EngineState::Running);
}

TEST(EngineCycle, AnEngineWithoutDevicesStaysStoppedAndLatchesStop) {
  Engine engine;
  engine.runCycle(Clock::now());
  EXPECT_EQ(engine.state(), EngineState::Stopped);
  engine.stop();
  engine.stop();
  EXPECT_EQ(engine.stopCount(), 2u);
  EXPECT_EQ(engine.state(), EngineState::Stopped);
}

}  // namespace
}  // namespace bath::test
