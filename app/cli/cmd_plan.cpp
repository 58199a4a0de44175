// bathassist-cli plan: runs a routine (library path, timing, obstacles) through the navigation-function
// controller offline and writes one CSV row per control step, for researchers to inspect or plot.
#include "cli/command.h"

#include "engine/path_library.h"
#include "engine/routine.h"
#include "engine/routine_planner.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

namespace {

constexpr const char* kName = "plan";

bath::cli::CommandSpec planSpec() {
  using bath::cli::Range;
  std::string paths =
      "Paths and their parameters (--param KEY=VALUE):\n"
      "  custom: a carer's drawing from --points FILE (x,y per line in [0,1], '#' comments)\n";
  for (const auto& p : bath::libraryPaths()) {
    paths += "  " + p.name + ": " + p.summary + "\n";
    for (const auto& k : p.parameters) {
      std::ostringstream line;
      line << "      " << k.name << " (default " << k.default_value << ", " << k.min_value << ".." << k.max_value
           << ") " << k.summary << "\n";
      paths += line.str();
    }
  }
  std::vector<std::string> path_words = bath::cli::pathWords();
  path_words.push_back("custom");
  return bath::cli::CommandSpec(kName, "run a washing routine through the controller, write CSV")
      .describe(
          "Runs the routine through the navigation-function controller and writes CSV\n"
          "t,target_x,target_y,q_x,q_y,phi (canonical units, one row per step; stdout without --out).\n"
          "With --routine FILE, each step of the routine in order, with a first column `step` (from 1);\n"
          "a step's speed in m/s is timed for a 0.4 m wide region, as the engine plans it.")
      .text("path", "NAME", "a library path, or custom with --points")
      .words(path_words)
      .text("routine", "FILE", "a routine file (any version; a wash of several steps: docs/routine-file.md)\n"
                               "instead of --path: its steps' paths, timing and sensitive areas")
      .files()
      .text("param", "KEY=VALUE", "a parameter of the library path (see below)")
      .repeatable()
      .text("points", "FILE", "the drawing of --path custom: one x,y line per point")
      .files()
      .real("duration", "S", Range::above(0.0), "seconds per pass, ramps included (default 30)")
      .unit("s")
      .real("speed", "V", Range::above(0.0), "cruise speed in canonical units per second (instead of --duration)")
      .notTogether("duration", "speed")
      .integer("repetitions", "N", Range::closed(1, 1000), "passes over the path (default 1); open paths go back and forth")
      .real("ramp", "S", Range::atLeast(0.0), "smooth start and stop time (default 1)")
      .unit("s")
      .real("rate", "HZ", Range::openClosed(0.0, 10000.0), "control rate (default 100)")
      .unit("Hz")
      .text("obstacle", "CX,CY,R[,MARGIN]", "disk centre and radius in canonical units, optional safety margin")
      .repeatable()
      .text("ellipse", "CX,CY,A,B,ANGLE_DEG[,MARGIN]",
            "ellipse centre, semi-axes, rotation in degrees, optional safety margin")
      .repeatable()
      .real("max-speed", "V", Range::above(0.0), "speed cap on q (default 0.25 canonical units/s)")
      .real("kappa", "K", Range::above(0.0), "exponent kappa of the navigation function (default 2)")
      .real("goal-radius", "R", Range::above(0.0),
            "distance to the final target counted as arrived, canonical units (default 0.02)")
      .text("out", "FILE", "write the CSV to FILE instead of standard output")
      .files()
      .notTogether("routine", "path")
      .notTogether("routine", "duration")
      .notTogether("routine", "speed")
      .notTogether("routine", "repetitions")
      .notTogether("routine", "obstacle")
      .notTogether("routine", "ellipse")
      .footnote(paths);
}

// Reads "x,y" lines (blank lines and '#' comments skipped) of a drawing in canonical units.
bool readPoints(const std::string& file, std::vector<Eigen::Vector2d>* points, std::string* error) {
  std::ifstream in(file);
  if (!in) {
    *error = "cannot read --points " + file;
    return false;
  }
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double x = 0.0;
    double y = 0.0;
    char comma = 0;
    if (!(fields >> x >> comma >> y) || comma != ',') {
      *error = file + ":" + std::to_string(number) + ": expected x,y";
      return false;
    }
    points->emplace_back(x, y);
  }
  return true;
}

// Writes the planner's rows from start to finish; `prefix` goes before each row (the step column).
void writeRows(bath::RoutinePlanner& planner, double rate_hz, const std::string& prefix, std::ostream& out) {
  const double dt = 1.0 / rate_hz;
  // Hard bound on rows: the timed path plus the planner's settle timeout, with slack for rounding.
  const long max_rows = static_cast<long>(std::ceil((planner.timing().totalDuration_s() + 11.0) * rate_hz)) + 2;
  bath::PlanSample s = planner.start();
  for (long row = 0; row < max_rows; ++row) {
    out << prefix << s.t_s << ',' << s.target.x() << ',' << s.target.y() << ',' << s.q.x() << ',' << s.q.y() << ','
        << s.phi << '\n';
    if (s.state == bath::PlanState::Finished) break;
    s = planner.step(dt);
  }
}

// The navigation parameters the options give.
bath::NavigationParams navigationFrom(const bath::cli::ParsedArgs& args) {
  bath::NavigationParams nav;
  nav.max_speed_per_s = args.real("max-speed", nav.max_speed_per_s);
  nav.kappa = args.real("kappa", nav.kappa);
  nav.goal_radius = args.real("goal-radius", nav.goal_radius);
  return nav;
}

