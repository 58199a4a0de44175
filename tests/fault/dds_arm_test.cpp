// Fault injection over real DDS on loopback: a second, independent process (bath_dds_peer, its own
// IDL of geometry_msgs/PoseStamped) subscribes to the target pose, checks it and reports an executed
// pose. Killing it must disconnect the arm within 0.5 s and halt the engine; stopping the publisher
// must be noticed by the peer.
#include "support/engine_rig.h"

#if BATH_HAVE_DDS && defined(BATH_DDS_PEER_PATH)

#include "devices/dds/dds_arm.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace bath::test {
namespace {

using namespace std::chrono_literals;

// A domain id of our own, so parallel test runs on the machine do not see each other.
int testDomain() { return 100 + static_cast<int>(getpid() % 100); }

class PeerProcess {
 public:
  explicit PeerProcess(std::vector<std::string> args) {
    output_path_ = "/tmp/bath_dds_peer_" + std::to_string(getpid()) + "_" + std::to_string(counter_++) + ".out";
    args.insert(args.begin(), BATH_DDS_PEER_PATH);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, output_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, BATH_DDS_PEER_PATH, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~PeerProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    std::remove(output_path_.c_str());
  }
  bool started() const { return pid_ > 0; }
  // Exit code, or -1 if still running after `timeout`.
  int waitExit(std::chrono::milliseconds timeout) {
    const auto t0 = Clock::now();
    while (Clock::now() - t0 < timeout) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(5ms);
    }
    return -1;
  }
  void killHard() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    exited_ = true;
  }
  std::string output() const {
    std::ifstream in(output_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  static inline int counter_ = 0;
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string output_path_;
};

ArmOptions ddsOptions() {
  ArmOptions o;
  o.dds_domain_id = testDomain();
  o.dds_frame_id = "bath_base";
  return o;
}

bool waitConnected(DdsArm& arm, std::chrono::seconds timeout) {
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < timeout) {
    if (arm.feedback(Clock::now()).connection == ArmConnection::Connected) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

TEST(DdsArm, APeerProcessReceivesValidPosesWithTheRos2TypeAndFrame) {
  PeerProcess peer({"--domain", std::to_string(testDomain()), "--frame-id", "bath_base", "--count", "200"});
  ASSERT_TRUE(peer.started());
  DdsArm arm(ddsOptions());
  std::string error;
  ASSERT_TRUE(arm.start(&error)) << error;
  ASSERT_TRUE(waitConnected(arm, 20s)) << arm.feedback(Clock::now()).message << "\n" << peer.output();
  ArmCommand cmd;
  cmd.pose.position = {0.1, -0.2, 0.7};
  cmd.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  int code = -1;
  for (int i = 0; i < 1000 && code < 0; ++i) {
    cmd.stamp = Clock::now();
    cmd.sequence = static_cast<std::uint64_t>(i);
    arm.command(cmd);
    arm.feedback(Clock::now());
    code = peer.waitExit(10ms);
  }
  EXPECT_EQ(code, 0) << peer.output();
  EXPECT_NE(peer.output().find("received 200 poses, 0 invalid"), std::string::npos) << peer.output();
  // The peer reports the pose it was sent as its executed pose.
  const ArmFeedback fb = arm.feedback(Clock::now());
  ASSERT_TRUE(fb.executed_valid);
  EXPECT_LT((fb.executed.position - cmd.pose.position).norm(), 1e-12);
}

TEST(DdsArm, KillingThePeerMidStreamDisconnectsWithin500msAndHaltsTheEngine) {
  PeerProcess peer({"--domain", std::to_string(testDomain()), "--frame-id", "bath_base", "--count", "0"});
  ASSERT_TRUE(peer.started());
  DdsArm arm(ddsOptions());
  std::string error;
  ASSERT_TRUE(arm.start(&error)) << error;
  ASSERT_TRUE(waitConnected(arm, 20s)) << peer.output();
  DepthFramePtr frame;
  Engine engine(
      EngineConfig{}, [&] { return frame; }, std::make_unique<PlaneMapper>(), &arm,
      [](const Routine&) { return std::make_unique<StraightLineMotion>(0.125); });
  engine.loadRoutine(testRoutine());
  engine.start();
  std::uint64_t seq = 0;
  auto last_frame = Clock::time_point{};
  EngineSnapshot snap;
  auto cycle = [&] {
    const auto now = Clock::now();
    if (now - last_frame > 33ms) {
      auto f = std::make_shared<DepthFrame>();
      f->intrinsics = {8, 8, 5.0, 5.0, 4.0, 4.0};
      f->depth_m.assign(64, 1.0f);
      f->stamp = now;
      f->sequence = ++seq;
      frame = f;
      last_frame = now;
    }
    engine.runCycle(now);
    engine.snapshot(&snap);
    std::this_thread::sleep_for(10ms);
  };
  // Moving towards the routine's start (the peer started at (0, 0, 0.5)).
  for (int i = 0; i < 300 && snap.commanded_velocity_m_s.norm() < 0.02; ++i) cycle();
  ASSERT_GE(snap.commanded_velocity_m_s.norm(), 0.02) << snap.message;
  ASSERT_EQ(snap.arm, ArmConnection::Connected);

  peer.killHard();
  const auto killed = Clock::now();
  while (snap.arm == ArmConnection::Connected && Clock::now() - killed < 2s) cycle();
  const double noticed_s = std::chrono::duration<double>(Clock::now() - killed).count();
  EXPECT_LE(noticed_s, 0.5) << "peer loss noticed after " << noticed_s << " s";
  while (snap.commanded_velocity_m_s.norm() != 0.0 && Clock::now() - killed < 3s) cycle();
  const double halted_s = std::chrono::duration<double>(Clock::now() - killed).count();
  EXPECT_EQ(snap.commanded_velocity_m_s.norm(), 0.0);
  EXPECT_LE(halted_s, 0.5 + 0.3);
  std::printf("peer killed: loss noticed after %.3f s, commanded velocity zero after %.3f s\n", noticed_s, halted_s);
  EXPECT_EQ(snap.halt_reason, HaltReason::ArmDisconnected);
  EXPECT_NE(snap.message.find("peer lost"), std::string::npos) << snap.message;
  // And it stays halted: the arm got zero velocity from then on.
  for (int i = 0; i < 50; ++i) {
    cycle();
    EXPECT_EQ(arm.lastCommand().linear_velocity_m_s.norm(), 0.0);
  }
}

TEST(DdsArm, ThePeerNoticesWhenThePublisherGoesAway) {
  PeerProcess peer({"--domain", std::to_string(testDomain()), "--frame-id", "bath_base", "--count", "0",
                    "--lost-timeout", "0.5"});
  ASSERT_TRUE(peer.started());
  DdsArm arm(ddsOptions());
  std::string error;
  ASSERT_TRUE(arm.start(&error)) << error;
  ASSERT_TRUE(waitConnected(arm, 20s)) << peer.output();
  ArmCommand cmd;
  cmd.pose.position = {0.0, 0.0, 0.6};
  for (int i = 0; i < 50; ++i) {
    arm.command(cmd);
    std::this_thread::sleep_for(10ms);
  }
  arm.stop();
  EXPECT_EQ(peer.waitExit(3s), 3) << peer.output();
  EXPECT_NE(peer.output().find("publisher lost"), std::string::npos) << peer.output();
}

}  // namespace
}  // namespace bath::test

#endif
