// Google Benchmark of the perception stages on 512x424 Kinect-v2-like frames, for profiling
// (`bathassist-cli bench` is the one that compares with PCL and prints the targets).
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/synthetic_box_scene.h"

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

namespace {

using namespace bath;

const std::vector<DepthFramePtr>& frames() {
  static const std::vector<DepthFramePtr> cached = [] {
    std::vector<DepthFramePtr> out;
    std::mt19937 rng(42);
    for (int i = 0; i < 8; ++i) {
      SyntheticBoxScene scene;
      scene.half_extents_m = {0.25, 0.30, 0.10};
      const double phase = 2.0 * std::numbers::pi * i / 8;
      scene.box_pose = Eigen::Translation3d(0.0, 0.0, 1.1) * Eigen::AngleAxisd(0.25 * std::sin(phase), Eigen::Vector3d::UnitY());
      out.push_back(std::make_shared<DepthFrame>(renderSyntheticBoxScene(scene, rng)));
    }
    return out;
  }();
  return cached;
}

RegionSpec boxRegion() {
  RegionSpec spec;
  spec.kind = RegionKind::Box;
  spec.box_min = {-0.6, -0.6, 0.5};
  spec.box_max = {0.6, 0.6, 1.5};
  return spec;
}

void BM_SegmentationBox(benchmark::State& state) {
  frames();  // rendered once, outside the timed loop
  Segmenter seg(boxRegion());
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(seg.run(*frames()[i++ % frames().size()]).pixel_count);
}
BENCHMARK(BM_SegmentationBox)->Unit(benchmark::kMicrosecond);

void BM_CanonicalMapRotated(benchmark::State& state) {
  Segmenter seg(boxRegion());
  const Segmentation& s = seg.run(*frames()[0]);
  CanonicalMap map;
  for (auto _ : state) {
    map.fit(s, MapRotation::PrincipalAxis);
    benchmark::DoNotOptimize(map.angle_rad());
  }
}
BENCHMARK(BM_CanonicalMapRotated)->Unit(benchmark::kMicrosecond);

void BM_SurfacePose(benchmark::State& state) {
  Segmenter seg(boxRegion());
  const DepthFrame& frame = *frames()[1];
  const Segmentation& s = seg.run(frame);
  SurfacePoseConfig config;
  config.window_radius_m = static_cast<double>(state.range(0)) / 1000.0;
  SurfacePoseEstimator est(config);
  for (auto _ : state) benchmark::DoNotOptimize(est.estimate(frame, &s, {256.0, 212.0}, {1.0, 0.0}).normal_cam);
}
BENCHMARK(BM_SurfacePose)->Arg(20)->Arg(30)->Arg(60)->Unit(benchmark::kMicrosecond);

void BM_WholeFrameJob(benchmark::State& state) {
  PathFitterConfig config;
  config.region = boxRegion();
  config.preview_points = static_cast<int>(state.range(0));
  PathFitter fitter(config, *makeLibraryPath("sinusoid", nullptr));
  std::size_t i = 0;
  for (auto _ : state) {
    fitter.update(frames()[i++ % frames().size()], 0.5);
    benchmark::DoNotOptimize(fitter.current().normal_cam);
  }
}
BENCHMARK(BM_WholeFrameJob)->Arg(256)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
