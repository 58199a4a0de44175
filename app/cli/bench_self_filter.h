// `bathassist-cli bench`'s self-filter row: the cost of masking the arm (devices/robot_self_filter.h)
// and keeping the surface memory under it, per 512x424 frame on one thread.
#pragma once

#include <string>

namespace bath::cli {

struct SelfFilterBench {
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double cpu_median_ms = 0.0;
  double masked_fraction = 0.0;  // of the image's pixels, robot or shadow, on average
  double hidden_window_fraction = 0.0;  // of the window under the tool, hidden, on average
  long frames = 0;
  std::string error;  // non-empty: the arm's model could not be read; nothing was timed
};

// Renders a few simulated box frames with the arm moving over the face, then times filter() and
// one window check per frame over `frames_n` frames.
SelfFilterBench benchSelfFilter(long frames_n);

inline constexpr double kSelfFilterTarget_ms = 0.1;

}  // namespace bath::cli
