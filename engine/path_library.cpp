#include "engine/path_library.h"

#include <cmath>
#include <numbers>

namespace bath {
namespace {

// The paper's washing path: a sinusoid across the region.
CanonicalPath sinusoid(int periods = 3, double amplitude = 0.35, double margin = 0.1) {
  std::vector<Eigen::Vector2d> pts;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double y = margin + s * (1.0 - 2.0 * margin);
    const double x = 0.5 + amplitude * std::sin(2.0 * std::numbers::pi * periods * s);
    pts.emplace_back(x, y);
  }
  return CanonicalPath("sinusoid", pts);
}

}  // namespace

std::vector<PathInfo> libraryPaths() { return {{"sinusoid", "the paper's sinusoid (periods 3, amplitude 0.35, margin 0.1)"}}; }

std::optional<CanonicalPath> makeLibraryPath(const std::string& name, std::string* error) {
  if (name == "sinusoid") return sinusoid();
  if (error) *error = "unknown path \"" + name + "\"";
  return std::nullopt;
}

}  // namespace bath
