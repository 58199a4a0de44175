#include "cli/bench_self_filter.h"

#include "devices/box_scene.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_camera.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace bath::cli {
namespace {

double threadCpuNowMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), q * static_cast<double>(v.size())))];
}

// The tool over the box face at time t: a slow horizontal sweep, 0.2 m before the face.
Pose toolAt(double t_s) {
  Pose p;
  p.position = Eigen::Vector3d(0.12 * std::sin(0.8 * t_s), 0.08 * std::cos(0.5 * t_s), 0.8);
  return p;
}

}  // namespace

SelfFilterBench benchSelfFilter(long frames_n) {
  SelfFilterBench out;
  auto model = RobotModel::load(RobotModel::defaultPath(), &out.error);
  if (!model) return out;
  constexpr int kFrames = 16;
  constexpr double kPeriod_s = 1.0 / 30.0;
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::hours(1);
  auto stampOf = [&](long i) {
    return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kPeriod_s * static_cast<double>(i)));
  };
  SimulatedCamera camera(std::make_unique<BoxScene>(BoxMotion::Static), 30.0, 3);
  std::vector<DepthFramePtr> frames;
  camera.setRobot(model, RobotMount{}, [](Clock::time_point t, Pose* p) {
    *p = toolAt(std::chrono::duration<double>(t.time_since_epoch()).count());
    return true;
  });
  for (int i = 0; i < kFrames; ++i) frames.push_back(camera.renderFrame(static_cast<std::uint64_t>(i), stampOf(i)));

  RobotSelfFilter filter(model);
  std::vector<double> wall, cpu;
  double masked = 0.0;
  const long warm = 5;
  for (long i = 0; i < frames_n + warm; ++i) {
    // The frames repeat, their stamps go on (the filter's memory sees a continuing stream).
    const Clock::time_point stamp = stampOf(i);
    auto frame = std::make_shared<DepthFrame>(*frames[static_cast<std::size_t>(i % kFrames)]);
    frame->stamp = stamp;
    const Pose tool = toolAt(std::chrono::duration<double>(stampOf(i % kFrames).time_since_epoch()).count());
    filter.recordPose(stamp - std::chrono::milliseconds(5), tool);
    filter.recordPose(stamp + std::chrono::milliseconds(5), tool);
    const DepthFramePtr in = frame;
    const double c0 = threadCpuNowMs();
    const auto w0 = std::chrono::steady_clock::now();
    const SelfFilterResult r = filter.filter(in);
    const HiddenWindow h = filter.checkWindow(tool, 0.2);
    const auto w1 = std::chrono::steady_clock::now();
    const double c1 = threadCpuNowMs();
    if (!r.ok) {
      out.error = r.reason;
      return out;
    }
    out.hidden_window_fraction += h.hidden_fraction;
    if (i < warm) continue;
    wall.push_back(std::chrono::duration<double, std::milli>(w1 - w0).count());
    cpu.push_back(c1 - c0);
    const SelfFilterFrameStats& s = filter.lastStats();
    masked += static_cast<double>(s.robot_pixels + s.shadow_pixels) / static_cast<double>(in->depth_m.size());
  }
  out.frames = frames_n;
  out.median_ms = quantile(wall, 0.5);
  out.p99_ms = quantile(wall, 0.99);
  out.cpu_median_ms = quantile(cpu, 0.5);
  out.masked_fraction = frames_n > 0 ? masked / static_cast<double>(frames_n) : 0.0;
  out.hidden_window_fraction = frames_n + warm > 0 ? out.hidden_window_fraction / static_cast<double>(frames_n + warm) : 0.0;
  return out;
}

}  // namespace bath::cli
