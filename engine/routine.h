// A washing routine as the carer chose it: which path, how fast, how often, how far from the skin.
// Also reads the small JSON routine file of `bathassist-cli run --routine FILE` (format below).
#pragma once

#include "engine/canonical_path.h"
#include "engine/obstacle.h"

#include <optional>
#include <string>
#include <vector>

namespace bath {

// Routine file: one JSON object, every key optional except "path":
//   {
//     "path": "sinusoid",      // a name from the path library (engine/path_library.h)
//     "speed_m_s": 0.05,       // surface speed; ignored when "duration_s" is given
//     "duration_s": 20,        // seconds per repetition (overrides speed_m_s)
//     "repetitions": 2,        // passes; even passes run the path backwards, so motion stays continuous
//     "standoff_m": 0.20,      // tool distance from the skin along the surface normal
//     "region": "back",        // body region: selects the surface speed cap (engine/safety_filter.h)
//     "region_spec": "preset:back",  // segmentation, parseRegionSpec spelling (engine/segmentation.h)
//     "obstacles": [           // areas the tool must go around, canonical units: disks or ellipses
//       {"cx": 0.5, "cy": 0.5, "r": 0.1},
//       {"cx": 0.3, "cy": 0.7, "rx": 0.1, "ry": 0.05, "angle_rad": 0.4}
//     ]
//   }
// The same entry point also reads the GUI's routine document (widgets/routine_document.cpp,
// "schema_version": 2): region {"preset", "rect"}, path {"name", "drawn_points", "drawn_times_s"},
// "sensitive_areas" [{"centre", "radius_x", "radius_y", "angle_rad"}], "speed_cm_s", "repetitions";
// it becomes the same Routine the GUI hands the engine.
//
// Schema version 3 (docs/routine-file.md) is a wash of several steps run in order, each a version 2
// body without "format" and "schema_version" (plus "name", "duration_s", "standoff_m" and a region
// "spec" or "body"), with a safe transfer between them:
//   {"format": "bathassist-routine", "schema_version": 3, "transfer_distance_m": 0.30,
//    "steps": [{"name": "back", "region": {"preset": "back"}, "path": {"name": "raster"}}, ...]}
// A Routine is one step; a WashPlan is the whole wash. Versions 1 and 2 read as a one-step plan.
struct Routine {
  // Margin the GUI adds around every sensitive area, canonical units (about 2 cm on a 50 cm back).
  static constexpr double kSensitiveAreaMargin = 0.04;

  std::string path_name;
  CanonicalPath path;
  double speed_m_s = 0.05;
  double duration_s = 0.0;  // per repetition; 0 = derive from speed_m_s
  int repetitions = 1;
  double standoff_m = 0.20;
  std::string region = "back";
  // How the region is segmented in each frame: "preset:back", "rect:U0,V0,U1,V1" or
  // "box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX" (parseRegionSpec in engine/segmentation.h).
  std::string region_spec = "preset:back";
  // Injuries, a hand, a catheter: the planned motion goes around them (canonical space).
  std::vector<Obstacle> obstacles;
  // The carer's label of the step ("back", "left upper arm"); may be empty.
  std::string step_name;
};

// A wash: steps run in order, with a transfer between each two (engine/step_transfer.h): the tool
// retreats along the normal to transfer_distance_m from the skin, moves there, and approaches the
// next step's start.
struct WashPlan {
  static constexpr int kSchemaVersion = 3;
  static constexpr double kDefaultTransferDistance_m = 0.30;
  static constexpr std::size_t kMaxSteps = 32;

  std::vector<Routine> steps;
  double transfer_distance_m = kDefaultTransferDistance_m;

  // A plan of the one routine.
  static WashPlan single(Routine routine);
  // Why the plan cannot run, one line ("" = it can): no steps, a step without a path, a transfer
  // distance not above every step's stand-off.
  std::string validate() const;
};

// "step 2 (left upper arm)": how messages name a step (index from 0).
std::string describeStep(const WashPlan& plan, std::size_t index);

// Builds a routine around a library path with default settings; nullopt and *error for an unknown name.
std::optional<Routine> routineForPath(const std::string& path_name, std::string* error);

// A carer's drawing (canonical points and when each was drawn) learned as a discrete movement
// primitive and replayed smoothly, as the GUI does; nullopt and a one-line *error otherwise. Only
// its shape is kept: the points are re-timed by arc length first, so the pace (a rest of the pen)
// does not change the path; the times are checked to match the points and stored with the routine.
std::optional<CanonicalPath> learnDrawnPath(const std::vector<Eigen::Vector2d>& points,
                                            const std::vector<double>& times_s, std::string* error);

// Parses the routine JSON text (any version above) into a plan. `what` names the source (a file
// name) in the one-line error; an error inside a step names the step ("r.json: step 2: ...").
std::optional<WashPlan> parseWashPlanJson(const std::string& text, const std::string& what, std::string* error);
std::optional<WashPlan> loadWashPlanFile(const std::string& file_path, std::string* error);

// The same for a one-step routine: a file of several steps is refused with a one-line error.
std::optional<Routine> parseRoutineJson(const std::string& text, const std::string& what, std::string* error);

// Reads and parses a routine file.
std::optional<Routine> loadRoutineFile(const std::string& file_path, std::string* error);

}  // namespace bath
