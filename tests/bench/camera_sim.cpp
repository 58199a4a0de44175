// Per-frame cost of the simulated camera (render + noise) for each scene, and of the PCD reader.
#include "devices/back_scene.h"
#include "devices/box_scene.h"
#include "devices/depth_renderer.h"
#include "devices/kinect_noise_model.h"
#include "devices/pcd_file.h"
#include "devices/simulated_camera.h"
#include "engine/segmentation.h"

#include <benchmark/benchmark.h>

#include <string>

namespace {

void BM_SimBoxMovingFrame(benchmark::State& state) {
  bath::SimulatedCamera cam(std::make_unique<bath::BoxScene>(bath::BoxMotion::Moving));
  std::uint64_t s = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cam.renderFrame(s++));
}
BENCHMARK(BM_SimBoxMovingFrame)->Unit(benchmark::kMillisecond);

void BM_SimBackFrame(benchmark::State& state) {
  std::string error;
  auto scene = bath::BackScene::load(bath::BackScene::defaultMeshPath(), &error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  bath::SimulatedCamera cam(std::move(scene));
  std::uint64_t s = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cam.renderFrame(s++));
}
BENCHMARK(BM_SimBackFrame)->Unit(benchmark::kMillisecond);

void BM_NoiseOnly(benchmark::State& state) {
  bath::DepthRenderer r(bath::Intrinsics::kinectV2());
  bath::BoxScene(bath::BoxMotion::Static).render(0.0, r, nullptr);
  bath::KinectNoiseModel model(1);
  std::vector<float> out;
  for (auto _ : state) {
    model.apply(r.intrinsics(), r.depth_m(), r.normals(), &out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_NoiseOnly)->Unit(benchmark::kMillisecond);

void BM_RenderBackOnly(benchmark::State& state) {
  std::string error;
  auto scene = bath::BackScene::load(bath::BackScene::defaultMeshPath(), &error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  bath::DepthRenderer r(bath::Intrinsics::kinectV2());
  double t = 0;
  for (auto _ : state) {
    r.clear();
    scene->render(t += 1.0 / 30.0, r, nullptr);
    benchmark::DoNotOptimize(r.depth_m().data());
  }
}
BENCHMARK(BM_RenderBackOnly)->Unit(benchmark::kMillisecond);

// The back preset (what the engine and the GUI's preview run on every sim:back frame) on a few
// rendered frames.
void BM_SegmentBackPreset(benchmark::State& state) {
  std::string error;
  auto scene = bath::BackScene::load(bath::BackScene::defaultMeshPath(), &error);
  if (!scene) {
    state.SkipWithError(error.c_str());
    return;
  }
  bath::SimulatedCamera cam(std::move(scene));
  std::vector<bath::DepthFramePtr> frames;
  for (std::uint64_t s = 0; s < 8; ++s) frames.push_back(cam.renderFrame(s * 7));
  bath::RegionSpec spec;
  spec.kind = bath::RegionKind::BackPreset;
  bath::Segmenter segmenter(spec);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(segmenter.run(*frames[i++ % frames.size()]).pixel_count);
}
BENCHMARK(BM_SegmentBackPreset)->Unit(benchmark::kMillisecond);

void BM_ReadBinaryCompressedPcd(benchmark::State& state) {
  const std::string path = std::string(BATH_SHARED_DATA_DIR) + "/pcl_people/five_people.pcd";
  for (auto _ : state) {
    std::string error;
    benchmark::DoNotOptimize(bath::readPcdDepth(path, &error));
  }
}
BENCHMARK(BM_ReadBinaryCompressedPcd)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
