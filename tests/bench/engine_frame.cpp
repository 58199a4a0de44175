// What a new sim:back frame costs the engine thread with the method's FitterMapper: the whole
// update (segmentation, canonical map, edge mask), the part before the command, the one pose the
// current target needs, and 48 preview points. Frames are rendered once up front, so only the engine side is timed.
#include "devices/back_scene.h"
#include "devices/simulated_camera.h"
#include "engine/fitter_mapper.h"
#include "engine/routine.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

struct BackFrames {
  std::vector<bath::DepthFramePtr> frames;
  std::string error;
  BackFrames() {
    auto scene = bath::BackScene::load(bath::BackScene::defaultMeshPath(), &error);
    if (!scene) return;
    bath::SimulatedCamera cam(std::move(scene));
    for (std::uint64_t s = 0; s < 30; ++s) frames.push_back(cam.renderFrame(s));
  }
};

const BackFrames& backFrames() {
  static const BackFrames f;
  return f;
}

bool configured(bath::FitterMapper* mapper, benchmark::State& state) {
  const BackFrames& f = backFrames();
  if (f.frames.empty()) {
    state.SkipWithError(f.error.c_str());
    return false;
  }
  std::string error;
  auto routine = bath::routineForPath("sinusoid", &error);
  if (!routine || !mapper->configure(*routine, &error)) {
    state.SkipWithError(error.c_str());
    return false;
  }
  for (const auto& frame : f.frames) {
    mapper->update(frame);
    mapper->finishFrame();
  }
  return true;
}

// The whole per-frame perception in one step (segmentation included).
void BM_FitterUpdateSimBack(benchmark::State& state) {
  bath::FitterMapper mapper;
  if (!configured(&mapper, state)) return;
  const auto& frames = backFrames().frames;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mapper.update(frames[i++ % frames.size()]));
}
BENCHMARK(BM_FitterUpdateSimBack)->Unit(benchmark::kMicrosecond);

// What the engine does before the command (edge mask of the new depth inside the previous
// segmentation, then the current pose) and after it (finishFrame: the segmentation).
bath::FitterMapperConfig deferred() {
  bath::FitterMapperConfig c;
  c.defer_segmentation = true;
  return c;
}

void BM_FitterBeforeCommandSimBack(benchmark::State& state) {
  bath::FitterMapper mapper(deferred());
  if (!configured(&mapper, state)) return;
  const auto& frames = backFrames().frames;
  std::size_t i = 0;
  for (auto _ : state) {
    mapper.update(frames[i++ % frames.size()]);
    benchmark::DoNotOptimize(mapper.map({0.3, 0.5}, {1.0, 0.0}, 0.2));
    state.PauseTiming();
    mapper.finishFrame();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_FitterBeforeCommandSimBack)->Unit(benchmark::kMicrosecond);

void BM_FitterCurrentPoseSimBack(benchmark::State& state) {
  bath::FitterMapper mapper;
  if (!configured(&mapper, state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(mapper.map({0.3, 0.5}, {1.0, 0.0}, 0.2));
}
BENCHMARK(BM_FitterCurrentPoseSimBack)->Unit(benchmark::kMicrosecond);

void BM_FitterPreview48SimBack(benchmark::State& state) {
  bath::FitterMapper mapper;
  if (!configured(&mapper, state)) return;
  for (auto _ : state)
    for (int k = 0; k < 48; ++k)
      benchmark::DoNotOptimize(mapper.map({0.05 + 0.9 * k / 47.0, 0.5 + 0.3 * ((k % 8) / 8.0 - 0.5)}, {1.0, 0.0}, 0.0));
}
BENCHMARK(BM_FitterPreview48SimBack)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
