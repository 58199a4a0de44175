#include "devices/kinect_noise_model.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace bath {
namespace {
// Small tables stay in cache: random lookups into megabyte tables cost more than the maths.
constexpr std::size_t kTableBits = 14;

// acos with |error| < 7e-5 rad (Abramowitz & Stegun 4.4.45), for c in [0, 1].
inline float fastAcos(float c) {
  return std::sqrt(1.0f - c) * (1.5707288f + c * (-0.2121144f + c * (0.0742610f - 0.0187293f * c)));
}
}

KinectNoiseModel::KinectNoiseModel(std::uint64_t seed, KinectNoiseParams params)
    : params_(params), state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  gaussian_table_.resize(std::size_t{1} << kTableBits);
  for (auto& g : gaussian_table_) g = unit(rng);
  // Exactly zero mean and unit variance, so that a small table does not bias the noise level.
  double mean = 0.0, var = 0.0;
  for (float g : gaussian_table_) mean += g;
  mean /= static_cast<double>(gaussian_table_.size());
  for (float g : gaussian_table_) var += (g - mean) * (g - mean);
  const double scale = 1.0 / std::sqrt(var / static_cast<double>(gaussian_table_.size()));
  for (auto& g : gaussian_table_) g = static_cast<float>((g - mean) * scale);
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
  if (rays_.size() != clean.size() || ray_intrinsics_.fx != intrinsics.fx || ray_intrinsics_.cx != intrinsics.cx ||
      ray_intrinsics_.fy != intrinsics.fy || ray_intrinsics_.cy != intrinsics.cy) {
    // Unit viewing rays, once per geometry: a square root per pixel and frame is not needed.
    ray_intrinsics_ = intrinsics;
    rays_.resize(clean.size());
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u)
        rays_[static_cast<std::size_t>(v) * w + u] =
            Eigen::Vector3f(static_cast<float>((u - intrinsics.cx) / intrinsics.fx),
                            static_cast<float>((v - intrinsics.cy) / intrinsics.fy), 1.0f)
                .normalized();
  }
  if (lateral_table_.empty()) {
    lateral_table_.resize(gaussian_table_.size());
    for (std::size_t i = 0; i < gaussian_table_.size(); ++i)
      lateral_table_[i] = static_cast<std::int8_t>(std::clamp(std::lround(params_.lateral_sigma_px * gaussian_table_[i]), -100L, 100L));
  }
  const float cos_start = static_cast<float>(std::cos(params_.grazing_start_deg * std::numbers::pi / 180.0));
  const float cos_none = static_cast<float>(std::cos(params_.grazing_none_deg * std::numbers::pi / 180.0));
  const float jump = static_cast<float>(params_.edge_jump_m);
  const float min_z = static_cast<float>(params_.min_range_m), max_z = static_cast<float>(params_.max_range_m);
  const double q = params_.quantum_m;
  const float qf = static_cast<float>(q), inv_q = q > 0 ? static_cast<float>(1.0 / q) : 0.0f;
  const float half_pi = std::numbers::pi_v<float> / 2.0f;
  // Pass 1, in image order: everything that depends only on the source pixel (range, depth edge,
  // incidence, axial sigma), so the random pass below reads a byte and two floats per pixel instead
  // of a ray and a normal scattered over megabytes. The same expressions as before, so the same bits.
  const std::size_t n = clean.size();
  code_.resize(n);
  sigma_.resize(n);
  keep_.resize(n);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * w;
    const float* up = v > 0 ? clean.data() + row - w : nullptr;
    const float* down = v + 1 < h ? clean.data() + row + w : nullptr;
    const float* mid = clean.data() + row;
    for (int u = 0; u < w; ++u) {
      const std::size_t s = row + static_cast<std::size_t>(u);
      const float z = mid[u];
      if (!(z >= min_z && z <= max_z)) {
        code_[s] = 0;
        continue;
      }
      // Depth edges: mixed returns are discarded by the sensor's own filter. NaN neighbours count.
      bool at_edge = false;
      if (u + 1 < w && !(std::abs(mid[u + 1] - z) <= jump)) at_edge = true;
      if (u > 0 && !(std::abs(mid[u - 1] - z) <= jump)) at_edge = true;
      if (down && !(std::abs(down[u] - z) <= jump)) at_edge = true;
      if (up && !(std::abs(up[u] - z) <= jump)) at_edge = true;
      std::uint8_t code = static_cast<std::uint8_t>(kInRange | (at_edge ? kAtEdge : 0));
      // Incidence angle between the viewing ray and the normal.
      const float cos_theta = std::abs(rays_[s].dot(normals[s]));
      if (cos_theta <= cos_none) {
        code_[s] = static_cast<std::uint8_t>(code | kNoReturn);
        continue;
      }
      if (cos_theta < cos_start) {
        code = static_cast<std::uint8_t>(code | kGrazing);
        keep_[s] = (cos_theta - cos_none) / (cos_start - cos_none);
      }
      // The same formula as axialSigma_m, in float with a fast acos: this runs 200 000 times a frame.
      const float theta = fastAcos(std::min(cos_theta, 1.0f));
      const float rest = half_pi - theta;
      sigma_[s] = (1.5f - 0.5f * z + 0.3f * z * z + 0.1f * z * std::sqrt(z) * theta * theta / (rest * rest)) * 1e-3f;
      code_[s] = code;
    }
  }
  // Pass 2: one draw per pixel picks its source (lateral noise), further draws only where the
  // source needs them, in the order the model always drew them.
  const std::uint8_t* codes = code_.data();
  float* o = out->data();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      // Lateral noise: the return comes from a neighbouring point of the surface.
      const std::uint64_t bits = nextBits();
      const int su = std::clamp(u + lateral_table_[bits >> (64 - kTableBits)], 0, w - 1);
      const int sv = std::clamp(v + lateral_table_[(bits >> 8) & ((std::uint64_t{1} << kTableBits) - 1)], 0, h - 1);
      const std::size_t s = static_cast<std::size_t>(sv) * w + su;
      const std::uint8_t code = codes[s];
      if (code == 0) continue;
      if ((code & kAtEdge) && uniform01() < params_.edge_drop_probability) continue;
      if (code & kNoReturn) continue;
      if ((code & kGrazing) && uniform01() > keep_[s]) continue;
      const float noisy = clean[s] + sigma_[s] * gaussian();
      o[static_cast<std::size_t>(v) * w + u] = q > 0 ? std::floor(noisy * inv_q + 0.5f) * qf : noisy;
    }
  }
}

}  // namespace bath
