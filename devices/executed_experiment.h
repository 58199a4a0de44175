// The executed row of Table I: a real run of the experiment — the streaming engine (planner and
// fitter, its safety filter and target smoothing) driving the simulated arm (speed, acceleration
// and angular-speed limits, first-order tracking lag) — on a simulated clock, so the result does not
// depend on how busy the machine is. Every engine cycle while the plan runs, the arm's executed pose
// is judged against the truth at that instant (engine/table_one.h): the object's own frame when the
// scene has one (the box: its face at the cycle's time and the path's heading on it), else the true
// normal where the tool axis meets the surface. The distance is the arm's range finder (an HC-SR04
// along the tool axis, devices/simulated_arm.h).
#pragma once

#include "devices/session_records.h"
#include "devices/simulated_arm.h"
#include "engine/engine_factory.h"
#include "engine/routine.h"
#include "engine/table_one.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bath {

struct ExecutedExperimentConfig {
  std::string camera_spec = "sim:box-moving";  // a simulated camera (makeCamera spelling)
  unsigned seed = 1;                           // camera noise
  double duration_s = 42.0;                    // simulated seconds, the approach included
  double engine_rate_hz = 100.0;
  double camera_rate_hz = 30.0;
  Routine routine;          // the washing routine the engine runs
  SimulatedArmConfig arm;   // limits, lag, range finder; its surface and start are set by the run
  // The engine's canonical map and tool heading (engine/engine_factory.h); camera_to_base is set
  // by the run (the simulated camera is the base).
  MethodEngineOptions engine;
  // The object's face at scene time t_s, when the scene has a rigid object (BoxScene); empty: the
  // per-pixel truth of the newest frame is used, normals only.
  std::function<std::optional<ObjectFace>(double t_s)> object_face;
  bool keep_samples = false;  // fill ExecutedExperimentResult::samples (for a session)
  // Without an object frame, the truth normal is the mean over this radius of the surface around
  // the point under the tool axis (engine/frame_truth_probe.h: the mesh's facet normals jump from
  // facet to facet); the single pixel's facet normal is judged beside it (the *_facet rows).
  double truth_patch_radius_m = 0.03;
};

struct ExecutedExperimentResult {
  TableOne executed;        // the row
  // The engine's own reference in the same run (the smoothed mapped target the safety filter
  // tracks) against the truth of the frame it was mapped from: the face then, or the true normal
  // where the target's tool axis meets the surface.
  TableOne reference;
  // Without an object frame: the same two comparisons against the single pixel's facet normal.
  TableOne reference_facet, executed_facet;
  // The comparison before issue 16, for the record: the executed pose against toolFrame(the true
  // normal under the reference, the reference's tangent) by differences of base-frame Euler angles.
  // Its worst roll or pitch error (deg) shows what a heading lag at a turn did to it on steep skin.
  double legacy_max_tilt_deg = 0.0;
  long cycles = 0;          // engine cycles run
  long judged_cycles = 0;   // cycles that counted (plan running, executed pose, truth known)
  long halts = 0;           // halt and rejection events of the engine
  double progress = 0.0;    // of the routine at the end
  double plan_start_s = -1.0;  // when the approach ended and the plan started (simulated time)
  std::vector<SessionSample> samples;  // judged cycles as session samples (keep_samples)
};

// False with *error when the camera is not simulated or the arm does not start.
bool runExecutedExperiment(const ExecutedExperimentConfig& config, ExecutedExperimentResult* result,
                           std::string* error);

}  // namespace bath
