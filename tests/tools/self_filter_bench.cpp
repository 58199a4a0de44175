// Row [E] of `bathassist-cli bench` alone (the self-filter's cost per frame), for profiling it:
// build-ci/tests/tools/bath_self_filter_bench [FRAMES], with BATH_DATA_DIR set as for the picture.
#include "cli/bench_self_filter.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const long frames = argc > 1 ? std::atol(argv[1]) : 300;
  const bath::cli::SelfFilterBench b = bath::cli::benchSelfFilter(frames);
  if (!b.error.empty()) {
    std::fprintf(stderr, "bath_self_filter_bench: %s\n", b.error.c_str());
    return 1;
  }
  std::printf("[E] median %.3f ms, p99 %.3f ms, cpu median %.3f ms over %ld frames; %.1f %% of the image masked, "
              "window %.0f %% hidden\n",
              b.median_ms, b.p99_ms, b.cpu_median_ms, b.frames, 100.0 * b.masked_fraction, 100.0 * b.hidden_window_fraction);
  return 0;
}
