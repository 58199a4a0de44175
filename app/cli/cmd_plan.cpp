// bathassist-cli plan: runs a routine (library path, timing, obstacles) through the navigation-function
// controller offline and writes one CSV row per control step, for researchers to inspect or plot.
#include "cli/command.h"

#include "engine/path_library.h"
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

void printHelp(std::ostream& out) {
  out << "usage: bathassist-cli plan --path NAME [--param KEY=VALUE]... [--duration S | --speed V]\n"
         "       bathassist-cli plan --path custom --points FILE ...   (a drawing: one x,y line per point)\n"
         "         [--repetitions N] [--ramp S] [--rate HZ] [--obstacle CX,CY,R[,MARGIN]]...\n"
         "         [--ellipse CX,CY,A,B,ANGLE_DEG[,MARGIN]]... [--max-speed V] [--kappa K]\n"
         "         [--goal-radius R] [--out FILE]\n\n"
         "Runs the routine through the navigation-function controller and writes CSV\n"
         "t,target_x,target_y,q_x,q_y,phi (canonical units, one row per step; stdout without --out).\n\n"
         "  --duration S      seconds per pass, ramps included (default 30)\n"
         "  --speed V         cruise speed in canonical units per second (instead of --duration)\n"
         "  --repetitions N   passes over the path (default 1); open paths go back and forth\n"
         "  --ramp S          smooth start and stop time (default 1)\n"
         "  --rate HZ         control rate (default 100)\n"
         "  --obstacle        disk centre and radius in canonical units, optional safety margin\n"
         "  --ellipse         ellipse centre, semi-axes, rotation in degrees, optional safety margin\n"
         "  --max-speed V     speed cap on q (default 0.25 canonical units/s)\n\n"
         "paths and their parameters (--param KEY=VALUE):\n"
         "  custom: a carer's drawing from --points FILE (x,y per line in [0,1], '#' comments)\n";
  for (const auto& p : bath::libraryPaths()) {
    out << "  " << p.name << ": " << p.summary << "\n";
    for (const auto& k : p.parameters) {
      out << "      " << k.name << " (default " << k.default_value << ", " << k.min_value << ".." << k.max_value
          << ") " << k.summary << "\n";
    }
  }
}

