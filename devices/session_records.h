// What a session database holds, as plain structs: one session (settings, routine, devices), the
// samples of its control cycles and its events. Written by SessionStore, read by SessionReader;
// the SQL schema they map to is in docs/researcher-guide.md.
#pragma once

#include "engine/pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

namespace bath {

struct SessionInfo {
  std::int64_t id = 0;         // assigned by the store
  std::string started_utc;     // ISO 8601, set by the store when empty
  std::string ended_utc;       // empty while running, or when the process died
  std::string end_reason;      // "completed", "stopped", "halted: ..."; empty when not ended
  std::string experiment;      // "static-box", "moving-box", "run", ...
  std::string camera_spec;     // e.g. "sim:box-moving"
  std::string arm_spec;        // e.g. "sim", "none"
  std::string settings_json;   // the options the run was started with
  std::string routine_json;    // the routine file's contents, or "{}"
  std::int64_t sample_count = 0;  // filled by SessionReader
  std::int64_t event_count = 0;   // filled by SessionReader
};

// The state of samples that `eval` records (a pose fitted on a frame, not an engine cycle).
inline constexpr const char* kEvaluationState = "evaluated";

// Zero value = none: a default sample never claims a state.
enum class SessionEventKind : int { None = 0, Start, Stop, Halt, Fault, Note };
const char* sessionEventKindName(SessionEventKind kind);

// One control cycle (or, for `eval`, one pose fitted along the path). Everything optional is
// what a cycle may not have: no valid reference (halted), no arm, no ground truth (real camera).
struct SessionSample {
  std::int64_t session_id = 0;
  std::int64_t seq = 0;     // increasing within the session
  double t_s = 0.0;         // seconds since the session started
  std::int64_t frame = -1;  // camera frame sequence number, -1 = none
  double path_fraction = std::numeric_limits<double>::quiet_NaN();
  const char* state = "stopped";  // static text: the engine state of the cycle
  std::optional<Pose> reference;  // commanded/reference tool pose
  std::optional<Pose> executed;   // the arm's measured pose
  std::optional<Eigen::Vector3d> truth_normal;  // true surface normal under the reference pixel
  std::optional<Eigen::Vector3d> truth_point;   // true surface point under the reference pixel
  // On a rigid object (the box scenes): truth_normal is the face's normal and this the direction the
  // path heads on the face itself (engine/table_one.h); none where only per-pixel normals are known.
  std::optional<Eigen::Vector3d> truth_tangent;
  double distance_m = std::numeric_limits<double>::quiet_NaN();  // tool-surface distance, NaN = none
  // Engine timing of the cycle (schema 2; NaN in sessions recorded before): start to the command
  // handed to the arm, and frame-to-pose latency on cycles that picked up a new frame.
  double cycle_ms = std::numeric_limits<double>::quiet_NaN();
  double latency_ms = std::numeric_limits<double>::quiet_NaN();
};

struct SessionEvent {
  std::int64_t session_id = 0;
  double t_s = 0.0;
  SessionEventKind kind = SessionEventKind::None;
  std::string reason;  // e.g. the halt reason, the fault message
};

}  // namespace bath