// --routine FILE: every step in order, each timed as the engine times it (PlannerMotion).
int planRoutine(const bath::cli::ParsedArgs& args) {
  using bath::cli::fail;
  std::string error;
  auto wash = bath::loadWashPlanFile(args.text("routine"), &error);
  if (!wash) return fail(kName, "--routine " + error);
  constexpr double kNominalMetresPerUnit = 0.4;  // PlannerMotionConfig::nominal_metres_per_unit
  std::vector<bath::RoutinePlanner> planners;
  for (std::size_t i = 0; i < wash->steps.size(); ++i) {
    const bath::Routine& step = wash->steps[i];
    bath::TimingSpec spec;
    spec.repetitions = step.repetitions;
    spec.ramp_s = args.real("ramp", spec.ramp_s);
    if (step.duration_s > 0.0) {
      spec.pace = bath::PaceMode::DurationPerPass;
      spec.pass_duration_s = step.duration_s;
    } else {
      spec.pace = bath::PaceMode::Speed;
      spec.speed_per_s = step.speed_m_s / kNominalMetresPerUnit;
    }
    auto timing = bath::PathTiming::create(step.path, spec, &error);
    if (!timing) return fail(kName, "--routine " + bath::describeStep(*wash, i) + ": " + error);
    bath::RoutinePlanner planner(std::move(*timing), navigationFrom(args));
    if (!planner.setObstacles(step.obstacles, &error))
      return fail(kName, "--routine " + bath::describeStep(*wash, i) + ": " + error);
    planners.push_back(std::move(planner));
  }
  std::ofstream file;
  const bool to_file = args.has("out");
  if (to_file) {
    file.open(args.text("out"));
    if (!file) return fail(kName, "cannot write --out " + args.text("out"));
  }
  std::ostream& out = to_file ? static_cast<std::ostream&>(file) : std::cout;
  out.setf(std::ios::fixed);
  out.precision(6);
  out << "step,t,target_x,target_y,q_x,q_y,phi\n";
  for (std::size_t i = 0; i < planners.size(); ++i)
    writeRows(planners[i], args.real("rate", 100.0), std::to_string(i + 1) + ",", out);
  out.flush();
  if (!out) return fail(kName, "writing the CSV failed" + (to_file ? " (" + args.text("out") + ")" : std::string()));
  return 0;
}

int runPlan(const bath::cli::ParsedArgs& args) {
  using bath::cli::fail;
  if (args.has("routine")) return planRoutine(args);
  if (!args.has("path")) return fail(kName, "give --path NAME or --routine FILE");
  const std::string path_name = args.text("path");
  std::map<std::string, double> params;
  for (const auto& kv : args.all("param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) return fail(kName, "--param expects KEY=VALUE, got \"" + kv + "\"");
    double v = 0.0;
    if (!bath::cli::parseRealText(kv.substr(eq + 1), &v))
      return fail(kName, "--param " + kv + ": \"" + kv.substr(eq + 1) + "\" is not a number");
    params[kv.substr(0, eq)] = v;
  }
  std::string error;
  const std::string points_file = args.text("points");
  const bool has_points = args.has("points");
  if (has_points != (path_name == "custom")) return fail(kName, "--points FILE goes with --path custom, and only with it");
  std::optional<bath::CanonicalPath> path;
  if (has_points) {
    if (!params.empty()) return fail(kName, "path \"custom\" takes no --param");
    std::vector<Eigen::Vector2d> points;
    if (!readPoints(points_file, &points, &error)) return fail(kName, error);
    path = bath::makeCustomPath("custom", points, &error);
  } else {
    path = bath::makeLibraryPath(path_name, params, &error);
  }
  if (!path) return fail(kName, error);

  bath::TimingSpec spec;
  spec.pass_duration_s = args.real("duration", spec.pass_duration_s);
  if (args.has("speed")) {
    spec.speed_per_s = args.real("speed", spec.speed_per_s);
    spec.pace = bath::PaceMode::Speed;
  }
  spec.repetitions = static_cast<int>(args.integer("repetitions", spec.repetitions));
  spec.ramp_s = args.real("ramp", spec.ramp_s);
  const double rate_hz = args.real("rate", 100.0);
  const bath::NavigationParams nav = navigationFrom(args);

  std::vector<bath::Obstacle> obstacles;
  for (const auto& o : args.all("obstacle")) {
    bath::Obstacle obstacle;
    if (!bath::cli::parseDiskOption("--obstacle", o, &obstacle, &error)) return fail(kName, error);
    obstacles.push_back(obstacle);
  }
  for (const auto& o : args.all("ellipse")) {
    bath::Obstacle obstacle;
    if (!bath::cli::parseEllipseOption("--ellipse", o, &obstacle, &error)) return fail(kName, error);
    obstacles.push_back(obstacle);
  }

  auto timing = bath::PathTiming::create(*path, spec, &error);
  if (!timing) return fail(kName, error);
  bath::RoutinePlanner planner(std::move(*timing), nav);
  if (!planner.setObstacles(obstacles, &error)) return fail(kName, error);

  std::ofstream file;
  const std::string out_path = args.text("out");
  const bool to_file = args.has("out");
  if (to_file) {
    file.open(out_path);
    if (!file) return fail(kName, "cannot write --out " + out_path);
  }
  std::ostream& out = to_file ? static_cast<std::ostream&>(file) : std::cout;
  out.setf(std::ios::fixed);
  out.precision(6);
  out << "t,target_x,target_y,q_x,q_y,phi\n";
  writeRows(planner, rate_hz, "", out);
  out.flush();
  if (!out) return fail(kName, "writing the CSV failed" + (to_file ? " (" + out_path + ")" : std::string()));
  return 0;
}

const bath::cli::Registrar kReg{kName, &planSpec, &runPlan};

}  // namespace