bool parseList(const std::string& text, const std::string& what, std::vector<double>* values) {
  std::stringstream in(text);
  std::string item;
  values->clear();
  while (std::getline(in, item, ',')) {
    double v = 0.0;
    if (!bath::cli::parseDouble(item, what, &v)) return false;
    values->push_back(v);
  }
  return true;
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

bool inSquare(double x, double y) { return x >= 0.0 && x <= 1.0 && y >= 0.0 && y <= 1.0; }

int runPlan(const bath::cli::Args& args) {
  using bath::cli::fail;
  if (bath::cli::hasFlag(args, "help") || bath::cli::hasFlag(args, "h")) {
    printHelp(std::cout);
    return 0;
  }
  static const std::set<std::string> kValued = {"path",  "param",     "duration",  "speed",       "repetitions",
                                                "ramp",  "rate",      "obstacle",  "ellipse",     "max-speed",
                                                "kappa", "goal-radius", "out", "points"};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const std::string key = a.rfind("--", 0) == 0 ? a.substr(2, a.find('=') == std::string::npos ? std::string::npos
                                                                                                  : a.find('=') - 2)
                                                  : std::string();
    if (key.empty() || !kValued.count(key)) return fail(kName, "unknown argument \"" + a + "\" (see --help)");
    if (a.find('=') == std::string::npos) {
      if (i + 1 >= args.size()) return fail(kName, "--" + key + " needs a value");
      ++i;
    }
  }

  std::string path_name;
  if (!bath::cli::optionValue(args, "path", &path_name)) return fail(kName, "--path NAME is required (see --help)");
  std::map<std::string, double> params;
  for (const auto& kv : bath::cli::optionValues(args, "param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) return fail(kName, "--param expects KEY=VALUE, got \"" + kv + "\"");
    double v = 0.0;
    if (!bath::cli::parseDouble(kv.substr(eq + 1), "--param " + kv.substr(0, eq), &v)) return 2;
    params[kv.substr(0, eq)] = v;
  }
  std::string error;
  std::string points_file;
  const bool has_points = bath::cli::optionValue(args, "points", &points_file);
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
  std::string text;
  if (bath::cli::optionValue(args, "duration", &text)) {
    if (!bath::cli::parseDouble(text, "--duration", &spec.pass_duration_s)) return 2;
    if (!(spec.pass_duration_s > 0.0) || !std::isfinite(spec.pass_duration_s)) {
      return fail(kName, "--duration must be a positive number of seconds, got " + text);
    }
  }
  if (bath::cli::optionValue(args, "speed", &text)) {
    if (!bath::cli::parseDouble(text, "--speed", &spec.speed_per_s)) return 2;
    if (!(spec.speed_per_s > 0.0) || !std::isfinite(spec.speed_per_s)) return fail(kName, "--speed must be positive, got " + text);
    spec.pace = bath::PaceMode::Speed;
  }
  if (bath::cli::optionValue(args, "repetitions", &text)) {
    long n = 0;
    if (!bath::cli::parseInt(text, "--repetitions", &n)) return 2;
    if (n < 1 || n > 1000) return fail(kName, "--repetitions must be between 1 and 1000, got " + text);
    spec.repetitions = static_cast<int>(n);
  }
  if (bath::cli::optionValue(args, "ramp", &text)) {
    if (!bath::cli::parseDouble(text, "--ramp", &spec.ramp_s)) return 2;
    if (!(spec.ramp_s >= 0.0)) return fail(kName, "--ramp must be zero or positive, got " + text);
  }
  double rate_hz = 100.0;
  if (bath::cli::optionValue(args, "rate", &text)) {
    if (!bath::cli::parseDouble(text, "--rate", &rate_hz)) return 2;
    if (!(rate_hz > 0.0) || rate_hz > 10000.0) return fail(kName, "--rate must be in (0, 10000] Hz, got " + text);
  }
  bath::NavigationParams nav;
  if (bath::cli::optionValue(args, "max-speed", &text)) {
    if (!bath::cli::parseDouble(text, "--max-speed", &nav.max_speed_per_s)) return 2;
    if (!(nav.max_speed_per_s > 0.0)) return fail(kName, "--max-speed must be positive, got " + text);
  }
  if (bath::cli::optionValue(args, "kappa", &text)) {
    if (!bath::cli::parseDouble(text, "--kappa", &nav.kappa)) return 2;
    if (!(nav.kappa > 0.0)) return fail(kName, "--kappa must be positive, got " + text);
  }
  if (bath::cli::optionValue(args, "goal-radius", &text)) {
    if (!bath::cli::parseDouble(text, "--goal-radius", &nav.goal_radius)) return 2;
    if (!(nav.goal_radius > 0.0)) return fail(kName, "--goal-radius must be positive, got " + text);
  }

  std::vector<bath::Obstacle> obstacles;
  std::vector<double> v;
  for (const auto& o : bath::cli::optionValues(args, "obstacle")) {
    if (!parseList(o, "--obstacle", &v)) return 2;
    if (v.size() != 3 && v.size() != 4) return fail(kName, "--obstacle expects CX,CY,R[,MARGIN], got \"" + o + "\"");
    if (!inSquare(v[0], v[1])) return fail(kName, "--obstacle " + o + ": centre lies outside the canonical square [0,1]^2");
    if (!(v[2] > 0.0) || v[2] >= 1.0) return fail(kName, "--obstacle " + o + ": radius must be in (0, 1)");
    const double margin = v.size() == 4 ? v[3] : 0.0;
    if (!(margin >= 0.0)) return fail(kName, "--obstacle " + o + ": margin must be zero or positive");
    obstacles.push_back(bath::Obstacle::disk({v[0], v[1]}, v[2], margin));
  }
  for (const auto& o : bath::cli::optionValues(args, "ellipse")) {
    if (!parseList(o, "--ellipse", &v)) return 2;
    if (v.size() != 5 && v.size() != 6) return fail(kName, "--ellipse expects CX,CY,A,B,ANGLE_DEG[,MARGIN], got \"" + o + "\"");
    if (!inSquare(v[0], v[1])) return fail(kName, "--ellipse " + o + ": centre lies outside the canonical square [0,1]^2");
    if (!(v[2] > 0.0) || !(v[3] > 0.0) || v[2] >= 1.0 || v[3] >= 1.0) {
      return fail(kName, "--ellipse " + o + ": semi-axes must be in (0, 1)");
    }
    const double margin = v.size() == 6 ? v[5] : 0.0;
    if (!(margin >= 0.0)) return fail(kName, "--ellipse " + o + ": margin must be zero or positive");
    obstacles.push_back(bath::Obstacle::ellipse({v[0], v[1]}, v[2], v[3], v[4] * std::numbers::pi / 180.0, margin));
  }

  auto timing = bath::PathTiming::create(*path, spec, &error);
  if (!timing) return fail(kName, error);
  bath::RoutinePlanner planner(std::move(*timing), nav);
  if (!planner.setObstacles(obstacles, &error)) return fail(kName, error);

  std::ofstream file;
  std::string out_path;
  const bool to_file = bath::cli::optionValue(args, "out", &out_path);
  if (to_file) {
    file.open(out_path);
    if (!file) return fail(kName, "cannot write --out " + out_path);
  }
  std::ostream& out = to_file ? static_cast<std::ostream&>(file) : std::cout;
  out.setf(std::ios::fixed);
  out.precision(6);
  out << "t,target_x,target_y,q_x,q_y,phi\n";
  const double dt = 1.0 / rate_hz;
  // Hard bound on rows: the timed path plus the planner's settle timeout, with slack for rounding.
  const long max_rows = static_cast<long>(std::ceil((planner.timing().totalDuration_s() + 11.0) * rate_hz)) + 2;
  bath::PlanSample s = planner.start();
  for (long row = 0; row < max_rows; ++row) {
    out << s.t_s << ',' << s.target.x() << ',' << s.target.y() << ',' << s.q.x() << ',' << s.q.y() << ',' << s.phi
        << '\n';
    if (s.state == bath::PlanState::Finished) break;
    s = planner.step(dt);
  }
  out.flush();
  if (!out) return fail(kName, "writing the CSV failed" + (to_file ? " (" + out_path + ")" : std::string()));
  return 0;
}

const bath::cli::Registrar kReg{kName, "run a washing routine through the controller, write CSV", &runPlan};

}  // namespace
