// The Kinect v2 sensor noise of method.md, applied to a clean rendered depth image: axial noise
// growing with distance and incidence angle, lateral noise, missing returns at grazing angles and
// depth edges, range limits and 1 mm quantisation.
#pragma once

#include "engine/depth_frame.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace bath {

struct KinectNoiseParams {
  double lateral_sigma_px = 1.6;
  // Returns fade out between these incidence angles (ray vs. normal), degrees.
  double grazing_start_deg = 70.0;
  double grazing_none_deg = 84.0;
  // A pixel next to a depth jump larger than this may lose its return (mixed pixels are discarded).
  double edge_jump_m = 0.04;
  double edge_drop_probability = 0.5;
  double min_range_m = 0.5;
  double max_range_m = 4.5;
  double quantum_m = 0.001;  // the sensor reports whole millimetres
};

class KinectNoiseModel {
 public:
  explicit KinectNoiseModel(std::uint64_t seed, KinectNoiseParams params = {});

  // Axial standard deviation in metres (Fankhauser et al. 2015) at depth z and incidence theta.
  static double axialSigma_m(double z_m, double theta_rad);

  // Writes the noisy image of `clean` (depth + normals from DepthRenderer) into *out.
  void apply(const Intrinsics& intrinsics, const std::vector<float>& clean_depth_m,
             const std::vector<Eigen::Vector3f>& normals, std::vector<float>* out);

  const KinectNoiseParams& params() const { return params_; }

 private:
  std::uint64_t nextBits();
  float gaussian();  // from a precomputed table: the hot loop cannot afford Box-Muller per pixel
  float uniform01();

  KinectNoiseParams params_;
  std::uint64_t state_;
  std::vector<float> gaussian_table_;
  std::vector<std::int8_t> lateral_table_;         // whole-pixel lateral offsets, same distribution
  std::vector<Eigen::Vector3f> rays_;       // unit viewing ray per pixel
  Intrinsics ray_intrinsics_;
  // Per source pixel of the clean image, rebuilt each frame by apply(): what the sensor does with a
  // return from there (kInRange..kGrazing bits), its axial sigma and, at grazing incidence, the
  // chance that the return is kept.
  static constexpr std::uint8_t kInRange = 1, kAtEdge = 2, kNoReturn = 4, kGrazing = 8;
  std::vector<std::uint8_t> code_;
  std::vector<float> sigma_, keep_;
};

}  // namespace bath
