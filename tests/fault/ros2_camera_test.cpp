// The ROS 2 camera over real DDS on loopback: a second, independent process (bath_dds_camera_peer,
// its own IDL of sensor_msgs/Image and CameraInfo) publishes depth images + camera_info with the
// sensor-data QoS of ROS 2 drivers. Good streams give frames with the peer's exact depth, frame id
// and stamps; every bad stream gives its message and no frame, and an engine fed by it never moves
// the arm. The plan publisher is read back by the same peer.
#include "support/engine_rig.h"

#if BATH_HAVE_DDS && defined(BATH_DDS_CAMERA_PEER_PATH)

#include "devices/dds/ros2_camera.h"
#include "devices/dds/ros2_plan_publisher.h"
#include "devices/back_scene.h"
#include "devices/simulated_arm.h"
#include "devices/simulated_camera.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/segmentation.h"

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

// A domain of our own (not the arm tests' 100..199), so parallel test runs do not see each other.
int testDomain() { return 10 + static_cast<int>(getpid() % 80); }

class CameraPeer {
 public:
  explicit CameraPeer(std::vector<std::string> args) {
    output_path_ = "/tmp/bath_dds_camera_peer_" + std::to_string(getpid()) + "_" + std::to_string(counter_++) + ".out";
    args.insert(args.begin(), {BATH_DDS_CAMERA_PEER_PATH, "--domain", std::to_string(testDomain())});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, output_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, BATH_DDS_CAMERA_PEER_PATH, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~CameraPeer() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    std::remove(output_path_.c_str());
  }
  bool started() const { return pid_ > 0; }
  std::string output() const {
    std::ifstream in(output_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  static inline int counter_ = 0;
  pid_t pid_ = -1;
  std::string output_path_;
};

std::unique_ptr<Ros2Camera> openCamera(const std::string& topic = "/camera/depth/image_rect_raw") {
  Ros2CameraOptions o;
  o.image_topic = topic;
  o.domain_id = testDomain();
  std::string error;
  auto cam = Ros2Camera::open(o, &error);
  EXPECT_TRUE(cam) << error;
  return cam;
}

// Waits for a frame; on timeout returns null (the status then says why).
DepthFramePtr waitFrame(const Ros2Camera& cam, std::chrono::seconds timeout) {
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < timeout) {
    if (auto f = cam.latest()) return f;
    std::this_thread::sleep_for(10ms);
  }
  return nullptr;
}

// Waits until the status message contains `text` (discovery and the first images take a moment).
bool waitStatus(const Ros2Camera& cam, const std::string& text, std::chrono::seconds timeout) {
  const auto t0 = Clock::now();
  while (Clock::now() - t0 < timeout) {
    if (cam.status().message.find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

double depthAt(unsigned u, unsigned v) { return (800.0 + u + 2.0 * v) * 1e-3; }

void expectPattern(const DepthFrame& f) {
  ASSERT_EQ(f.width(), 64);
  ASSERT_EQ(f.height(), 48);
  for (int v = 0; v < 48; v += 7)
    for (int u = 0; u < 64; u += 9) ASSERT_NEAR(f.at(u, v), depthAt(u, v), 1e-6) << u << "," << v;
}

TEST(Ros2Camera, A16UC1StreamGivesFramesWithTheDepthFrameIdStampAndIntrinsics) {
  CameraPeer peer({"--encoding", "16UC1", "--frame-id", "cam_optical"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  const DepthFramePtr f = waitFrame(*cam, 20s);
  ASSERT_TRUE(f) << cam->status().message << "\n" << peer.output();
  expectPattern(*f);
  EXPECT_EQ(f->frame_id, "cam_optical");
  const double now_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_NEAR(static_cast<double>(f->source_stamp_ns) * 1e-9, now_s, 5.0);
  EXPECT_DOUBLE_EQ(f->intrinsics.fx, 0.9 * 64);
  EXPECT_DOUBLE_EQ(f->intrinsics.cx, 31.5);
  EXPECT_EQ(cam->intrinsics().width, 64);
  EXPECT_EQ(cam->status().state, SourceState::Running);
  // Frames keep coming at the peer's rate.
  const std::uint64_t n0 = cam->framesProduced();
  std::this_thread::sleep_for(500ms);
  EXPECT_GE(cam->framesProduced() - n0, 5u);
}

TEST(Ros2Camera, A32FC1StreamInMetresGivesTheSameDepth) {
  CameraPeer peer({"--encoding", "32FC1"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  const DepthFramePtr f = waitFrame(*cam, 20s);
  ASSERT_TRUE(f) << cam->status().message;
  expectPattern(*f);
}

TEST(Ros2Camera, PlumbBobDistortionIsUndistortedAroundTheCentre) {
  CameraPeer peer({"--plumb-bob", "0.2"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  const DepthFramePtr f = waitFrame(*cam, 20s);
  ASSERT_TRUE(f) << cam->status().message;
  // The principal point (31.5, 23.5) sees itself; a corner sees a pixel further out (k1 > 0).
  EXPECT_NEAR(f->at(32, 24), depthAt(32, 24), 1.5e-3);
  const float corner = f->at(10, 8);
  ASSERT_TRUE(std::isfinite(corner));
  EXPECT_LT(corner, depthAt(10, 8));  // u and v both smaller -> less depth in the pattern
}

struct BadCase {
  std::vector<std::string> args;
  std::string message;
};

class Ros2CameraBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(Ros2CameraBad, GivesItsMessageAndNoFrame) {
  CameraPeer peer(GetParam().args);
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  ASSERT_TRUE(waitStatus(*cam, GetParam().message, 20s)) << cam->status().message << "\n" << peer.output();
  EXPECT_EQ(cam->status().state, SourceState::Error);
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(cam->latest());
  EXPECT_EQ(cam->framesProduced(), 0u);
  EXPECT_GT(cam->imagesRejected(), 0u);
  std::printf("message: %s\n", cam->status().message.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Streams, Ros2CameraBad,
    ::testing::Values(BadCase{{"--encoding", "rgb8"}, "encoding \"rgb8\" is a colour image; bathassist reads depth only"},
                      BadCase{{"--encoding", "8UC3"}, "encoding \"8UC3\" is not depth (16UC1 in mm or 32FC1 in m)"},
                      BadCase{{"--info-width", "80"}, "image is 64x48 but camera_info describes 80x48"},
                      BadCase{{"--no-info"}, "images without camera_info: nothing on /camera/depth/camera_info"}));

TEST(Ros2Camera, AStreamThatStopsIsAStaleCamera) {
  CameraPeer peer({"--count", "60", "--linger", "20"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  ASSERT_TRUE(waitFrame(*cam, 20s)) << cam->status().message;
  ASSERT_TRUE(waitStatus(*cam, "stream stopped: no image on /camera/depth/image_rect_raw", 20s))
      << cam->status().message;
  EXPECT_EQ(cam->status().state, SourceState::Error);
}

// An engine fed by the camera, arming a simulated arm: the arm moves only on good frames.
struct LiveRig {
  explicit LiveRig(Ros2Camera* cam) : arm(EngineRig::armConfig()) {
    std::string error;
    arm.start(&error);
    engine = std::make_unique<Engine>(
        EngineConfig{}, [cam] { return cam->latest(); }, std::make_unique<PlaneMapper>(), &arm,
        [](const Routine&) { return std::make_unique<StraightLineMotion>(0.125); });
    engine->loadRoutine(testRoutine());
    engine->start();
  }
  double speed() const {
    const ArmCommand c = arm.lastCommand();
    return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
  }
  // Real-time 10 ms cycles for `seconds`; the largest commanded speed.
  double run(double seconds) {
    double worst = 0.0;
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds) {
      engine->runCycle(Clock::now());
      worst = std::max(worst, speed());
      std::this_thread::sleep_for(10ms);
    }
    return worst;
  }
  EngineSnapshot snap() {
    EngineSnapshot s;
    engine->snapshot(&s);
    return s;
  }
  SimulatedArm arm;
  std::unique_ptr<Engine> engine;
};

TEST(Ros2Camera, TheEngineNeverMovesTheArmOnBadFrames) {
  CameraPeer peer({"--encoding", "rgb8"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  ASSERT_TRUE(waitStatus(*cam, "is a colour image", 20s)) << cam->status().message;
  LiveRig rig(cam.get());
  EXPECT_EQ(rig.run(1.0), 0.0);
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::StaleCamera) << rig.snap().message;
}

TEST(Ros2Camera, TheEngineHaltsWhenTheStreamStops) {
  CameraPeer peer({"--count", "150", "--linger", "20"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  ASSERT_TRUE(waitFrame(*cam, 20s)) << cam->status().message;
  LiveRig rig(cam.get());
  // It moves while frames come ...
  double moving = 0.0;
  const auto t0 = Clock::now();
  while (moving < 0.01 && Clock::now() - t0 < 3s) moving = std::max(moving, rig.run(0.05));
  ASSERT_GT(moving, 0.01) << rig.snap().message;
  // ... and is halted for good once they stop (150 frames at 30 Hz: 5 s after the peer started).
  // A loaded machine can starve the stream for 100 ms before that (a stale halt that clears when
  // frames come again), so the halt is judged once the camera says the stream has stopped.
  const auto t1 = Clock::now();
  while (cam->status().message.find("stream stopped") == std::string::npos && Clock::now() - t1 < 15s) rig.run(0.05);
  ASSERT_NE(cam->status().message.find("stream stopped"), std::string::npos) << cam->status().message;
  rig.run(0.3);  // decelerating to zero
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::StaleCamera) << rig.snap().message;
  EXPECT_EQ(rig.run(1.0), 0.0) << rig.snap().message;
  EXPECT_EQ(rig.snap().halt_reason, HaltReason::StaleCamera) << rig.snap().message;
}

TEST(Ros2PlanPublisher, APeerReceivesThePreviewPathInTheBaseFrame) {
  CameraPeer peer({"--listen-path", "--count", "1", "--linger", "20"});
  ASSERT_TRUE(peer.started());
  Ros2PlanOptions o;
  o.domain_id = testDomain();
  o.base_frame = "bath_base";
  o.camera_frame = "cam_optical";
  auto preview = std::make_shared<std::vector<Pose>>();
  for (int i = 0; i < 12; ++i) preview->push_back(PlaneMapper::poseAt({0.1 * i / 12.0 + 0.2, 0.5}, {1.0, 0.0}, 0.2));
  std::uint64_t cycle = 0;
  std::string error;
  auto pub = Ros2PlanPublisher::open(
      o,
      [&](EngineSnapshot* s) {
        s->cycle = ++cycle;  // a new snapshot every round
        s->preview_path = preview;
        s->target = preview->front();
        s->target_valid = true;
        return true;
      },
      &error);
  ASSERT_TRUE(pub) << error;
  pub->start();
  const auto t0 = Clock::now();
  while (peer.output().find("path poses=") == std::string::npos && Clock::now() - t0 < 20s)
    std::this_thread::sleep_for(50ms);
  EXPECT_NE(peer.output().find("path poses=12 frame=bath_base"), std::string::npos) << peer.output();
  EXPECT_GT(pub->rounds(), 0u);
}

// A flat surface 1 m in front of the camera, 128x96; the box region cuts a 0.4 x 0.3 m patch.
DepthFramePtr planeFrame() {
  auto f = std::make_shared<DepthFrame>();
  f->intrinsics = {128, 96, 100.0, 100.0, 63.5, 47.5};
  f->depth_m.assign(128 * 96, 1.0f);
  f->sequence = 1;
  f->stamp = Clock::now();
  return f;
}

// The region as a visualization_msgs/Marker, read by the peer in the layout it was sent in.
class Ros2RegionMarker : public ::testing::TestWithParam<Ros2Layout> {};

TEST_P(Ros2RegionMarker, APeerReceivesTheClosedOutlineInTheBaseFrame) {
  const bool jazzy = GetParam() == Ros2Layout::Jazzy;
  CameraPeer peer({jazzy ? "--marker-jazzy" : "--listen-marker", "--count", "1", "--linger", "20"});
  ASSERT_TRUE(peer.started());
  Ros2PlanOptions o;
  o.domain_id = testDomain();
  o.base_frame = "bath_base";
  o.marker_layout = GetParam();
  const DepthFramePtr frame = planeFrame();
  std::string error;
  auto pub = Ros2PlanPublisher::open(o, [](EngineSnapshot*) { return false; }, &error, [frame] { return frame; });
  ASSERT_TRUE(pub) << error;
  pub->setRegionSpec("box:-0.2,0.2,-0.15,0.15,0.5,1.5");
  pub->start();
  const auto t0 = Clock::now();
  while (peer.output().find("marker ") == std::string::npos && Clock::now() - t0 < 20s)
    std::this_thread::sleep_for(50ms);
  // Rows 33..62 every 4 and the last (9 rows): 9 down the left, 9 up the right, 1 to close.
  EXPECT_NE(peer.output().find("marker type=4 action=0 points=19 frame=bath_base ns=bathassist_region closed=1 text=\"\""),
            std::string::npos)
      << peer.output();
  EXPECT_GT(pub->regionsPublished(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Layouts, Ros2RegionMarker, ::testing::Values(Ros2Layout::Humble, Ros2Layout::Jazzy));

// The acceptance: fitting on frames that came over ROS 2 gives the poses fitting on the
// same recorded frames gives (within 0.1 deg and 1 mm). The peer publishes the frames as 32FC1.
TEST(Ros2Camera, FittingOnFramesFromTheRos2PeerGivesTheSamePosesAsOnTheRecordedFrames) {
  std::string error;
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  if (!scene) GTEST_SKIP() << "no body mesh: " << error;
  SimulatedCamera sim(std::move(scene), 30.0, 1, NoiseMode::KinectV2);
  constexpr std::uint32_t kFrames = 4;
  std::vector<DepthFramePtr> recorded;
  for (std::uint32_t i = 0; i < kFrames; ++i) recorded.push_back(sim.renderFrame(i * 10));
  const Intrinsics in = recorded[0]->intrinsics;
  const std::string file = "/tmp/bath_ros2_frames_" + std::to_string(getpid()) + ".f32";
  {
    std::ofstream out(file, std::ios::binary);
    out.write("BATHF32", 8);
    const std::uint32_t dims[3] = {static_cast<std::uint32_t>(in.width), static_cast<std::uint32_t>(in.height), kFrames};
    out.write(reinterpret_cast<const char*>(dims), sizeof dims);
    const double k[4] = {in.fx, in.fy, in.cx, in.cy};
    out.write(reinterpret_cast<const char*>(k), sizeof k);
    for (const auto& f : recorded)
      out.write(reinterpret_cast<const char*>(f->depth_m.data()), static_cast<std::streamsize>(f->depth_m.size() * 4));
  }
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  cam->start();
  CameraPeer peer({"--frames", file, "--rate", "10", "--repeat", "4", "--linger", "5"});
  ASSERT_TRUE(peer.started());
  // Collect one received frame per recorded index (the stamp's seconds are index + 1).
  std::vector<DepthFramePtr> received(kFrames);
  const auto t0 = Clock::now();
  std::uint32_t got = 0;
  while (got < kFrames && Clock::now() - t0 < 30s) {
    if (const DepthFramePtr f = cam->latest()) {
      const std::int64_t index = f->source_stamp_ns / 1000000000LL - 1;
      if (index >= 0 && index < kFrames && !received[static_cast<std::size_t>(index)]) {
        received[static_cast<std::size_t>(index)] = f;
        ++got;
      }
    }
    std::this_thread::sleep_for(2ms);
  }
  std::remove(file.c_str());
  ASSERT_EQ(got, kFrames) << cam->status().message << "\n" << peer.output();

  PathFitterConfig config;
  config.region = *parseRegionSpec("preset:back", &error);
  const CanonicalPath path = *makeLibraryPath("sinusoid", &error);
  PathFitter on_recorded(config, path), on_ros2(config, path);
  double worst_mm = 0.0, worst_deg = 0.0;
  int compared = 0;
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    EXPECT_DOUBLE_EQ(received[i]->intrinsics.fx, in.fx);
    on_recorded.update(recorded[i], 0.0);
    on_ros2.update(received[i], 0.0);
    ASSERT_EQ(on_recorded.preview().size(), on_ros2.preview().size());
    for (std::size_t k = 0; k < on_recorded.preview().size(); ++k) {
      const SurfacePose& a = on_recorded.preview()[k];
      const SurfacePose& b = on_ros2.preview()[k];
      ASSERT_EQ(a.valid(), b.valid()) << "frame " << i << " pose " << k;
      if (!a.valid()) continue;
      worst_mm = std::max(worst_mm, (a.tool_cam.position - b.tool_cam.position).norm() * 1e3);
      worst_deg = std::max(worst_deg, a.tool_cam.orientation.angularDistance(b.tool_cam.orientation) * 180.0 / M_PI);
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_LE(worst_mm, 1.0);
  EXPECT_LE(worst_deg, 0.1);
  std::printf("fit over ROS 2 vs recorded: %d poses, worst %.6f mm, %.6f deg\n", compared, worst_mm, worst_deg);
}

// What Iron and later read from discovery: every endpoint's type hash in its USER_DATA.
TEST(Ros2TypeHashOnTheWire, EndpointsAnnounceTheirRihs01Hash) {
  CameraPeer peer({"--print-typehash", "--listen-path", "--linger", "20", "--count", "1"});
  ASSERT_TRUE(peer.started());
  auto cam = openCamera();
  ASSERT_TRUE(cam);
  Ros2PlanOptions o;
  o.domain_id = testDomain();
  o.camera_frame = "cam_optical";
  o.marker_layout = Ros2Layout::Jazzy;
  std::string error;
  auto pub = Ros2PlanPublisher::open(o, [](EngineSnapshot*) { return false; }, &error);
  ASSERT_TRUE(pub) << error;
  const std::string expected[] = {
      "endpoint rt/camera/depth/image_rect_raw "
      "typehash=RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47;",
      "endpoint rt/camera/depth/camera_info "
      "typehash=RIHS01_b3dfd68ff46c9d56c80fd3bd4ed22c7a4ddce8c8348f2f59c299e73118e7e275;",
      "endpoint rt/bathassist/preview_path "
      "typehash=RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b;",
      "endpoint rt/bathassist/target "
      "typehash=RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8;",
      "endpoint rt/bathassist/region "
      "typehash=RIHS01_45b13ccf791f225962bf74e746f9644518855d783a6f42ba0cc14fde2b4f3ce0;",
      "endpoint rt/tf_static typehash=RIHS01_",
  };
  auto all = [&] {
    for (const std::string& e : expected)
      if (peer.output().find(e) == std::string::npos) return false;
    return true;
  };
  const auto t0 = Clock::now();
  while (!all() && Clock::now() - t0 < 20s) std::this_thread::sleep_for(50ms);
  for (const std::string& e : expected) EXPECT_NE(peer.output().find(e), std::string::npos) << e << "\n" << peer.output();
}

}  // namespace
}  // namespace bath::test

#endif
