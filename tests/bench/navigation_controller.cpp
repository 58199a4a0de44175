// Cost of one 100 Hz control cycle of the routine planner (path timing + navigation controller).
#include "engine/path_library.h"
#include "engine/routine_planner.h"

#include <benchmark/benchmark.h>

namespace {

void BM_RoutinePlannerStep(benchmark::State& state) {
  std::string error;
  const auto path = bath::makeLibraryPath("sinusoid", &error);
  const auto timing = bath::PathTiming::create(*path, {}, &error);
  bath::RoutinePlanner planner(*timing);
  std::vector<bath::Obstacle> obstacles;
  for (int i = 0; i < state.range(0); ++i) obstacles.push_back(bath::Obstacle::disk({0.2 + 0.3 * i, 0.5}, 0.08, 0.02));
  planner.setObstacles(obstacles, &error);
  planner.start();
  for (auto _ : state) {
    if (planner.finished()) planner.start();
    benchmark::DoNotOptimize(planner.step(0.01));
  }
}
BENCHMARK(BM_RoutinePlannerStep)->Arg(0)->Arg(1)->Arg(3);

}  // namespace

BENCHMARK_MAIN();
