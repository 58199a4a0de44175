// Playback of recorded sequences (pace, loop, pause, single-step), the recorder, the spec strings.
#include "camera_test_support.h"

#include "devices/camera.h"
#include "devices/recorder.h"
#include "devices/recording_sequence.h"
#include "devices/recording_writer.h"
#include "devices/sequence_camera.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace bath;
using namespace std::chrono_literals;

namespace {

// Writes a recording of n synthetic frames gap_ms apart and returns its folder.
std::string writeRecording(const std::string& name, int n, int gap_ms) {
  const auto dir = bath::test::scratchDir(name) / "rec";
  std::string error;
  auto writer = RecordingWriter::create(dir.string(), "synthetic", &error);
  EXPECT_TRUE(writer) << error;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    DepthFrame f = bath::test::syntheticFrame(static_cast<std::uint64_t>(i));
    f.stamp = t0 + std::chrono::milliseconds(gap_ms * i);
    EXPECT_TRUE(writer->write(f, &error)) << error;
  }
  EXPECT_TRUE(writer->finish(0, &error)) << error;
  return dir.string();
}

std::unique_ptr<SequenceCamera> player(const std::string& dir, PlaybackPace pace, LoopMode loop) {
  std::string error;
  auto seq = openSequence(dir, &error);
  EXPECT_TRUE(seq) << error;
  CameraOptions options;
  options.pace = pace;
  options.loop = loop;
  return std::make_unique<SequenceCamera>(std::move(seq), options);
}

bool waitFor(const std::function<bool()>& condition, std::chrono::milliseconds timeout = 5000ms) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

}  // namespace

TEST(CameraPlayback, fast_playback_delivers_every_frame_in_order_then_reports_the_end) {
  const std::string dir = writeRecording("fast", 5, 100);
  auto cam = player(dir, PlaybackPace::AsFastAsPossible, LoopMode::Once);
  std::vector<std::uint64_t> seen;
  std::mutex m;
  cam->setFrameListener([&](const DepthFramePtr& f) {
    std::lock_guard lock(m);
    seen.push_back(f->sequence);
  });
  const auto t0 = std::chrono::steady_clock::now();
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->status().state == SourceState::Ended; }));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 400ms);  // 5 frames 100 ms apart, not waited for
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_NE(cam->status().message.find("5 frames"), std::string::npos) << cam->status().message;
  ASSERT_TRUE(cam->latest());
  EXPECT_EQ(cam->latest()->sequence, 4u);
  // Starting an ended source plays it again from the first frame.
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->status().state == SourceState::Ended && cam->framesProduced() == 5; }));
  std::lock_guard lock(m);
  EXPECT_EQ(seen.size(), 10u);
  EXPECT_EQ(seen[5], 0u);
}

TEST(CameraPlayback, recorded_rate_playback_keeps_the_recorded_gaps_and_speed_scales_them) {
  const std::string dir = writeRecording("rate", 4, 100);
  auto cam = player(dir, PlaybackPace::RecordedRate, LoopMode::Once);
  auto t0 = std::chrono::steady_clock::now();
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->status().state == SourceState::Ended; }));
  const auto normal = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(normal, 290ms);  // three gaps of 100 ms before the last frame
  cam->stop();
  auto fast = player(dir, PlaybackPace::RecordedRate, LoopMode::Once);
  fast->setPace(PlaybackPace::RecordedRate, 4.0);
  t0 = std::chrono::steady_clock::now();
  fast->start();
  ASSERT_TRUE(waitFor([&] { return fast->status().state == SourceState::Ended; }));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, normal);
}

TEST(CameraPlayback, looping_playback_wraps_around_with_increasing_sequence_numbers) {
  const std::string dir = writeRecording("loop", 3, 10);
  auto cam = player(dir, PlaybackPace::AsFastAsPossible, LoopMode::Loop);
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->framesProduced() >= 10; }));
  EXPECT_EQ(cam->status().state, SourceState::Running);
  cam->stop();
  EXPECT_EQ(cam->status().state, SourceState::Stopped);
  EXPECT_GE(cam->latest()->sequence, 9u);
}

TEST(CameraPlayback, a_paused_source_produces_exactly_one_frame_per_single_step) {
  const std::string dir = writeRecording("step", 5, 10);
  auto cam = player(dir, PlaybackPace::AsFastAsPossible, LoopMode::Once);
  cam->setPaused(true);
  cam->start();
  EXPECT_EQ(cam->status().state, SourceState::Paused);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(cam->framesProduced(), 0u);
  cam->stepOnce();
  ASSERT_TRUE(waitFor([&] { return cam->framesProduced() == 1; }));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(cam->framesProduced(), 1u);
  cam->stepOnce();
  cam->stepOnce();
  ASSERT_TRUE(waitFor([&] { return cam->framesProduced() == 3; }));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(cam->framesProduced(), 3u);
  EXPECT_EQ(cam->latest()->sequence, 2u);
  cam->setPaused(false);
  ASSERT_TRUE(waitFor([&] { return cam->status().state == SourceState::Ended; }));
  EXPECT_EQ(cam->framesProduced(), 5u);
}

TEST(CameraPlayback, a_bad_frame_mid_sequence_puts_the_source_in_error_naming_the_file) {
  const std::string dir = writeRecording("bad_mid", 3, 10);
  std::filesystem::resize_file(std::filesystem::path(dir) / "depth_000001.f32", 10);
  auto cam = player(dir, PlaybackPace::AsFastAsPossible, LoopMode::Once);
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->status().state == SourceState::Error; }));
  EXPECT_NE(cam->status().message.find("depth_000001.f32"), std::string::npos) << cam->status().message;
  EXPECT_EQ(cam->latest()->sequence, 0u);  // the good frame before stays available
}

