// `bathassist-cli eval`: reproduces the paper's Table I on the simulated box scenes (Experiments 1
// and 2), two rows per experiment (engine/table_one.h for the conventions):
//   reference: the sinusoid is fitted on every frame with a 0.20 m stand-off, and each reference pose
//     is compared with the box's own frame at that frame's time (face normal, and the path's heading
//     on the face by the box's own edges), its distance taken from the face plane;
//   executed: a real run of the experiment (engine, planner, safety filter, the simulated arm with
//     its limits and lag) on a simulated clock; the arm's pose each cycle against the box as it is
//     then, the distance read by the simulated HC-SR04 along the tool axis (devices/executed_experiment.h).
// Frames are rendered on this thread as fast as they can be, not at 30 Hz; optionally the whole
// evaluation (both rows' samples) is recorded as a session (--record-db).
// The canonical map is by default the face's plane in 3-D (engine/plane_map.h), and the tool's
// heading the region's canonical x axis, as the paper's reference frame (the face's PCA axes) was:
// see docs/researcher-guide.md for why, and --map / --heading for the alternatives.
// real-box: the same reference row on recorded frames of a real box (a seq:/pcd: source and a
// region), the truth the PCA of the whole segmented front face, as the paper did.
#include "cli/command.h"
#include "devices/camera.h"
#include "devices/box_scene.h"
#include "devices/depth_renderer.h"
#include "devices/executed_experiment.h"
#include "devices/kinect_noise_model.h"
#include "devices/session_store.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/plane_map.h"
#include "engine/table_one.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace bath::cli {
namespace {

constexpr double kRate_hz = 30.0;
constexpr double kStandoff_m = 0.20;

// --map: the image map (axis-aligned or along the region's principal axis) or the face's plane.
struct MapChoice {
  MapRotation rotation = MapRotation::PrincipalAxis;
  bool face_plane = true;
  const char* name = "plane";
};

MapChoice mapChoice(const std::string& name) {
  if (name == "axis-aligned") return {MapRotation::None, false, "axis-aligned"};
  if (name == "principal-axis") return {MapRotation::PrincipalAxis, false, "principal-axis"};
  return {MapRotation::PrincipalAxis, true, "plane"};
}

// The canonical heading the reference is fitted with at arc fraction s: the path's own, or the
// region's x axis (ToolHeading::RegionAxis, what the engine's tool then holds).
Eigen::Vector2d referenceHeading(const PathFitter& fitter, double s, ToolHeading heading) {
  return heading == ToolHeading::AlongPath ? fitter.path().tangentAt(s) : Eigen::Vector2d::UnitX();
}

// The fitted face of a frame as the truth's ObjectFace (real-box: the PCA of the whole face).
ObjectFace faceOf(const PlaneMap& plane) {
  ObjectFace face;
  face.normal = plane.normal();
  face.edge_x = plane.axisX();
  face.edge_y = plane.axisY();
  face.centre = plane.centre();
  face.width_m = plane.width_m();
  face.height_m = plane.height_m();
  return face;
}

PathFitterConfig boxFitterConfig(const MapChoice& map) {
  PathFitterConfig config;
  // The paper's Cartesian filter: everything within 0.6 m of the optical axis between 0.5 and 1.5 m,
  // which keeps the box and drops the wall behind it (1.8 m).
  config.region.kind = RegionKind::Box;
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  // The box turned about the optical axis is a tilted rectangle in the image: the map follows its
  // principal axis (method.md), or the sinusoid's ends would leave the face for the wall behind it.
  config.rotation = map.rotation;
  config.face_plane_map = map.face_plane;
  config.pose.standoff_m = kStandoff_m;
  config.preview_points = 0;  // only the reference poses are evaluated
  return config;
}

struct EvalTiming {
  double render_ms = 0.0;
  double perception_ms = 0.0;
};

// Experiment 3 on sim:back: no object frame, so both rows are judged by their normals against the
// mesh's true normals (yaw n/a), with percentiles of the normal error: the reference is the engine's
// own mapped target in the same run (the per-frame fit needs the engine's edge handling of a body).
int runBack(double executed_s, double arm_lag_s, long seed, ToolHeading heading) {
  std::string error;
  ExecutedExperimentConfig ec;
  ec.engine.heading = heading;
  ec.camera_spec = "sim:back";
  ec.seed = static_cast<unsigned>(seed);
  ec.duration_s = executed_s;
  ec.arm.lag_s = arm_lag_s;
  ec.arm.range_seed = static_cast<unsigned>(seed);
  auto routine = routineForPath("sinusoid", &error);
  if (!routine) return fail("eval", error);
  routine->standoff_m = kStandoff_m;
  routine->region_spec = "preset:back";
  routine->repetitions = 1000;
  ec.routine = *routine;
  ExecutedExperimentResult run;
  if (!runExecutedExperiment(ec, &run, &error)) return fail("eval", error);
  const TableOneRow& ref = run.reference.row();
  const TableOneRow& exe = run.executed.row();
  if (exe.samples() == 0) return fail("eval", "back: no executed cycle could be judged");
  std::cout << "Table I, back (sim:back): " << executed_s << " s simulated, stand-off 0.20 m, sinusoid, Kinect v2 noise seed "
            << seed << ", heading " << (heading == ToolHeading::AlongPath ? "path" : "region-axis") << "\n";
  std::cout << TableOne::formatHeader() << TableOne::formatRow("reference (engine)", ref)
            << TableOne::formatRow("executed", exe);
  const TableOneRow& ref_facet = run.reference_facet.row();
  const TableOneRow& exe_facet = run.executed_facet.row();
  for (const auto& [name, row] : {std::pair<const char*, const TableOneRow*>{"reference", &ref}, {"executed", &exe},
                                  {"reference vs facet", &ref_facet}, {"executed vs facet", &exe_facet}})
    std::printf("%s normal error: p50 %.3f, p95 %.3f, max %.3f deg over %ld poses\n", name,
                row->normalErrorQuantile_deg(0.5), row->normalErrorQuantile_deg(0.95), row->normalErrorQuantile_deg(1.0),
                row->samples());
  std::printf("truth: the mean of the mesh's normals over %.0f mm of surface around the point under the tool axis; "
              "\"vs facet\": the one pixel's facet normal there\n",
              ec.truth_patch_radius_m * 1000.0);
  std::printf("plan from %.2f s, %ld of %ld cycles judged, %ld halts, arm lag %.3f s; the comparison before issue 16 "
              "(base-frame Euler differences against the reference's tangent) peaked at %.1f deg of roll or pitch\n",
              run.plan_start_s, run.judged_cycles, run.cycles, run.halts, arm_lag_s, run.legacy_max_tilt_deg);
  std::printf("{\"experiment\":\"back\",\"row\":\"reference\",%s,\"frames\":%ld}\n", TableOne::jsonFields(ref).c_str(),
              ref.samples());
  std::printf("{\"experiment\":\"back\",\"row\":\"executed\",%s,\"frames\":%ld}\n", TableOne::jsonFields(exe).c_str(),
              exe.samples());
  return 0;
}

// real-box: the reference row on recorded frames, each frame's truth the PCA of its whole
// segmented front face (the paper's "same procedure ... using the total amount of points
// constituting the front side"). No executed row: there is no arm on recorded frames.
int runRealBox(const std::string& camera_spec, const std::string& region_text, long frames_n, long points,
               const MapChoice& map, ToolHeading heading) {
  std::string error;
  auto region = parseRegionSpec(region_text, &error);
  if (!region) return fail("eval", "--region: " + error);
  auto camera = makeCamera(camera_spec, &error);
  if (!camera) return fail("eval", "--camera: " + error);
  const std::vector<DepthFramePtr> frames = grabFrames(*camera, frames_n, &error);
  if (frames.empty()) return fail("eval", "--camera " + camera_spec + ": " + (error.empty() ? "no frame" : error));
  PathFitterConfig config;
  config.region = *region;
  config.rotation = map.rotation;
  config.face_plane_map = map.face_plane;
  config.pose.standoff_m = kStandoff_m;
  config.pose.max_window_px = 120;  // the windows grow on a structured-light sensor's depth steps
  config.preview_points = 0;
  PathFitter fitter(config, makeSinusoid({}));
  PlaneMap truth_face;
  TableOne table;
  long invalid = 0, no_face = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    fitter.update(frames[f], 0.0);
    truth_face.fit(*frames[f], fitter.segmentation());
    const double offset = std::fmod(static_cast<double>(f) * 0.6180339887498949, 1.0);
    for (long i = 0; i < points; ++i) {
      const double s = std::fmod((static_cast<double>(i) + offset) / static_cast<double>(points), 1.0);
      const Eigen::Vector2d d = referenceHeading(fitter, s, heading);
      const SurfacePose pose = fitter.poseAt(fitter.path().at(s), d);
      if (!pose.valid()) {
        ++invalid;
        continue;
      }
      if (!truth_face.valid() || !table.addPose(pose, faceOf(truth_face), d)) ++no_face;
    }
  }
  const TableOneRow& row = table.row();
  if (row.samples() == 0)
    return fail("eval", "real-box: no valid reference pose on a found face in " + std::to_string(frames.size()) +
                            " frames (" + (fitter.segmentation().valid() ? "" : fitter.segmentation().reason) + ")");
  const PaperTableOneRow* paper = paperTableOne("static-box");
  std::cout << "Table I, real-box (" << camera_spec << ", region " << region_text << "): " << frames.size()
            << " frames, " << points << " poses per frame, stand-off 0.20 m, map " << map.name << ", heading "
            << (heading == ToolHeading::AlongPath ? "path" : "region-axis") << "\n";
  std::cout << TableOne::formatHeader() << TableOne::formatRow("reference", row) << TableOne::formatPaperRow(*paper);
  std::printf("truth: each frame's whole face (RANSAC + area-weighted PCA of %d points, RMS %.2f mm, %.3f x %.3f m); "
              "invalid poses (not compared): %ld, no face: %ld; normal error p50 %.3f, p95 %.3f, max %.3f deg\n",
              truth_face.inliers(), truth_face.rms_m() * 1000.0, truth_face.width_m(), truth_face.height_m(), invalid,
              no_face, row.normalErrorQuantile_deg(0.5), row.normalErrorQuantile_deg(0.95),
              row.normalErrorQuantile_deg(1.0));
  if (map.face_plane)
    std::printf("note: with --map plane the map is the truth's own face fit (as the paper's reference and truth came "
                "from the same points), so the yaw judges how the windows' planes turn the heading; --map "
                "principal-axis judges an image map against the face\n");
  std::printf("executed row: none (recorded frames, no arm); the paper's row shown is its static box\n");
  std::printf("{\"experiment\":\"real-box\",\"row\":\"reference\",%s,\"frames\":%zu}\n",
              TableOne::jsonFields(row).c_str(), frames.size());
  return 0;
}

