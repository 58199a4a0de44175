#include "engine/path_library.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace bath {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Dense enough that arc-length resampling of curved shapes stays accurate to ~1e-5.
constexpr int kCurveSamples = 2000;
// Resampled points per path: curved multi-period shapes need more than a straight stroke.
constexpr int kResampledPoints = 1024;

std::vector<PathInfo> catalogue() {
  return {
      {"sinusoid",
       "the paper's sinusoid, top to bottom (periods, amplitude, margin)",
       {{"periods", 3, 1, 20, true, "full oscillations"},
        {"amplitude", 0.35, 0.01, 0.5, false, "half width, canonical units"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to the top and bottom edges"}}},
      {"raster",
       "zig-zag rows, left-right then right-left (rows, margin)",
       {{"rows", 5, 1, 50, true, "number of horizontal rows"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to every edge"}}},
      {"columns",
       "zig-zag columns, top-bottom then bottom-top; on a limb, strokes along it (columns, margin)",
       {{"columns", 4, 1, 50, true, "number of vertical columns"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to every edge"}}},
      {"spiral",
       "spiral from the centre outwards (turns, margin)",
       {{"turns", 4, 0.5, 30, false, "revolutions"}, {"margin", 0.1, 0.0, 0.45, false, "gap to every edge"}}},
      {"circles",
       "overlapping scrub circles along the horizontal centre line (circles, radius, margin)",
       {{"circles", 6, 1, 40, true, "number of loops"},
        {"radius", 0.12, 0.01, 0.45, false, "loop radius, canonical units"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to the left and right edges"}}},
      {"stroke-vertical",
       "one straight stroke, top to bottom (position, margin)",
       {{"position", 0.5, 0.0, 1.0, false, "x of the stroke"}, {"margin", 0.1, 0.0, 0.45, false, "gap to the edges"}}},
      {"stroke-horizontal",
       "one straight stroke, left to right (position, margin)",
       {{"position", 0.5, 0.0, 1.0, false, "y of the stroke"}, {"margin", 0.1, 0.0, 0.45, false, "gap to the edges"}}},
      {"bands",
       "bands round a limb, each passed there and back, stepping along it (bands, passes, margin)",
       {{"bands", 4, 1, 30, true, "places along the limb"},
        {"passes", 2, 1, 10, true, "passes round the limb per band"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to every edge"}}},
      {"helix",
       "a helix round the limb's visible half, advancing along it (turns, margin)",
       {{"turns", 4, 0.5, 30, false, "round to one side and back, per turn"},
        {"margin", 0.1, 0.0, 0.45, false, "gap to every edge"}}},
  };
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

CanonicalPath makeSinusoid(const SinusoidParams& p) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(kCurveSamples + 1);
  for (int i = 0; i <= kCurveSamples; ++i) {
    const double s = static_cast<double>(i) / kCurveSamples;
    const double y = p.margin + s * (1.0 - 2.0 * p.margin);
    const double x = 0.5 + p.amplitude * std::sin(kTwoPi * p.periods * s);
    pts.emplace_back(x, y);
  }
  return CanonicalPath("sinusoid", pts, kResampledPoints);
}

CanonicalPath makeRaster(const RasterParams& p) {
  std::vector<Eigen::Vector2d> pts;
  const double lo = p.margin;
  const double hi = 1.0 - p.margin;
  const int rows = std::max(1, p.rows);
  for (int r = 0; r < rows; ++r) {
    const double y = rows == 1 ? 0.5 : lo + (hi - lo) * r / (rows - 1);
    const bool left_to_right = r % 2 == 0;
    pts.emplace_back(left_to_right ? lo : hi, y);
    pts.emplace_back(left_to_right ? hi : lo, y);
  }
  return CanonicalPath("raster", pts, kResampledPoints);
}

CanonicalPath makeColumns(const RasterParams& p) {
  std::vector<Eigen::Vector2d> pts;
  const double lo = p.margin;
  const double hi = 1.0 - p.margin;
  const int columns = std::max(1, p.rows);
  for (int c = 0; c < columns; ++c) {
    const double x = columns == 1 ? 0.5 : lo + (hi - lo) * c / (columns - 1);
    const bool top_to_bottom = c % 2 == 0;
    pts.emplace_back(x, top_to_bottom ? lo : hi);
    pts.emplace_back(x, top_to_bottom ? hi : lo);
  }
  return CanonicalPath("columns", pts, kResampledPoints);
}

CanonicalPath makeSpiral(const SpiralParams& p) {
  std::vector<Eigen::Vector2d> pts;
  const double outer = 0.5 - p.margin;
  const double sweep = kTwoPi * p.turns;
  for (int i = 0; i <= kCurveSamples; ++i) {
    const double s = static_cast<double>(i) / kCurveSamples;
    const double theta = sweep * s;
    pts.emplace_back(0.5 + outer * s * std::cos(theta), 0.5 + outer * s * std::sin(theta));
  }
  return CanonicalPath("spiral", pts, kResampledPoints);
}

CanonicalPath makeScrubCircles(const ScrubCirclesParams& p) {
  std::vector<Eigen::Vector2d> pts;
  // The path starts on the left margin (theta = 0) and the last loop's right-most point (theta = pi, at
  // s = 1 - 1/(2n)) meets the right margin, so the centre covers its span in that fraction of the path.
  const double x_start = p.margin + p.radius;
  const double x_end = 1.0 - p.margin - p.radius;
  const int circles = std::max(1, p.circles);
  const double span_fraction = 1.0 - 0.5 / circles;
  for (int i = 0; i <= kCurveSamples; ++i) {
    const double s = static_cast<double>(i) / kCurveSamples;
    const double theta = kTwoPi * circles * s;
    const double cx = x_start + (x_end - x_start) * s / span_fraction;
    pts.emplace_back(cx - p.radius * std::cos(theta), 0.5 + p.radius * std::sin(theta));
  }
  return CanonicalPath("circles", pts, kResampledPoints);
}

CanonicalPath makeStroke(const StrokeParams& p) {
  const double lo = p.margin;
  const double hi = 1.0 - p.margin;
  if (p.direction == StrokeDirection::Vertical) {
    return CanonicalPath("stroke-vertical", {{p.position, lo}, {p.position, hi}}, kResampledPoints);
  }
  return CanonicalPath("stroke-horizontal", {{lo, p.position}, {hi, p.position}}, kResampledPoints);
}

CanonicalPath makeBands(const BandsParams& p) {
  // A pass round the limb runs along a line across the square; the next pass of the band runs back
  // along a line `gap` further on, joined at the side by a half circle, so the tool never reverses on
  // the spot. Between bands it steps along the limb at the side.
  std::vector<Eigen::Vector2d> pts;
  const double lo = p.margin, hi = 1.0 - p.margin;
  const int bands = std::max(1, p.bands), passes = std::max(1, p.passes);
  const double spacing = bands == 1 ? hi - lo : (hi - lo) / bands;
  const double gap = passes == 1 ? 0.0 : std::min(0.04, 0.5 * spacing / (passes - 1));
  const double r = 0.5 * gap, half_width = 0.5 * gap * (passes - 1);
  bool rightwards = true;
  for (int b = 0; b < bands; ++b) {
    // The bands' outer passes lie on the margins.
    const double centre = bands == 1 ? 0.5 : lo + half_width + (hi - lo - 2.0 * half_width) * b / (bands - 1);
    const double first = centre - half_width;
    for (int k = 0; k < passes; ++k) {
      const double y = first + gap * k;
      const double x0 = rightwards ? lo + r : hi - r, x1 = rightwards ? hi - r : lo + r;
      pts.emplace_back(x0, y);
      pts.emplace_back(x1, y);
      if (k + 1 < passes) {
        // Half circle round the side to the next pass's line.
        const double side = rightwards ? 1.0 : -1.0;
        constexpr int kArc = 24;
        for (int i = 1; i < kArc; ++i) {
          const double a = std::numbers::pi * i / kArc;
          pts.emplace_back(x1 + side * r * std::sin(a), y + r * (1.0 - std::cos(a)));
        }
      }
      rightwards = !rightwards;
    }
  }
  return CanonicalPath("bands", pts, kResampledPoints);
}

CanonicalPath makeHelix(const HelixParams& p) {
  // x is a triangle wave with rounded tips, asin(k sin θ) / asin(k): straight helical stretches
  // (k -> 1) turning round at each side on a curve, not a corner.
  constexpr double kSharpness = 0.9;
  std::vector<Eigen::Vector2d> pts;
  const double lo = p.margin, hi = 1.0 - p.margin;
  const double turns = std::max(0.5, p.turns);
  const double norm = std::asin(kSharpness);
  for (int i = 0; i <= kCurveSamples; ++i) {
    const double s = static_cast<double>(i) / kCurveSamples;
    // Starts at the lo side (θ = -π/2) and each turn goes to hi and back.
    const double tri = std::asin(kSharpness * std::sin(kTwoPi * turns * s - 0.5 * std::numbers::pi)) / norm;
    pts.emplace_back(lo + (hi - lo) * 0.5 * (1.0 + tri), lo + (hi - lo) * s);
  }
  return CanonicalPath("helix", pts, kResampledPoints);
}

std::optional<CanonicalPath> makeCustomPath(const std::string& name, const std::vector<Eigen::Vector2d>& points,
                                            std::string* error) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& q = points[i];
    if (!q.allFinite() || q.x() < 0.0 || q.x() > 1.0 || q.y() < 0.0 || q.y() > 1.0) {
      if (error) {
        *error = "custom path \"" + name + "\": point " + std::to_string(i) + " (" + formatNumber(q.x()) + ", " +
                 formatNumber(q.y()) + ") is outside the canonical square [0,1]^2";
      }
      return std::nullopt;
    }
  }
  CanonicalPath path(name, points, kResampledPoints);
  if (path.empty()) {
    if (error) *error = "custom path \"" + name + "\": needs at least two distinct points";
    return std::nullopt;
  }
  return path;
}

std::vector<PathInfo> libraryPaths() { return catalogue(); }

std::optional<CanonicalPath> makeLibraryPath(const std::string& name, std::string* error) {
  return makeLibraryPath(name, {}, error);
}

std::optional<CanonicalPath> makeLibraryPath(const std::string& name, const std::map<std::string, double>& values,
                                             std::string* error) {
  const auto all = catalogue();
  const auto info = std::find_if(all.begin(), all.end(), [&](const PathInfo& i) { return i.name == name; });
  if (info == all.end()) {
    if (error) {
      std::string names;
      for (const auto& i : all) names += (names.empty() ? "" : ", ") + i.name;
      *error = "unknown path \"" + name + "\" (known: " + names + ")";
    }
    return std::nullopt;
  }
  std::map<std::string, double> v;
  for (const auto& p : info->parameters) v[p.name] = p.default_value;
  for (const auto& [key, value] : values) {
    // A named reference: clang before 16 cannot capture a structured binding in a lambda.
    const std::string& wanted = key;
    const auto param = std::find_if(info->parameters.begin(), info->parameters.end(),
                                    [&](const PathParameter& p) { return p.name == wanted; });
    if (param == info->parameters.end()) {
      if (error) *error = "path \"" + name + "\" has no parameter \"" + key + "\"";
      return std::nullopt;
    }
    if (!std::isfinite(value) || value < param->min_value || value > param->max_value ||
        (param->whole_number && value != std::round(value))) {
      if (error) {
        *error = "path \"" + name + "\": " + key + " = " + formatNumber(value) + " is outside [" +
                 formatNumber(param->min_value) + ", " + formatNumber(param->max_value) + "]" +
                 (param->whole_number ? " or not a whole number" : "");
      }
      return std::nullopt;
    }
    v[key] = value;
  }
  const auto fail = [&](const std::string& why) -> std::optional<CanonicalPath> {
    if (error) *error = "path \"" + name + "\": " + why;
    return std::nullopt;
  };
  if (name == "sinusoid") {
    if (v["amplitude"] > 0.5) return fail("amplitude must be at most 0.5 to stay inside the square");
    return makeSinusoid({static_cast<int>(v["periods"]), v["amplitude"], v["margin"]});
  }
  if (name == "raster") return makeRaster({static_cast<int>(v["rows"]), v["margin"]});
  if (name == "columns") return makeColumns({static_cast<int>(v["columns"]), v["margin"]});
  if (name == "spiral") return makeSpiral({v["turns"], v["margin"]});
  if (name == "circles") {
    if (v["margin"] + v["radius"] > 0.5 + 1e-12) {
      return fail("radius and margin leave no room: margin + radius must be at most 0.5");
    }
    return makeScrubCircles({static_cast<int>(v["circles"]), v["radius"], v["margin"]});
  }
  if (name == "stroke-vertical") return makeStroke({StrokeDirection::Vertical, v["position"], v["margin"]});
  if (name == "bands") return makeBands({static_cast<int>(v["bands"]), static_cast<int>(v["passes"]), v["margin"]});
  if (name == "helix") return makeHelix({v["turns"], v["margin"]});
  return makeStroke({StrokeDirection::Horizontal, v["position"], v["margin"]});
}

}  // namespace bath
