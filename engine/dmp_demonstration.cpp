#include "engine/dmp_demonstration.h"

#include <algorithm>
#include <cmath>

namespace bath {

std::string checkDemonstration(const std::vector<TimedPoint>& demo, std::size_t min_points) {
  if (demo.size() < min_points) {
    return "demonstration has " + std::to_string(demo.size()) + " points, needs at least " + std::to_string(min_points);
  }
  for (std::size_t i = 0; i < demo.size(); ++i) {
    if (!std::isfinite(demo[i].t_s) || !demo[i].p.allFinite()) {
      return "demonstration point " + std::to_string(i) + " is not finite";
    }
    if (i > 0 && !(demo[i].t_s > demo[i - 1].t_s)) {
      return "demonstration times must increase strictly (point " + std::to_string(i) + ")";
    }
  }
  return {};
}

UniformDemonstration resampleDemonstration(const std::vector<TimedPoint>& demo, int samples, DemoBoundary boundary) {
  UniformDemonstration out;
  const int n = std::max(samples, 3);
  const double t0 = demo.front().t_s;
  const double span = demo.back().t_s - t0;
  const bool periodic = boundary == DemoBoundary::Periodic;
  out.dt_s = periodic ? span / n : span / (n - 1);
  std::size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * out.dt_s;
    while (seg + 1 < demo.size() && demo[seg].t_s < t) ++seg;
    const double w = std::clamp((t - demo[seg - 1].t_s) / (demo[seg].t_s - demo[seg - 1].t_s), 0.0, 1.0);
    out.t_s.push_back(t - t0);
    out.y.push_back(demo[seg - 1].p + w * (demo[seg].p - demo[seg - 1].p));
  }
  const auto differentiate = [&](const std::vector<Eigen::Vector2d>& v) {
    std::vector<Eigen::Vector2d> d(v.size());
    const int m = static_cast<int>(v.size());
    for (int k = 0; k < m; ++k) {
      if (periodic) {
        d[k] = (v[(k + 1) % m] - v[(k + m - 1) % m]) / (2.0 * out.dt_s);
      } else if (k == 0) {
        d[k] = (v[1] - v[0]) / out.dt_s;
      } else if (k == m - 1) {
        d[k] = (v[m - 1] - v[m - 2]) / out.dt_s;
      } else {
        d[k] = (v[k + 1] - v[k - 1]) / (2.0 * out.dt_s);
      }
    }
    return d;
  };
  out.yd = differentiate(out.y);
  out.ydd = differentiate(out.yd);
  return out;
}

}  // namespace bath