CommandSpec evalSpec() {
  return CommandSpec("eval",
                     "reproduce the paper's Table I, reference and executed rows (static-box, moving-box, back, real-box)")
      .describe(
          "Prints Table I (MAE ± std of roll/pitch/yaw in degrees, distance mean ± std in cm), the reference\n"
          "and executed rows beside the paper's, then one JSON line per row.")
      .choice("experiment", "static-box|moving-box|back|real-box", {"static-box", "moving-box", "back", "real-box"},
              "the paper's experiment 1 (static box) or 2 (moving box); back: sim:back, the engine's\n"
              "reference and the executed pose against the mesh's true normals (no object frame: yaw n/a),\n"
              "with p50/p95/max of the normal error; real-box: recorded frames of a real box (--camera,\n"
              "--region), the truth the PCA of the whole front face, reference row only")
      .required()
      .integer("frames", "N", Range::closed(1, 1000000),
               "frames to evaluate (default 600; real-box: every frame of the source up to N, default 3).\n"
               "The moving box's 40 s cycle is sampled evenly by N frames (every frame of it from\n"
               "N = 1200 on); the static box uses frames 0..N-1.")
      .integer("seed", "S", Range::closed(0, 4294967295.0), "sensor noise seed (default 1)")
      .integer("points", "K", Range::closed(1, 10000),
               "reference poses along the sinusoid per frame (default 16; real-box 128)")
      .choice("map", "M", {"plane", "principal-axis", "axis-aligned"},
              "canonical map: the face's plane in 3-D (default; a homography in the image), the\n"
              "image map along the region's principal axis, or the paper's axis-aligned bounding box")
      .choice("heading", "H", {"region-axis", "path"},
              "the tool's heading about the normal: held along the region's x axis, as the paper's\n"
              "PCA frame was (default), or along the path (as `run` washes)")
      .real("executed-s", "S", Range::closed(0.0, 3600.0),
            "simulated seconds of the executed run (default 42: the moving box's 40 s cycle\n"
            "after the approach); 0 = reference row only")
      .unit("s")
      .real("arm-lag-s", "L", Range::closed(0.005, 2.0), "the simulated arm's tracking time constant (default 0.05 s)")
      .unit("s")
      .text("camera", "SPEC", "real-box: the depth source (default seq:../shared/data/pcl_grabber_boxes)")
      .words(cameraWords())
      .text("region", "SPEC", "real-box: the face's region (default rect:135,150,375,305: the big box's whole front face)")
      .words({"rect:", "box:"})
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
  const double executed_s = args.real("executed-s", 42.0);
  const double arm_lag_s = args.real("arm-lag-s", SimulatedArmConfig{}.lag_s);
  const ToolHeading heading =
      args.text("heading", "region-axis") == "path" ? ToolHeading::AlongPath : ToolHeading::RegionAxis;
  if (experiment != "real-box" && (args.has("camera") || args.has("region")))
    return fail("eval", std::string(args.has("camera") ? "--camera" : "--region") + ": only for --experiment real-box");
  if (experiment == "real-box") {
    if (record) return fail("eval", "--record-db: the real-box experiment is not recorded");
    if (args.has("executed-s") || args.has("arm-lag-s"))
      return fail("eval", "--executed-s/--arm-lag-s: real-box has no executed row (recorded frames, no arm)");
    return runRealBox(args.text("camera", "seq:../shared/data/pcl_grabber_boxes"),
                      args.text("region", "rect:135,150,375,305"), static_cast<long>(args.integer("frames", 3)),
                      static_cast<long>(args.integer("points", 128)), mapChoice(args.text("map", "plane")),
                      heading);
  }
  if (experiment == "back") {
    if (record) return fail("eval", "--record-db: the back experiment is not recorded (record a `run` instead)");
    if (!(executed_s > 0.0)) return fail("eval", "--executed-s: the back experiment needs a run of more than 0 s");
    if (args.has("map")) return fail("eval", "--map: the back experiment uses the engine's map of a body (no flat face)");
    return runBack(executed_s, arm_lag_s, seed, heading);
  }
  const MapChoice map = mapChoice(args.text("map", "plane"));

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
    info.arm_spec = executed_s > 0.0 ? "sim" : "none";
    char settings[256];
    std::snprintf(settings, sizeof settings,
                  "{\"frames\":%ld,\"seed\":%ld,\"points\":%ld,\"standoff_m\":%.2f,\"noise\":\"kinect-v2\","
                  "\"path\":\"sinusoid\",\"region\":\"box:-0.6,0.6,-0.6,0.6,0.5,1.5\",\"map\":\"%s\","
                  "\"heading\":\"%s\",\"executed_s\":%.1f,\"arm_lag_s\":%.3f}",
                  frames_n, seed, points, kStandoff_m, map.name,
                  heading == ToolHeading::AlongPath ? "path" : "region-axis", executed_s, arm_lag_s);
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
  PathFitter fitter(boxFitterConfig(map), makeSinusoid({}));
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
    FrameTruth truth;
    scene.render(t_s, renderer, &truth);
    const std::optional<ObjectFace> face = objectFace(truth);
    noise.apply(k, renderer.depth_m(), renderer.normals(), &frame->depth_m);
    const auto t1 = std::chrono::steady_clock::now();
    fitter.update(frame, 0.0);
    // Each frame's poses are spread evenly along the path, shifted from frame to frame (golden
    // ratio) so that the whole path is covered densely over the run.
    const double offset = std::fmod(static_cast<double>(f) * 0.6180339887498949, 1.0);
    for (long i = 0; i < points; ++i) {
      const double s = std::fmod((static_cast<double>(i) + offset) / static_cast<double>(points), 1.0);
      const Eigen::Vector2d heading_s = referenceHeading(fitter, s, heading);
      const SurfacePose pose = fitter.poseAt(fitter.path().at(s), heading_s);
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
      // The truth is the box's own frame at this frame's time, never anything the fit computed.
      if (face && table.addPose(pose, *face, heading_s)) {
        sample.truth_normal = face->normal;
        sample.truth_point = face->centre;
        sample.truth_tangent = TableOne::faceTangent(*face, heading_s);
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

  // The executed row: the same experiment run by the engine and the simulated arm.
  ExecutedExperimentResult run;
  if (executed_s > 0.0) {
    ExecutedExperimentConfig ec;
    ec.camera_spec = camera_spec;
    ec.seed = static_cast<unsigned>(seed);
    ec.duration_s = executed_s;
    ec.arm.lag_s = arm_lag_s;
    ec.arm.range_seed = static_cast<unsigned>(seed);
    ec.keep_samples = record;
    ec.engine.map_rotation = map.rotation;
    ec.engine.face_plane_map = map.face_plane;
    ec.engine.heading = heading;
    auto routine = routineForPath("sinusoid", &error);
    if (!routine) return fail("eval", error);
    routine->standoff_m = kStandoff_m;
    routine->region_spec = "box:-0.6,0.6,-0.6,0.6,0.5,1.5";  // the Cartesian filter of boxFitterConfig
    routine->repetitions = 1000;  // back and forth for as long as the run lasts
    ec.routine = *routine;
    const auto truth_scene = std::make_shared<BoxScene>(motion);
    ec.object_face = [truth_scene](double t) -> std::optional<ObjectFace> {
      FrameTruth truth;
      truth.object_pose = truth_scene->frontFacePose(t);
      truth.object_face_size_m = truth_scene->faceSize_m();
      return objectFace(truth);
    };
    if (!runExecutedExperiment(ec, &run, &error)) return fail("eval", error);
    if (store)
      for (SessionSample sample : run.samples) {
        sample.session_id = session_id;
        sample.seq = seq++;
        store->pushSample(sample);
      }
  }
  const TableOneRow& exe = run.executed.row();

  const PaperTableOneRow* paper = paperTableOne(experiment);
  std::cout << "Table I, " << experiment << ": " << frames_n << " frames, " << points
            << " poses per frame, stand-off 0.20 m, Kinect v2 noise seed " << seed << ", map " << map.name
            << ", heading " << (heading == ToolHeading::AlongPath ? "path" : "region-axis") << "\n";
  std::cout << TableOne::formatHeader() << TableOne::formatRow("reference", row);
  if (executed_s > 0.0) std::cout << TableOne::formatRow("executed", exe);
  if (paper) std::cout << TableOne::formatPaperRow(*paper);
  std::printf("reference: invalid poses (not compared): %ld, without ground truth: %ld; normal error p50 %.3f, "
              "p95 %.3f, max %.3f deg\n",
              invalid, no_truth, row.normalErrorQuantile_deg(0.5), row.normalErrorQuantile_deg(0.95),
              row.normalErrorQuantile_deg(1.0));
  if (executed_s > 0.0)
    std::printf("executed: %.1f s simulated, plan from %.2f s, %ld of %ld cycles judged, %ld halts, arm lag %.3f s, "
                "range readings %ld; normal error p50 %.3f, p95 %.3f, max %.3f deg\n",
                executed_s, run.plan_start_s, run.judged_cycles, run.cycles, run.halts, arm_lag_s, exe.distance_cm.count,
                exe.normalErrorQuantile_deg(0.5), exe.normalErrorQuantile_deg(0.95), exe.normalErrorQuantile_deg(1.0));
  std::printf("time per frame: render+noise %.2f ms, perception (segment + %ld poses) %.2f ms\n",
              timing.render_ms / frames_n, points, timing.perception_ms / frames_n);
  // The reference's distance is its stand-off by construction; only its angles are compared.
  const bool ref_beats = paper && TableOne::anglesBeatPaper(row, *paper);
  const bool exe_beats = paper && executed_s > 0.0 && TableOne::beatsPaper(exe, *paper, kStandoff_m * 100.0);
  std::printf("reference angles better than the paper's: %s\n", ref_beats ? "yes" : "no");
  if (executed_s > 0.0) std::printf("executed row better than the paper on every figure: %s\n", exe_beats ? "yes" : "no");

  if (store) {
    const double end_t = std::max(static_cast<double>((frames_n - 1) * stride) / kRate_hz, executed_s);
    store->pushEvent({session_id, end_t, SessionEventKind::Stop, "completed"});
    store->endSession(session_id, "completed");
    if (!store->flush(&error)) return fail("eval", "--record-db: " + error);
    std::printf("recorded session %lld into %s\n", static_cast<long long>(session_id), db_path.c_str());
  }
  std::printf("{\"experiment\":\"%s\",\"row\":\"reference\",%s,\"frames\":%ld}\n", experiment.c_str(),
              TableOne::jsonFields(row).c_str(), frames_n);
  if (executed_s > 0.0)
    std::printf("{\"experiment\":\"%s\",\"row\":\"executed\",%s,\"frames\":%ld}\n", experiment.c_str(),
                TableOne::jsonFields(exe).c_str(), run.judged_cycles);
  return 0;
}

const Registrar kReg{"eval", &evalSpec, &runEval};

}  // namespace
}  // namespace bath::cli
