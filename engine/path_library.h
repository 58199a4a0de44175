// The library of washing paths in canonical space [0,1]^2: typed constructors for each shape and a
// by-name entry point (with named numeric parameters) for routine files, the GUI and the CLI.
#pragma once

#include "engine/canonical_path.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bath {

struct PathParameter {
  std::string name;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  bool whole_number = false;  // counts (periods, rows) must be integers
  std::string summary;
};

struct PathInfo {
  std::string name;
  std::string summary;  // one line, names the parameters
  std::vector<PathParameter> parameters;
};

// The paper's path: x oscillates about the vertical centre line while y sweeps from top to bottom.
struct SinusoidParams {
  int periods = 3;
  double amplitude = 0.35;  // canonical units, half the peak-to-peak width
  double margin = 0.1;      // distance kept from the top and bottom edges
};
// Boustrophedon rows (zig-zag), left to right then right to left.
struct RasterParams {
  int rows = 5;
  double margin = 0.1;
};
// Archimedean spiral from the centre outwards.
struct SpiralParams {
  double turns = 4.0;
  double margin = 0.1;
};
// Overlapping scrub circles whose centre travels along the horizontal centre line.
struct ScrubCirclesParams {
  int circles = 6;
  double radius = 0.12;
  double margin = 0.1;
};
enum class StrokeDirection : int { Vertical = 0, Horizontal };
// One straight stroke across the region.
struct StrokeParams {
  StrokeDirection direction = StrokeDirection::Vertical;
  double position = 0.5;  // x of a vertical stroke, y of a horizontal one
  double margin = 0.1;
};

// Paths that wrap (for the cylinder map of a limb, engine/cylinder_map.h, where canonical x runs
// round the limb's axis over its visible half and y along it). Bands: passes round the limb at
// `bands` places along it, each `passes` times there and back (a carer wraps the cloth round and
// back), stepping along the limb at a side between bands.
struct BandsParams {
  int bands = 4;
  int passes = 2;
  double margin = 0.1;
};
// A helix over the visible half: each turn goes round to one side and back (the limb's far half is
// out of reach) while the path advances steadily along the limb, so every stretch is a helical one.
struct HelixParams {
  double turns = 4.0;
  double margin = 0.1;
};

CanonicalPath makeSinusoid(const SinusoidParams& p);
CanonicalPath makeRaster(const RasterParams& p);
// The raster turned a quarter: `rows` columns top to bottom, then bottom to top. On the cylinder map
// of a limb (y along its axis) the strokes run along the limb, where the tool travels no farther
// than the skin; rows run round it, where the tool at its stand-off swings (r + stand-off) / r farther.
CanonicalPath makeColumns(const RasterParams& p);
CanonicalPath makeSpiral(const SpiralParams& p);
CanonicalPath makeScrubCircles(const ScrubCirclesParams& p);
CanonicalPath makeStroke(const StrokeParams& p);
CanonicalPath makeBands(const BandsParams& p);
CanonicalPath makeHelix(const HelixParams& p);
// A carer's drawing, already in canonical units. nullopt and *error set when fewer than two distinct
// finite points remain or a point lies outside [0,1]^2.
std::optional<CanonicalPath> makeCustomPath(const std::string& name, const std::vector<Eigen::Vector2d>& points,
                                            std::string* error);

// Every library path name with a one-line description and its parameters.
std::vector<PathInfo> libraryPaths();

// Builds a library path with its default parameters; nullopt and *error set for an unknown name.
std::optional<CanonicalPath> makeLibraryPath(const std::string& name, std::string* error);
// Builds a library path, overriding defaults by parameter name. Unknown names and out-of-range
// values give nullopt and a one-line *error naming the path and the parameter.
std::optional<CanonicalPath> makeLibraryPath(const std::string& name, const std::map<std::string, double>& values,
                                             std::string* error);

}  // namespace bath
