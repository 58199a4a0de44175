#include "devices/kinect_noise_model.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace bath {
namespace {
constexpr std::size_t kTableBits = 18;
}

KinectNoiseModel::KinectNoiseModel(std::uint64_t seed, KinectNoiseParams params)
    : params_(params), state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  gaussian_table_.resize(std::size_t{1} << kTableBits);
  for (auto& g : gaussian_table_) g = unit(rng);
}

double KinectNoiseModel::axialSigma_m(double z_m, double theta_rad) {
  const double half_pi = std::numbers::pi / 2.0;
  const double theta = std::min(std::abs(theta_rad), half_pi - 1e-3);
  const double sigma_mm = 1.5 - 0.5 * z_m + 0.3 * z_m * z_m +
                          0.1 * std::pow(z_m, 1.5) * theta * theta / ((half_pi - theta) * (half_pi - theta));
  return sigma_mm * 1e-3;
}

std::uint64_t KinectNoiseModel::nextBits() {  // splitmix64: fast and good enough for noise
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

float KinectNoiseModel::gaussian() { return gaussian_table_[nextBits() >> (64 - kTableBits)]; }

float KinectNoiseModel::uniform01() { return static_cast<float>(nextBits() >> 40) * (1.0f / 16777216.0f); }

void KinectNoiseModel::apply(const Intrinsics& intrinsics, const std::vector<float>& clean,
                             const std::vector<Eigen::Vector3f>& normals, std::vector<float>* out) {
  const int w = intrinsics.width;
  const int h = intrinsics.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out->assign(clean.size(), nan);
  const double cos_start = std::cos(params_.grazing_start_deg * std::numbers::pi / 180.0);
  const double cos_none = std::cos(params_.grazing_none_deg * std::numbers::pi / 180.0);
  const float lateral = static_cast<float>(params_.lateral_sigma_px);
  const float jump = static_cast<float>(params_.edge_jump_m);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // Lateral noise: the return comes from a neighbouring point of the surface.
      const int su = std::clamp(u + static_cast<int>(std::lround(lateral * gaussian())), 0, w - 1);
      const int sv = std::clamp(v + static_cast<int>(std::lround(lateral * gaussian())), 0, h - 1);
      const std::size_t s = static_cast<std::size_t>(sv) * w + su;
      const float z = clean[s];
      if (!(z >= params_.min_range_m && z <= params_.max_range_m)) continue;
      // Depth edges: mixed returns are discarded by the sensor's own filter.
      bool at_edge = false;
      constexpr int kDu[4] = {1, -1, 0, 0}, kDv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nu = su + kDu[k], nv = sv + kDv[k];
        if (nu < 0 || nv < 0 || nu >= w || nv >= h) continue;
        const float zn = clean[static_cast<std::size_t>(nv) * w + nu];
        if (!(std::abs(zn - z) <= jump)) at_edge = true;  // NaN neighbour counts as an edge
      }
      if (at_edge && uniform01() < params_.edge_drop_probability) continue;
      // Incidence angle between the viewing ray and the normal.
      const Eigen::Vector3f ray = Eigen::Vector3f(static_cast<float>((su - intrinsics.cx) / intrinsics.fx),
                                                  static_cast<float>((sv - intrinsics.cy) / intrinsics.fy), 1.0f)
                                      .normalized();
      const float cos_theta = std::abs(ray.dot(normals[s]));
      if (cos_theta <= cos_none) continue;
      if (cos_theta < cos_start && uniform01() > (cos_theta - cos_none) / (cos_start - cos_none)) continue;
      const double theta = std::acos(std::min(1.0f, cos_theta));
      const double noisy = z + axialSigma_m(z, theta) * gaussian();
      const double q = params_.quantum_m;
      (*out)[static_cast<std::size_t>(v) * w + u] = static_cast<float>(q > 0 ? std::round(noisy / q) * q : noisy);
    }
  }
}

}  // namespace bath
