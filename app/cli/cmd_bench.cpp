// `bathassist-cli bench`: times the whole per-frame perception job on Kinect-v2-like frames, single
// threaded, against the PCL way of doing the same in the same run, and counts heap allocations.
#include "cli/command.h"
#include "cli/pcl_baseline.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/simd_lanes.h"
#include "engine/synthetic_box_scene.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>
#include <string>
#include <vector>

// Counting allocator hook: every operator new of the program goes through here, so the benchmark
// can show that a warm pipeline allocates nothing per frame. Relaxed atomics: a counter, not a lock.
namespace {
std::atomic<std::uint64_t> g_alloc_bytes{0};
std::atomic<std::uint64_t> g_alloc_count{0};

void* countedAlloc(std::size_t size) {
  g_alloc_bytes.fetch_add(size, std::memory_order_relaxed);
  g_alloc_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return countedAlloc(size); }
void* operator new[](std::size_t size) { return countedAlloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_alloc_bytes.fetch_add(size, std::memory_order_relaxed);
  g_alloc_count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace bath::cli {
namespace {

using Ms = std::chrono::duration<double, std::milli>;

// CPU time of this thread: on a shared machine it leaves out the time the thread waited for a core,
// which wall-clock time (what the targets are judged on) includes.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Timing {
  std::string name;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double cpu_median_ms = 0.0;
  double mean_normal_error_deg = 0.0;
  int valid = 0;
  int total = 0;
};

void summarise(std::vector<double> samples_ms, std::vector<double> cpu_ms, Timing* t) {
  std::sort(samples_ms.begin(), samples_ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  t->median_ms = samples_ms[samples_ms.size() / 2];
  t->p99_ms = samples_ms[std::min(samples_ms.size() - 1, static_cast<std::size_t>(std::ceil(0.99 * samples_ms.size())) - 1)];
  t->cpu_median_ms = cpu_ms.empty() ? std::nan("") : cpu_ms[cpu_ms.size() / 2];
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

// The paper's moving box, sized like a back: a 0.5 m x 0.6 m face at about 1 m, turning about y and
// z, in front of a wall; Kinect v2 intrinsics and noise.
std::vector<DepthFramePtr> makeFrames(int count) {
  std::vector<DepthFramePtr> frames;
  std::mt19937 rng(42);
  for (int i = 0; i < count; ++i) {
    SyntheticBoxScene scene;
    scene.half_extents_m = {0.25, 0.30, 0.10};
    const double phase = 2.0 * std::numbers::pi * i / count;
    scene.box_pose = Eigen::Translation3d(0.03 * std::sin(phase), 0.0, 1.1) *
                     Eigen::AngleAxisd(0.25 * std::sin(phase), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(0.15 * std::cos(phase), Eigen::Vector3d::UnitZ());
    auto frame = std::make_shared<DepthFrame>(renderSyntheticBoxScene(scene, rng));
    frame->sequence = static_cast<std::uint64_t>(i);
    frames.push_back(std::move(frame));
  }
  return frames;
}

Eigen::Vector3d trueNormal(const DepthFrame& frame) {
  return frame.truth->object_pose->linear() * Eigen::Vector3d(0.0, 0.0, -1.0);
}

CommandSpec benchSpec() {
  return CommandSpec("bench", "time the per-frame perception job against PCL (table + JSON line)")
      .describe(
          "Times segmentation + bounding box + 256-pose preview + current pose per 512x424 frame,\n"
          "single-threaded, against PCL in the same run; prints a table, then one JSON line.")
      .integer("frames", "N", Range::closed(10, 1000000), "frames timed for the pipeline (default 300)")
      .integer("pcl-frames", "N", Range::closed(5, 1000000), "frames timed for each PCL variant (default min(N, 100))")
      .real("radius-m", "R", Range::open(0.005, 0.2), "surface window radius in metres (default 0.03)")
      .unit("m");
}

int runBench(const ParsedArgs& args) {
  const long frames_n = static_cast<long>(args.integer("frames", 300));
  const long pcl_frames_n = static_cast<long>(args.integer("pcl-frames", std::min<long>(frames_n, 100)));
  const double radius_m = args.real("radius-m", SurfacePoseConfig{}.window_radius_m);

  std::string error;
  auto path = makeLibraryPath("sinusoid", &error);
  if (!path) return fail("bench", error);
  const std::vector<DepthFramePtr> frames = makeFrames(16);

  PathFitterConfig config;
  config.region.kind = RegionKind::Box;  // the paper's Cartesian filter, camera frame
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  config.pose.window_radius_m = radius_m;
  config.preview_points = 256;
  PathFitter fitter(config, *path);

  // Warm-up: buffers reach their final size on the first frame.
  for (int i = 0; i < 20; ++i) fitter.update(frames[static_cast<std::size_t>(i) % frames.size()], 0.5);

  std::vector<double> samples, cpu_samples;
  samples.reserve(static_cast<std::size_t>(frames_n));
  cpu_samples.reserve(static_cast<std::size_t>(frames_n));
  double error_sum = 0.0;
  int error_count = 0;
  std::uint64_t alloc_bytes = 0, alloc_count = 0;
  for (long i = 0; i < frames_n; ++i) {
    const DepthFramePtr& frame = frames[static_cast<std::size_t>(i) % frames.size()];
    const double s = static_cast<double>(i % 1000) / 1000.0;
    const std::uint64_t bytes0 = g_alloc_bytes.load(std::memory_order_relaxed);
    const std::uint64_t count0 = g_alloc_count.load(std::memory_order_relaxed);
    const double c0 = threadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    fitter.update(frame, s);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = threadCpuMs();
    alloc_bytes += g_alloc_bytes.load(std::memory_order_relaxed) - bytes0;
    alloc_count += g_alloc_count.load(std::memory_order_relaxed) - count0;
    samples.push_back(Ms(t1 - t0).count());
    cpu_samples.push_back(c1 - c0);
    if (i < static_cast<long>(frames.size())) {
      const Eigen::Vector3d n_true = trueNormal(*frame);
      for (const SurfacePose& p : fitter.preview())
        if (p.valid()) {
          error_sum += angleDeg(p.normal_cam, n_true);
          ++error_count;
        }
    }
  }
  Timing pipeline{"bathassist pipeline (segmentation + bbox + 256-pose preview + current pose)"};
  summarise(samples, cpu_samples, &pipeline);
  pipeline.valid = fitter.validPreviewCount() + (fitter.current().valid() ? 1 : 0);
  pipeline.total = 257;
  pipeline.mean_normal_error_deg = error_count ? error_sum / error_count : std::nan("");

  // The same job with the preview windows at full row density, as PCL computes them.
  Timing full{"  same job, preview windows using every row (like the PCL variants)"};
  {
    PathFitterConfig full_config = config;
    full_config.preview_row_step = 1;
    PathFitter full_fitter(full_config, *path);
    for (int i = 0; i < 5; ++i) full_fitter.update(frames[static_cast<std::size_t>(i)], 0.5);
    std::vector<double> wall, cpu;
    double err = 0.0;
    int err_n = 0;
    for (long i = 0; i < frames_n; ++i) {
      const DepthFramePtr& frame = frames[static_cast<std::size_t>(i) % frames.size()];
      const double c0 = threadCpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      full_fitter.update(frame, 0.5);
      const auto t1 = std::chrono::steady_clock::now();
      cpu.push_back(threadCpuMs() - c0);
      wall.push_back(Ms(t1 - t0).count());
      if (i < static_cast<long>(frames.size()))
        for (const SurfacePose& p : full_fitter.preview())
          if (p.valid()) {
            err += angleDeg(p.normal_cam, trueNormal(*frame));
            ++err_n;
          }
    }
    summarise(wall, cpu, &full);
    full.valid = full_fitter.validPreviewCount() + (full_fitter.current().valid() ? 1 : 0);
    full.total = 257;
    full.mean_normal_error_deg = err_n ? err / err_n : std::nan("");
  }

  // The stages on their own, for the table.
  Segmenter segmenter(config.region, config.segmenter);
  CanonicalMap map;
  std::vector<double> seg_samples, pose_samples;
  SurfacePoseEstimator estimator(config.pose);
  Segmentation fit_region;
  for (long i = 0; i < frames_n; ++i) {
    const DepthFrame& frame = *frames[static_cast<std::size_t>(i) % frames.size()];
    const auto t0 = std::chrono::steady_clock::now();
    const Segmentation& seg = segmenter.run(frame);
    map.fit(seg, MapRotation::None);
    estimator.maskEdges(frame, seg, &fit_region);
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < 257; ++k) {
      const double s = k / 256.0;
      estimator.estimate(frame, &fit_region, map.toImage(path->at(s)), map.directionToImage(path->tangentAt(s)),
                         EdgePixels::AlreadyMasked, k < 256 ? config.preview_row_step : 1);
    }
    const auto t2 = std::chrono::steady_clock::now();
    seg_samples.push_back(Ms(t1 - t0).count());
    pose_samples.push_back(Ms(t2 - t1).count());
  }
  Timing seg_t{"  stage: segmentation + bbox + canonical map + edge mask"};
  summarise(seg_samples, {}, &seg_t);
  Timing pose_t{"  stage: 257 surface poses (256 preview + current)"};
  summarise(pose_samples, {}, &pose_t);

  std::vector<Timing> pcl;
  for (PclVariant variant : {PclVariant::CovarianceWindows, PclVariant::IntegralImageCovariance,
                             PclVariant::IntegralImageAverage3DGradient}) {
    PclBaseline baseline(variant, config.region.box_min, config.region.box_max, radius_m, 257, *path);
    for (int i = 0; i < 3; ++i) baseline.run(*frames[static_cast<std::size_t>(i)]);
    std::vector<double> pcl_samples, pcl_cpu;
    Timing t{pclVariantName(variant)};
    double err = 0.0;
    int err_n = 0;
    for (long i = 0; i < pcl_frames_n; ++i) {
      const DepthFrame& frame = *frames[static_cast<std::size_t>(i) % frames.size()];
      const double c0 = threadCpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      const int found = baseline.run(frame);
      const auto t1 = std::chrono::steady_clock::now();
      pcl_cpu.push_back(threadCpuMs() - c0);
      pcl_samples.push_back(Ms(t1 - t0).count());
      t.valid = found;
      if (i < static_cast<long>(frames.size())) {
        const Eigen::Vector3d n_true = trueNormal(frame);
        for (int k = 0; k < 257; ++k) {
          const Eigen::Vector3d n = baseline.normal(k);
          if (!n.allFinite()) continue;
          err += angleDeg(n, n_true);
          ++err_n;
        }
      }
    }
    t.total = 257;
    t.mean_normal_error_deg = err_n ? err / err_n : std::nan("");
    summarise(pcl_samples, pcl_cpu, &t);
    pcl.push_back(t);
  }
  const Timing* best = &pcl.front();
  for (const Timing& t : pcl)
    if (t.median_ms < best->median_ms) best = &t;

#if defined(__x86_64__)
  const bool wide = simd::cpuHasAvx2Fma();
#else
  const bool wide = false;
#endif
  std::printf("frames: 512x424 synthetic Kinect v2 (moving box, 0.5 x 0.6 m face at ~1 m, Kinect v2 noise); "
              "window radius %.3f m; preview windows sample every %d rows, the current pose every row; "
              "pipeline %ld frames, PCL %ld frames each; one thread; hot loops %s\n\n",
              radius_m, config.preview_row_step, frames_n, pcl_frames_n,
              wide ? "AVX2/FMA (8 lanes)" : "portable (4 lanes)");
  std::printf("%-72s %10s %8s %10s %11s %9s\n", "job", "median ms", "p99 ms", "cpu ms", "normal err", "valid");
  auto row = [](const Timing& t) {
    char cpu[32] = "";
    if (std::isfinite(t.cpu_median_ms)) std::snprintf(cpu, sizeof cpu, "%.3f", t.cpu_median_ms);
    if (t.total > 0)
      std::printf("%-72s %10.3f %8.3f %10s %10.2f° %5d/%d\n", t.name.c_str(), t.median_ms, t.p99_ms, cpu,
                  t.mean_normal_error_deg, t.valid, t.total);
    else
      std::printf("%-72s %10.3f %8.3f %10s\n", t.name.c_str(), t.median_ms, t.p99_ms, cpu);
  };
  row(pipeline);
  row(full);
  row(seg_t);
  row(pose_t);
  for (const Timing& t : pcl) row(t);
  const double bytes_per_frame = static_cast<double>(alloc_bytes) / static_cast<double>(frames_n);
  const double allocs_per_frame = static_cast<double>(alloc_count) / static_cast<double>(frames_n);
  const double ratio = best->median_ms / pipeline.median_ms;
  const bool met = pipeline.median_ms <= 0.5;
  std::printf("\ntarget: the first row's wall-clock median (%.3f ms) against 0.5 ms: %s; its CPU-time median %.3f ms "
              "leaves out the time the thread waited for a core\n",
              pipeline.median_ms, met ? "met" : "NOT met", pipeline.cpu_median_ms);
  std::printf("\nheap: %.1f bytes and %.3f allocations per frame in the warm pipeline (operator new count)\n",
              bytes_per_frame, allocs_per_frame);
  std::printf("speed-up over the best PCL variant: %.1fx (%.1fx with full-density preview windows)\n\n", ratio,
              best->median_ms / full.median_ms);
  std::printf("{\"pipeline_median_ms\": %.4f, \"pipeline_p99_ms\": %.4f, \"pcl_best_median_ms\": %.4f, \"ratio\": %.2f, "
              "\"pipeline_cpu_median_ms\": %.4f, \"full_density_median_ms\": %.4f, \"bytes_allocated_per_frame\": %.1f, "
              "\"allocations_per_frame\": %.3f, \"frames\": %ld, \"avx2\": %s}\n",
              pipeline.median_ms, pipeline.p99_ms, best->median_ms, ratio, pipeline.cpu_median_ms, full.median_ms,
              bytes_per_frame, allocs_per_frame, frames_n, wide ? "true" : "false");
  return 0;
}

const Registrar kReg{"bench", &benchSpec, &runBench};

}  // namespace
}  // namespace bath::cli
