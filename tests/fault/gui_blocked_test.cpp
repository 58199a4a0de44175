// Fault injection with real threads: the engine thread keeps halting the arm while the thread
// that plays the GUI is blocked for 500 ms (holding its own lock, reading no snapshots).
#include "support/engine_rig.h"

#include "engine/latest_slot.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <thread>

namespace bath::test {
namespace {

using namespace std::chrono_literals;

// A 30 Hz camera thread that can be frozen, publishing through the same slot type as real cameras.
class PacedFrames {
 public:
  PacedFrames() {
    thread_ = std::thread([this] {
      std::uint64_t seq = 0;
      while (!quit_) {
        if (!frozen_) {
          auto f = std::make_shared<DepthFrame>();
          f->intrinsics = {8, 8, 5.0, 5.0, 4.0, 4.0};
          f->depth_m.assign(64, 1.0f);
          f->stamp = Clock::now();
          f->sequence = ++seq;
          slot_.publish(std::move(f));
        }
        std::this_thread::sleep_for(33ms);
      }
    });
  }
  ~PacedFrames() {
    quit_ = true;
    thread_.join();
  }
  DepthFramePtr latest() const { return slot_.latest(); }
  void freeze() { frozen_ = true; }

 private:
  LatestSlot<DepthFrame> slot_;
  std::atomic<bool> frozen_{false}, quit_{false};
  std::thread thread_;
};

struct ThreadedRig {
  ThreadedRig() : arm(EngineRig::armConfig()) {
    std::string error;
    arm.start(&error);
    engine = std::make_unique<Engine>(
        EngineConfig{}, [this] { return frames.latest(); }, std::make_unique<PlaneMapper>(), &arm,
        [](const Routine&) { return std::make_unique<StraightLineMotion>(0.125); });
    engine->loadRoutine(testRoutine());
    engine->start();
    engine->startThread();
  }
  ~ThreadedRig() { engine->stopThread(); }
  double commandedSpeed() const {
    const ArmCommand c = arm.lastCommand();
    return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
  }
  // Waits (polling the arm, never the engine) until the commanded velocity is zero; returns how long.
  double waitForZero(double limit_s) const {
    const auto t0 = Clock::now();
    while (commandedSpeed() != 0.0 && Clock::now() - t0 < std::chrono::duration<double>(limit_s))
      std::this_thread::sleep_for(1ms);
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  PacedFrames frames;
  SimulatedArm arm;
  std::unique_ptr<Engine> engine;
};

void waitUntilMoving(const ThreadedRig& rig) {
  const auto t0 = Clock::now();
  while (rig.commandedSpeed() < 0.01 && Clock::now() - t0 < 5s) std::this_thread::sleep_for(5ms);
  ASSERT_GE(rig.commandedSpeed(), 0.01) << "the engine thread never got the arm moving";
}

// Scheduling slack on a shared 2-core machine, on top of the 0.3 s halt.
constexpr double kSlack_s = 0.1;

TEST(GuiBlocked, StopPressedThenGuiBlocksFor500msStillHaltsTheArm) {
  ThreadedRig rig;
  waitUntilMoving(rig);
  std::mutex gui_lock;
  std::atomic<bool> gui_blocked{false};
  std::thread gui([&] {
    std::lock_guard lock(gui_lock);
    rig.engine->stop();
    gui_blocked = true;
    std::this_thread::sleep_for(500ms);  // the GUI thread hangs: no repaint, no snapshot reads
    gui_blocked = false;
  });
  while (!gui_blocked) std::this_thread::yield();
  const double took_s = rig.waitForZero(1.0);
  const bool still_blocked = gui_blocked;
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_LE(took_s, 0.3 + kSlack_s);
  EXPECT_TRUE(still_blocked) << "the halt should complete while the GUI is still blocked";
  gui.join();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
}

TEST(GuiBlocked, StaleCameraWhileGuiBlocksFor500msHaltsTheArm) {
  ThreadedRig rig;
  waitUntilMoving(rig);
  std::atomic<bool> gui_blocked{true};
  std::thread gui([&] {
    std::this_thread::sleep_for(500ms);
    gui_blocked = false;
  });
  rig.frames.freeze();
  const double took_s = rig.waitForZero(1.0);
  const bool still_blocked = gui_blocked;
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EXPECT_LE(took_s, 0.1 + 0.3 + kSlack_s);
  EXPECT_TRUE(still_blocked);
  gui.join();
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.commandedSpeed(), 0.0);
  EngineSnapshot s;
  ASSERT_TRUE(rig.engine->snapshot(&s));
  EXPECT_EQ(s.halt_reason, HaltReason::StaleCamera);
}

}  // namespace
}  // namespace bath::test
