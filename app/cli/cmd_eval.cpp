// `bathassist-cli eval`: reproduces the paper's Table I on the simulated box scenes (Experiments 1
// and 2): the sinusoid is fitted on every frame with a 0.20 m stand-off, and each reference pose is
// compared with the ground truth the renderer knows (true normal and surface point under the pose's
// pixel). Frames are rendered on this thread as fast as they can be, not at 30 Hz; optionally the
// whole evaluation is recorded as a session (--record-db).
#include "cli/command.h"
#include "devices/box_scene.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/session_store.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/table_one.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace bath::cli {
namespace {

constexpr double kRate_hz = 30.0;
constexpr double kStandoff_m = 0.20;

PathFitterConfig boxFitterConfig(MapRotation rotation) {
  PathFitterConfig config;
  // The paper's Cartesian filter: everything within 0.6 m of the optical axis between 0.5 and 1.5 m,
  // which keeps the box and drops the wall behind it (1.8 m).
  config.region.kind = RegionKind::Box;
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  // The box turned about the optical axis is a tilted rectangle in the image: the map follows its
  // principal axis (method.md), or the sinusoid's ends would leave the face for the wall behind it.
  config.rotation = rotation;
  config.pose.standoff_m = kStandoff_m;
  config.preview_points = 0;  // only the reference poses are evaluated
  return config;
}

struct EvalTiming {
  double render_ms = 0.0;
  double perception_ms = 0.0;
};

CommandSpec evalSpec() {
  return CommandSpec("eval", "reproduce the paper's Table I on the simulated box (static-box, moving-box)")
      .describe(
          "Prints Table I (MAE ± std of roll/pitch/yaw in degrees, distance mean ± std in cm) beside the\n"
          "paper's, then one JSON line.")
      .choice("experiment", "static-box|moving-box", {"static-box", "moving-box"},
              "the paper's experiment 1 (static box) or 2 (moving box)")
      .required()
      .integer("frames", "N", Range::closed(1, 1000000),
               "frames to evaluate (default 600). The moving box's 40 s cycle is sampled evenly\n"
               "by N frames (every frame of it from N = 1200 on); the static box uses frames 0..N-1.")
      .integer("seed", "S", Range::closed(0, 4294967295.0), "sensor noise seed (default 1)")
      .integer("points", "K", Range::closed(1, 10000), "reference poses along the sinusoid per frame (default 16)")
      .choice("map", "M", {"principal-axis", "axis-aligned"},
              "canonical map: follow the region's principal axis (default) or the paper's\n"
              "axis-aligned bounding box")
      .text("record-db", "FILE", "record the evaluation as a session into the database FILE (see `report`)")
      .files();
}

int runEval(const ParsedArgs& args) {
  const std::string experiment = args.text("experiment");
  const BoxMotion motion = experiment == "moving-box" ? BoxMotion::Moving : BoxMotion::Static;
  const long frames_n = static_cast<long>(args.integer("frames", 600));
  const long seed = static_cast<long>(args.integer("seed", 1));
  const long points = static_cast<long>(args.integer("points", 16));
  const bool record = args.has("record-db");
  const std::string db_path = args.text("record-db");
  const MapRotation rotation = args.text("map", "principal-axis") == "axis-aligned" ? MapRotation::None
                                                                                      : MapRotation::PrincipalAxis;

  const char* camera_spec = motion == BoxMotion::Static ? "sim:box-static" : "sim:box-moving";
  std::string error;
  std::unique_ptr<SessionStore> store;
  std::int64_t session_id = 0;
  if (record) {
    store = SessionStore::open(db_path, &error);
    if (!store) return fail("eval", "--record-db: " + error);
    SessionInfo info;
    info.experiment = experiment;
    info.camera_spec = camera_spec;
    info.arm_spec = "none";
    char settings[256];
    std::snprintf(settings, sizeof settings,
                  "{\"frames\":%ld,\"seed\":%ld,\"points\":%ld,\"standoff_m\":%.2f,\"noise\":\"kinect-v2\","
                  "\"path\":\"sinusoid\",\"region\":\"box:-0.6,0.6,-0.6,0.6,0.5,1.5\",\"map\":\"%s\"}",
                  frames_n, seed, points, kStandoff_m,
                  rotation == MapRotation::PrincipalAxis ? "principal-axis" : "axis-aligned");
    info.settings_json = settings;
    info.routine_json = "{\"path\":\"sinusoid\"}";
    session_id = store->beginSession(info, &error);
    if (session_id == 0) return fail("eval", "--record-db: " + error);
    store->pushEvent({session_id, 0.0, SessionEventKind::Start, std::string("eval ") + experiment});
  }

  const BoxScene scene(motion);
  const Intrinsics k = Intrinsics::kinectV2();
  DepthRenderer renderer(k);
  KinectNoiseModel noise(static_cast<std::uint64_t>(seed));
  PathFitter fitter(boxFitterConfig(rotation), makeSinusoid({}));
  TableOne table;
  // The moving box turns through its whole cycle (y, then z) in 40 s = 1200 frames at 30 Hz; fewer
  // frames sample that cycle evenly rather than only its first seconds.
  const long cycle_frames = static_cast<long>(std::lround(2.0 * BoxScene::kHalfCycle_s * kRate_hz));
  const long stride = motion == BoxMotion::Moving ? std::max(1L, cycle_frames / frames_n) : 1;

  long invalid = 0, no_truth = 0, seq = 0;
  EvalTiming timing;
  using Ms = std::chrono::duration<double, std::milli>;
  for (long f = 0; f < frames_n; ++f) {
    const std::uint64_t sequence = static_cast<std::uint64_t>(f * stride);
    const double t_s = static_cast<double>(sequence) / kRate_hz;
    const auto t0 = std::chrono::steady_clock::now();
    auto frame = std::make_shared<DepthFrame>();
    frame->intrinsics = k;
    frame->sequence = sequence;
    frame->stamp = Clock::now();
    renderer.clear();
    scene.render(t_s, renderer, nullptr);
    noise.apply(k, renderer.depth_m(), renderer.normals(), &frame->depth_m);
    const auto t1 = std::chrono::steady_clock::now();
    fitter.update(frame, 0.0);
    // Each frame's poses are spread evenly along the path, shifted from frame to frame (golden
    // ratio) so that the whole path is covered densely over the run.
    const double offset = std::fmod(static_cast<double>(f) * 0.6180339887498949, 1.0);
    for (long i = 0; i < points; ++i) {
      const double s = std::fmod((static_cast<double>(i) + offset) / static_cast<double>(points), 1.0);
      const SurfacePose pose = fitter.poseAtFraction(s);
      SessionSample sample;
      sample.session_id = session_id;
      sample.seq = seq++;
      sample.t_s = t_s;
      sample.frame = static_cast<std::int64_t>(sequence);
      sample.path_fraction = s;
      sample.state = kEvaluationState;
      if (!pose.valid()) {
        ++invalid;
        if (store) store->pushSample(sample);
        continue;
      }
      sample.reference = pose.tool_cam;
      const int u = static_cast<int>(std::lround(pose.pixel.x()));
      const int v = static_cast<int>(std::lround(pose.pixel.y()));
      Eigen::Vector3d true_normal = Eigen::Vector3d::Constant(std::nan(""));
      Eigen::Vector3d true_point = true_normal;
      if (u >= 0 && v >= 0 && u < k.width && v < k.height) {
        const std::size_t idx = static_cast<std::size_t>(v) * k.width + u;
        true_normal = renderer.normals()[idx].cast<double>();
        true_point = k.backProject(u, v, renderer.depth_m()[idx]);
      }
      if (table.addPose(pose, true_normal, true_point)) {
        sample.truth_normal = true_normal;
        sample.truth_point = true_point;
        sample.distance_m = TableOne::surfaceDistance_m(pose.tool_cam.position, true_point, true_normal);
      } else {
        ++no_truth;
      }
      if (store) store->pushSample(sample);
    }
    const auto t2 = std::chrono::steady_clock::now();
    timing.render_ms += Ms(t1 - t0).count();
    timing.perception_ms += Ms(t2 - t1).count();
  }

  const TableOneRow& row = table.row();
  if (row.samples() == 0) return fail("eval", "no valid reference pose in " + std::to_string(frames_n) + " frames");
  const PaperTableOneRow* paper = paperTableOne(experiment);
  std::cout << "Table I, " << experiment << ": " << frames_n << " frames, " << points
            << " poses per frame, stand-off 0.20 m, Kinect v2 noise seed " << seed << "\n";
  std::cout << TableOne::format("bathassist", row, paper);
  std::printf("invalid poses (not compared): %ld, without ground truth: %ld\n", invalid, no_truth);
  std::printf("time per frame: render+noise %.2f ms, perception (segment + %ld poses) %.2f ms\n",
              timing.render_ms / frames_n, points, timing.perception_ms / frames_n);
  const bool beats = paper && TableOne::beatsPaper(row, *paper, kStandoff_m * 100.0);
  std::printf("better than the paper on every figure: %s\n", beats ? "yes" : "no");

  if (store) {
    const double end_t = static_cast<double>((frames_n - 1) * stride) / kRate_hz;
    store->pushEvent({session_id, end_t, SessionEventKind::Stop, "completed"});
    store->endSession(session_id, "completed");
    if (!store->flush(&error)) return fail("eval", "--record-db: " + error);
    std::printf("recorded session %lld into %s\n", static_cast<long long>(session_id), db_path.c_str());
  }
  std::printf(
      "{\"experiment\":\"%s\",\"roll_mae_deg\":%.4f,\"pitch_mae_deg\":%.4f,\"yaw_mae_deg\":%.4f,"
      "\"distance_mean_cm\":%.4f,\"distance_std_cm\":%.4f,\"frames\":%ld}\n",
      experiment.c_str(), row.roll_abs_deg.mean, row.pitch_abs_deg.mean, row.yaw_abs_deg.mean, row.distance_cm.mean,
      row.distance_cm.stddev(), frames_n);
  return 0;
}

const Registrar kReg{"eval", &evalSpec, &runEval};

}  // namespace
}  // namespace bath::cli