TEST(CameraPlayback, recorder_counts_every_frame_it_drops_when_the_disk_falls_behind) {
  const auto dir = bath::test::scratchDir("drops") / "rec";
  std::string error;
  auto writer = RecordingWriter::create(dir.string(), "burst", &error);
  ASSERT_TRUE(writer) << error;
  Recorder recorder(std::move(writer), 2);
  auto frame = std::make_shared<const DepthFrame>(bath::test::syntheticFrame(0));
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) recorder.offer(frame);  // far faster than 0.9 MB writes
  const auto offer_time = std::chrono::steady_clock::now() - t0;
  ASSERT_TRUE(recorder.finish(&error)) << error;
  EXPECT_EQ(recorder.offered(), 200u);
  EXPECT_GT(recorder.dropped(), 0u);
  EXPECT_EQ(recorder.written() + recorder.dropped(), 200u);
  EXPECT_LT(offer_time, 100ms);  // never waited for the disk
  auto seq = RecordingSequence::open(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_EQ(seq->size(), recorder.written());
  EXPECT_EQ(seq->droppedFrames(), recorder.dropped());
}

TEST(CameraPlayback, recording_a_simulated_camera_through_its_listener_keeps_its_frames) {
  const auto dir = bath::test::scratchDir("sim_record") / "rec";
  std::string error;
  auto cam = makeCamera("sim:box-moving", &error);
  ASSERT_TRUE(cam) << error;
  auto writer = RecordingWriter::create(dir.string(), cam->description(), &error);
  ASSERT_TRUE(writer) << error;
  Recorder recorder(std::move(writer));
  cam->setFrameListener(recorder.listener());
  cam->start();
  ASSERT_TRUE(waitFor([&] { return recorder.offered() >= 5; }));
  cam->stop();
  cam->setFrameListener(nullptr);
  ASSERT_TRUE(recorder.finish(&error)) << error;
  auto seq = RecordingSequence::open(dir.string(), &error);
  ASSERT_TRUE(seq) << error;
  EXPECT_EQ(seq->size() + seq->droppedFrames(), recorder.offered());
  auto f = seq->read(seq->size() - 1, &error);
  ASSERT_TRUE(f) << error;
  ASSERT_TRUE(f->truth && f->truth->object_pose);  // the box pose travels with the recording
  EXPECT_EQ(f->width(), 512);
}

TEST(CameraPlayback, every_spec_string_is_listed_and_unknown_ones_are_explained) {
  std::vector<std::string> specs;
  for (const auto& s : cameraSpecs()) specs.push_back(s.spec);
  for (const char* expected : {"sim:box-static", "sim:box-moving", "sim:back", "sim:arms", "sim:legs", "sim:cylinder",
                               "sim:cylinder-moving", "seq:DIR", "pcd:FILE"})
    EXPECT_NE(std::find(specs.begin(), specs.end(), expected), specs.end()) << expected;
  std::string error;
  EXPECT_FALSE(makeCamera("webcam:0", &error));
  EXPECT_NE(error.find("sim:box-static"), std::string::npos) << error;
  EXPECT_FALSE(makeCamera("seq:", &error));
  EXPECT_FALSE(error.empty());
  for (const char* good : {"sim:box-static", "sim:box-moving", "sim:back", "sim:legs", "sim:cylinder", "sim:cylinder-moving"}) {
    auto cam = makeCamera(good, &error);
    ASSERT_TRUE(cam) << good << ": " << error;
    EXPECT_EQ(cam->intrinsics().width, 512);
  }
  auto pcd = makeCamera("pcd:" + bath::test::sharedData("pcl_people/five_people.pcd"), &error);
  ASSERT_TRUE(pcd) << error;
  EXPECT_EQ(pcd->intrinsics().width, 640);
}

TEST(CameraPlayback, openni2_without_a_device_says_so_and_returns_no_camera) {
  std::string error;
  EXPECT_FALSE(makeCamera("openni2", &error));
  EXPECT_NE(error.find("OpenNI2"), std::string::npos) << error;
#if BATH_HAVE_OPENNI2
  EXPECT_NE(error.find("no OpenNI2 device found"), std::string::npos) << error;
#endif
}

TEST(CameraPlayback, simulated_camera_runs_pauses_and_stops_on_its_own_thread) {
  std::string error;
  auto cam = makeCamera("sim:box-static", &error);
  ASSERT_TRUE(cam) << error;
  EXPECT_EQ(cam->status().state, SourceState::Stopped);
  cam->start();
  ASSERT_TRUE(waitFor([&] { return cam->latest() != nullptr; }));
  EXPECT_EQ(cam->status().state, SourceState::Running);
  cam->setPaused(true);
  EXPECT_EQ(cam->status().state, SourceState::Paused);
  std::this_thread::sleep_for(60ms);
  const auto seq = cam->latest()->sequence;
  std::this_thread::sleep_for(150ms);
  EXPECT_EQ(cam->latest()->sequence, seq);
  cam->setPaused(false);
  ASSERT_TRUE(waitFor([&] { return cam->latest()->sequence > seq; }));
  cam->stop();
  EXPECT_EQ(cam->status().state, SourceState::Stopped);
}
