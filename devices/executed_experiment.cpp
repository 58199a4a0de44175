#include "devices/executed_experiment.h"

#include "devices/camera.h"
#include "devices/simulated_camera.h"
#include "engine/engine.h"
#include "engine/engine_factory.h"
#include "engine/frame_truth_probe.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bath {

bool runExecutedExperiment(const ExecutedExperimentConfig& config, ExecutedExperimentResult* result,
                           std::string* error) {
  *result = {};
  if (!(config.engine_rate_hz >= 10.0) || !(config.camera_rate_hz > 0.0) || !(config.duration_s > 0.0)) {
    *error = "executed run: rates and duration must be positive";
    return false;
  }
  CameraOptions options;
  options.rate_hz = config.camera_rate_hz;
  options.seed = config.seed;
  auto camera_owner = makeCamera(config.camera_spec, options, error);
  if (!camera_owner) return false;
  // Frames are rendered on this thread at the simulated time, never by the camera's own thread.
  auto* camera = dynamic_cast<SimulatedCamera*>(camera_owner.get());
  if (!camera) {
    *error = "executed run: " + config.camera_spec + " is not a simulated camera";
    return false;
  }
  DepthFramePtr latest;
  const auto frames = [&latest] { return latest; };

  SimulatedArmConfig arm_config = config.arm;
  arm_config.surface = frames;
  arm_config.camera_to_base = Eigen::Isometry3d::Identity();
  arm_config.initial_pose.position = Eigen::Vector3d(0.0, 0.0, 0.5);  // where `run` starts the arm
  SimulatedArm arm(arm_config);
  if (!arm.start(error)) return false;

  EngineConfig engine_config;
  engine_config.rate_hz = config.engine_rate_hz;
  engine_config.camera_rate_hz = config.camera_rate_hz;
  MethodEngineOptions engine_options = config.engine;
  engine_options.camera_to_base = Eigen::Isometry3d::Identity();
  const auto engine = makeMethodEngine(engine_config, frames, &arm, engine_options);
  engine->loadRoutine(config.routine);
  engine->start();

  // A simulated clock: cycle c runs at t0 + c / rate, whatever the wall clock does.
  const Clock::time_point t0 = Clock::now();
  const long cycles = static_cast<long>(std::floor(config.duration_s * config.engine_rate_hz));
  std::uint64_t rendered = ~std::uint64_t{0};
  EngineSnapshot snap;
  for (long c = 0; c <= cycles; ++c) {
    const double t_s = static_cast<double>(c) / config.engine_rate_hz;
    const auto sequence = static_cast<std::uint64_t>(std::floor(t_s * config.camera_rate_hz + 1e-9));
    if (sequence != rendered) {
      latest = camera->renderFrame(sequence);
      rendered = sequence;
    }
    const Clock::time_point now = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s));
    engine->runCycle(now);
    ++result->cycles;
    while (auto ev = engine->popEvent())
      if (ev->kind == EngineEventKind::Halt || ev->kind == EngineEventKind::Rejected) ++result->halts;
    if (!engine->snapshot(&snap)) continue;
    result->progress = snap.progress;
    const bool running = snap.state == EngineState::Running && snap.approached && snap.progress > 0.0;
    if (!running || !snap.executed_valid) continue;
    if (result->plan_start_s < 0.0) result->plan_start_s = t_s;

    SessionSample sample;
    sample.seq = static_cast<std::int64_t>(result->samples.size());
    sample.t_s = t_s;
    sample.frame = static_cast<std::int64_t>(sequence);
    sample.path_fraction = snap.progress;
    sample.state = engineStateName(EngineState::Running);
    sample.executed = snap.executed;
    // No reference here: the reference row of an evaluation is the fitter's, recorded on its own.
    sample.distance_m = snap.range_m;
    const Eigen::Matrix3d executed = snap.executed.orientation.normalized().toRotationMatrix();
    // The engine's reference, against the truth of the frame it was mapped from.
    std::optional<SurfaceTruth> under_reference;
    if (snap.target_valid && latest) {
      const Eigen::Matrix3d target = snap.target.orientation.normalized().toRotationMatrix();
      std::optional<ObjectFace> face_then;
      if (config.object_face) face_then = config.object_face(static_cast<double>(sequence) / config.camera_rate_hz);
      const double patch = config.truth_patch_radius_m;
      under_reference = truthUnderTool(*latest, snap.target, config.routine.standoff_m, Eigen::Isometry3d::Identity(), patch);
      if (face_then) {
        result->reference.add(target, TableOne::objectTruthFrame(*face_then, snap.canonical_tangent),
                              TableOne::surfaceDistance_m(snap.target.position, face_then->centre, face_then->normal));
      } else if (under_reference) {
        const double d = under_reference->point
                             ? TableOne::surfaceDistance_m(snap.target.position, *under_reference->point, under_reference->normal)
                             : std::nan("");
        result->reference.add(target, TableOne::normalOnlyTruthFrame(under_reference->normal, target), d, false);
      }
      // The single pixel's facet normal under the target: the *_facet row and the old comparison.
      const auto facet = truthUnderTool(*latest, snap.target, config.routine.standoff_m, Eigen::Isometry3d::Identity());
      if (facet && !face_then)
        result->reference_facet.add(target, TableOne::normalOnlyTruthFrame(facet->normal, target), std::nan(""), false);
      if (facet) {
        const RollPitchYaw a = rollPitchYaw(executed);
        const RollPitchYaw b = rollPitchYaw(toolFrame(facet->normal, target.col(0)));
        const double tilt = std::max(std::abs(angleDifference_rad(a.roll_rad, b.roll_rad)),
                                     std::abs(angleDifference_rad(a.pitch_rad, b.pitch_rad)));
        result->legacy_max_tilt_deg = std::max(result->legacy_max_tilt_deg, tilt * 180.0 / 3.14159265358979323846);
      }
    }
    bool judged = false;
    if (config.object_face) {
      // The object as it is at this instant (the arm acts now, not when the frame was taken).
      if (const auto face = config.object_face(t_s)) {
        const Eigen::Vector3d tangent = TableOne::faceTangent(*face, snap.canonical_tangent);
        result->executed.add(executed, toolFrame(face->normal, tangent), snap.range_m);
        sample.truth_normal = face->normal;
        sample.truth_tangent = tangent;
        sample.truth_point = face->centre;
        judged = true;
      }
    } else if (latest) {
      // No object frame: the true normal where the executed tool axis meets the surface.
      if (const auto truth = truthUnderTool(*latest, snap.executed, config.routine.standoff_m, Eigen::Isometry3d::Identity(),
                                            config.truth_patch_radius_m)) {
        result->executed.add(executed, TableOne::normalOnlyTruthFrame(truth->normal, executed), snap.range_m, false);
        if (const auto facet = truthUnderTool(*latest, snap.executed, config.routine.standoff_m, Eigen::Isometry3d::Identity()))
          result->executed_facet.add(executed, TableOne::normalOnlyTruthFrame(facet->normal, executed), std::nan(""), false);
        sample.truth_normal = truth->normal;
        sample.truth_point = truth->point;
        judged = true;
      }
    }
    if (!judged) continue;
    ++result->judged_cycles;
    if (config.keep_samples) result->samples.push_back(sample);
  }
  engine->stop();
  arm.stop();
  return true;
}

}  // namespace bath
