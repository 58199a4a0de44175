// The session recorder: a short streaming run of the method engine on the simulated box and arm
// arrives in the database as a session with its samples (ground truth under the reference pose
// where the frame has it) and its start and stop events; the truth probe judges pixels correctly.
#include "devices/arm.h"
#include "devices/camera.h"
#include "devices/session_reader.h"
#include "devices/session_recorder.h"
#include "engine/engine_factory.h"
#include "engine/frame_truth_probe.h"
#include "engine/routine.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

namespace bath {
namespace {

std::string tempDb(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bath_recorder_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string db = (dir / name).string();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
  return db;
}

// A 4 x 4 frame of a plane at 1 m facing the camera, with its truth.
DepthFramePtr planeFrame(bool with_truth) {
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = {4, 4, 4.0, 4.0, 2.0, 2.0};
  frame->depth_m.assign(16, 1.02f);  // noisy
  if (with_truth) {
    auto truth = std::make_shared<FrameTruth>();
    truth->normals.assign(16, Eigen::Vector3f(0.0f, 0.0f, -1.0f));
    truth->depth_m.assign(16, 1.0f);
    frame->truth = truth;
  }
  return frame;
}

Pose toolAt(const Eigen::Vector3d& position) {
  Pose p;
  p.position = position;
  p.orientation = Eigen::Quaterniond(toolFrame(Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d::UnitX()));
  return p;
}

TEST(FrameTruthProbe, FindsTheTrueNormalAndNoiseFreePointUnderTheToolAxis) {
  const auto truth = truthUnderTool(*planeFrame(true), toolAt({0.0, 0.0, 0.8}), 0.2, Eigen::Isometry3d::Identity());
  ASSERT_TRUE(truth);
  EXPECT_NEAR((truth->normal - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 0.0, 1e-9);
  ASSERT_TRUE(truth->point);
  EXPECT_NEAR(truth->point->z(), 1.0, 1e-6);  // the noise-free depth, not the 1.02 m of the frame

  // In a base frame shifted by 1 m along x, the same tool (moved with it) sees the same pixel.
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  camera_to_base.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  const auto shifted = truthUnderTool(*planeFrame(true), toolAt({1.0, 0.0, 0.8}), 0.2, camera_to_base);
  ASSERT_TRUE(shifted && shifted->point);
  EXPECT_NEAR(shifted->point->x(), 1.0, 1e-6);

  EXPECT_FALSE(truthUnderTool(*planeFrame(false), toolAt({0.0, 0.0, 0.8}), 0.2, Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(truthUnderTool(*planeFrame(true), toolAt({5.0, 0.0, 0.8}), 0.2, Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(truthUnderTool(*planeFrame(true), toolAt({0.0, 0.0, -1.0}), 0.2, Eigen::Isometry3d::Identity()));
}

TEST(SessionRecorder, DeviceAndTimingFaultsAreFaultsOtherHaltsAreHalts) {
  EXPECT_EQ(sessionEventKindFor(HaltReason::ArmDisconnected), SessionEventKind::Fault);
  EXPECT_EQ(sessionEventKindFor(HaltReason::StaleCamera), SessionEventKind::Fault);
  EXPECT_EQ(sessionEventKindFor(HaltReason::RegionLost), SessionEventKind::Halt);
  EXPECT_EQ(sessionEventKindFor(HaltReason::StopCommand), SessionEventKind::Halt);
}

TEST(SessionRecorder, WithoutADatabaseNothingIsRecordedAndBeginSaysWhy) {
  SessionRecorder recorder;
  std::string error;
  // A regular file where the database's folder should be.
  const std::string not_a_dir = tempDb("not-a-folder");
  { std::ofstream(not_a_dir) << "x"; }
  EXPECT_FALSE(recorder.openStore(not_a_dir + "/sessions.db", &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(recorder.recording());
  EXPECT_EQ(recorder.begin(SessionInfo{}, &error), 0);
  EXPECT_NE(error.find("no sessions database"), std::string::npos) << error;
}

TEST(SessionRecorder, AStreamingRunArrivesWithSamplesTruthAndEvents) {
  const std::string db = tempDb("run.db");
  std::string error;
  SessionRecorder recorder;
  ASSERT_TRUE(recorder.openStore(db, &error)) << error;

  auto camera = makeCamera("sim:box-static", &error);
  ASSERT_TRUE(camera) << error;
  Camera* cam = camera.get();
  ArmOptions arm_options;
  arm_options.surface = [cam] { return cam->latest(); };
  arm_options.initial_pose.position = Eigen::Vector3d(0.0, 0.0, 0.5);
  auto arm = makeArm("sim", arm_options, &error);
  ASSERT_TRUE(arm) << error;
  ASSERT_TRUE(arm->start(&error)) << error;
  auto routine = routineForPath("sinusoid", &error);
  ASSERT_TRUE(routine) << error;

  EngineConfig config;
  config.camera_rate_hz = camera->nominalRateHz();
  auto engine = makeMethodEngine(config, [cam] { return cam->latest(); }, arm.get());
  engine->setRecordSink(recorder.sink());
  camera->start();
  for (int i = 0; i < 300 && !camera->latest(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(camera->latest());

  SessionInfo info;
  info.experiment = "recorder-test";
  info.camera_spec = "sim:box-static";
  info.arm_spec = "sim";
  const std::int64_t id = recorder.begin(info, &error);
  ASSERT_GT(id, 0) << error;
  EXPECT_EQ(recorder.activeSession(), id);
  engine->loadRoutine(*routine);
  engine->start();
  engine->startThread();
  // About a second of washing (the approach comes first); a loaded machine (sanitizers, a parallel
  // test) may take longer to get there or hold for a late frame, so wait on the state, not the clock.
  int running_polls = 0;
  for (int i = 0; i < 3000 && running_polls < 100; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (engine->state() == EngineState::Running) ++running_polls;
  }
  EXPECT_GE(running_polls, 100) << "the engine was not washing for a second within 30 s";
  engine->stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  engine->stopThread();
  camera->stop();
  recorder.end("test over");  // a no-op when the recorder already ended it on the held stop
  ASSERT_TRUE(recorder.flush(&error)) << error;
  EXPECT_EQ(recorder.activeSession(), 0);
  EXPECT_EQ(recorder.droppedRecords(), 0u);

  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  const auto session = reader->session(id, &error);
  ASSERT_TRUE(session) << error;
  EXPECT_EQ(session->experiment, "recorder-test");
  EXPECT_FALSE(session->ended_utc.empty());
  // "stopped; washed=… skipped_unseen=…": the word, then what of the path was washed.
  EXPECT_TRUE(session->end_reason.rfind("stopped; washed=", 0) == 0 || session->end_reason == "test over")
      << session->end_reason;

  const auto samples = reader->samples(id, &error);
  ASSERT_TRUE(error.empty()) << error;
  // One sample per engine cycle (100 Hz) for about three seconds.
  ASSERT_GT(samples.size(), 100u);
  EXPECT_EQ(static_cast<std::uint64_t>(samples.size()), recorder.samplesRecorded());
  long with_truth = 0, with_reference = 0, with_executed = 0, with_range = 0, running = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SessionSample& s = samples[i];
    EXPECT_EQ(s.seq, static_cast<std::int64_t>(i));
    if (i > 0) {
      EXPECT_GE(s.t_s, samples[i - 1].t_s);
    }
    if (std::string(s.state) == "running") ++running;
    if (s.executed) ++with_executed;
    if (std::isfinite(s.distance_m)) ++with_range;
    if (!s.reference) continue;
    ++with_reference;
    if (!s.truth_normal) continue;
    ++with_truth;
    ASSERT_TRUE(s.truth_point);
    // The box face's true normal is close to the reference's surface normal (-z of the tool).
    const Eigen::Vector3d ref_normal = -(s.reference->orientation * Eigen::Vector3d::UnitZ());
    EXPECT_GT(ref_normal.dot(*s.truth_normal), std::cos(5.0 * M_PI / 180.0));
    // The tool stands off the true surface by about the routine's 0.20 m.
    const double off = (s.reference->position - *s.truth_point).dot(*s.truth_normal);
    EXPECT_NEAR(off, routine->standoff_m, 0.02);
  }
  EXPECT_GT(running, 50);
  EXPECT_GT(with_reference, 50);
  EXPECT_GT(with_truth, with_reference * 9 / 10);
  EXPECT_GT(with_executed, 100);
  EXPECT_GT(with_range, 50);

  const auto events = reader->events(id, &error);
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events.front().kind, SessionEventKind::Start);
  EXPECT_EQ(events.front().t_s, 0.0);
  EXPECT_EQ(events.back().kind, SessionEventKind::Stop);
  bool saw_routine_loaded = false;
  for (const SessionEvent& e : events)
    if (e.kind == SessionEventKind::Note && e.reason.find("routine loaded") != std::string::npos) saw_routine_loaded = true;
  EXPECT_TRUE(saw_routine_loaded);
  EXPECT_EQ(reader->integrityCheck(), "ok");
}

TEST(SessionRecorder, LiveCyclesFlowWithoutASessionAndAreBounded) {
  SessionRecorderConfig config;
  config.live_capacity = 16;
  SessionRecorder recorder(config);
  for (int i = 0; i < 40; ++i) {
    CycleRecord r;
    r.cycle = static_cast<std::uint64_t>(i);
    r.time = Clock::now();
    r.cycle_us = 250.0;
    ASSERT_TRUE(recorder.sink()->cycles.push(std::move(r)));
  }
  std::string error;
  ASSERT_TRUE(recorder.flush(&error));
  const auto live = recorder.takeLive();
  ASSERT_EQ(live.size(), 16u);  // the newest 16
  EXPECT_EQ(live.back().sample.seq, 39);
  EXPECT_DOUBLE_EQ(live.back().sample.cycle_ms, 0.25);
  EXPECT_EQ(live.back().sample.session_id, 0);
  EXPECT_TRUE(recorder.takeLive().empty());
}

}  // namespace
}  // namespace bath
