// Helpers shared by the camera tests: scratch folders and synthetic frames.
#pragma once

#include "engine/depth_frame.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace bath::test {

inline std::string sharedData(const std::string& rel) { return std::string(BATH_SHARED_DATA_DIR) + "/" + rel; }

// A fresh, empty folder under the system temp dir, named after the test.
inline std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bath_camera_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A slanted plane with holes, like a real frame: depth 0.8..1.6 m, every 7th pixel no return.
inline DepthFrame syntheticFrame(std::uint64_t sequence, const Intrinsics& k = Intrinsics::kinectV2()) {
  DepthFrame f;
  f.intrinsics = k;
  f.sequence = sequence;
  f.depth_m.resize(static_cast<std::size_t>(k.width) * k.height);
  std::mt19937 rng(static_cast<unsigned>(sequence) + 7u);
  std::uniform_real_distribution<float> jitter(-0.002f, 0.002f);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      f.depth_m[i] = (i % 7 == 3) ? DepthFrame::kNoReturn : 0.8f + 0.8f * u / k.width + 0.1f * v / k.height + jitter(rng);
    }
  return f;
}

// Copies the first `bytes` bytes of a file (a truncated copy).
inline void truncatedCopy(const std::string& from, const std::filesystem::path& to, std::size_t bytes) {
  std::ifstream in(from, std::ios::binary);
  std::string data(bytes, '\0');
  in.read(data.data(), static_cast<std::streamsize>(bytes));
  std::ofstream out(to, std::ios::binary);
  out.write(data.data(), in.gcount());
}

}  // namespace bath::test
