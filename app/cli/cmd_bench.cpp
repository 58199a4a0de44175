// `bathassist-cli bench`: times the whole per-frame perception job on Kinect-v2-like frames, single
// threaded, against the fastest stock-PCL ways of doing the same job in the same run, and counts heap
// allocations. The ratio is meant to be able to come out badly: the PCL side uses one CropBox, reused
// buffers and the pipeline's own window definition, and the table says when a target is missed.
#include "cli/bench_self_filter.h"
#include "cli/command.h"
#include "cli/pcl_baseline.h"
#include "devices/cylinder_scene.h"
#include "devices/simulated_camera.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/simd_lanes.h"
#include "engine/synthetic_box_scene.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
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

// The issue's targets for the shipped pipeline (wall clock, one core) and its ratio to the fastest
// stock PCL of the same job.
constexpr double kTargetMedian_ms = 0.25;
constexpr double kTargetP99_ms = 0.35;
constexpr double kTargetRatio = 6.0;

// CPU time of this thread: on a shared machine it leaves out the time the thread waited for a core,
// which wall-clock time (what the targets are judged on) includes.
double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// The one-minute load average: how busy the machine was while the figures were taken.
double loadAverage1() {
  double load[3] = {std::nan(""), 0.0, 0.0};
  if (getloadavg(load, 3) < 1) return std::nan("");
  return load[0];
}

struct Timing {
  std::string name;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double cpu_median_ms = std::nan("");
  double mean_normal_error_deg = std::nan("");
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

// The limb (devices/cylinder_scene.h): a 4.5 cm-radius cylinder 1 m away, swinging and bobbing,
// frames half a second apart; Kinect v2 noise.
std::vector<DepthFramePtr> makeLimbFrames(int count) {
  CylinderSceneOptions options;
  options.moving = true;
  SimulatedCamera camera(std::make_unique<CylinderScene>(options), 30.0, 7, NoiseMode::KinectV2);
  std::vector<DepthFramePtr> frames;
  for (int i = 0; i < count; ++i) frames.push_back(camera.renderFrame(static_cast<std::uint64_t>(15 * i)));
  return frames;
}

// The scene's own normal at the pose's pixel (the renderer's, per pixel).
Eigen::Vector3d pixelTruthNormal(const DepthFrame& frame, const SurfacePose& pose) {
  const long u = std::lround(pose.pixel.x()), v = std::lround(pose.pixel.y());
  if (!frame.truth || u < 0 || v < 0 || u >= frame.width() || v >= frame.height()) return Eigen::Vector3d::Constant(std::nan(""));
  return frame.truth->normals[static_cast<std::size_t>(v) * frame.width() + static_cast<std::size_t>(u)].cast<double>();
}

struct AllocCount {
  std::uint64_t bytes = 0, count = 0;
};

// The whole job of one PathFitter configuration over `frames_n` frames; allocations counted when
// `allocs` is given.
// The normal error is against the box's face, or with `per_pixel_truth` the scene's normal at each
// pose's pixel.
Timing timePipeline(const std::string& name, const PathFitterConfig& config, const CanonicalPath& path,
                    const std::vector<DepthFramePtr>& frames, long frames_n, AllocCount* allocs,
                    bool per_pixel_truth = false) {
  PathFitter fitter(config, path);
  // Warm-up: buffers reach their final size on the first frame.
  for (int i = 0; i < 20; ++i) fitter.update(frames[static_cast<std::size_t>(i) % frames.size()], 0.5);
  std::vector<double> wall, cpu;
  wall.reserve(static_cast<std::size_t>(frames_n));
  cpu.reserve(static_cast<std::size_t>(frames_n));
  double err = 0.0;
  int err_n = 0;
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
    if (allocs) {
      allocs->bytes += g_alloc_bytes.load(std::memory_order_relaxed) - bytes0;
      allocs->count += g_alloc_count.load(std::memory_order_relaxed) - count0;
    }
    wall.push_back(Ms(t1 - t0).count());
    cpu.push_back(c1 - c0);
    if (i < static_cast<long>(frames.size()))
      for (const SurfacePose& p : fitter.preview())
        if (p.valid()) {
          const Eigen::Vector3d truth = per_pixel_truth ? pixelTruthNormal(*frame, p) : trueNormal(*frame);
          if (!truth.allFinite()) continue;
          err += angleDeg(p.normal_cam, truth);
          ++err_n;
        }
  }
  Timing t{name};
  summarise(wall, cpu, &t);
  t.valid = fitter.validPreviewCount() + (fitter.current().valid() ? 1 : 0);
  t.total = config.preview_points + 1;
  t.mean_normal_error_deg = err_n ? err / err_n : std::nan("");
  return t;
}

// `kept`: per frame of `frames`, the points the filter kept (filled on the first pass).
// `preview_row_step` > 1: the preview windows read the rows the pipeline's do (see PclBaseline).
Timing timePcl(PclVariant variant, PclFilter filter, const PathFitterConfig& config, double radius_m,
               const CanonicalPath& path, const std::vector<DepthFramePtr>& frames, long frames_n,
               std::vector<int>* kept, int preview_row_step = 1) {
  const int points = config.preview_points + 1;
  PclBaseline baseline(variant, config.region.box_min, config.region.box_max, radius_m, points, path, filter,
                       preview_row_step);
  for (int i = 0; i < 3; ++i) baseline.run(*frames[static_cast<std::size_t>(i)]);
  kept->assign(frames.size(), -1);
  std::vector<double> wall, cpu;
  Timing t{pclVariantName(variant, filter)};
  if (preview_row_step > 1)
    t.name += ", preview 1 row in " + std::to_string(preview_row_step);
  double err = 0.0;
  int err_n = 0;
  for (long i = 0; i < frames_n; ++i) {
    const DepthFrame& frame = *frames[static_cast<std::size_t>(i) % frames.size()];
    const double c0 = threadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    const int found = baseline.run(frame);
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(threadCpuMs() - c0);
    wall.push_back(Ms(t1 - t0).count());
    t.valid = found;
    if (i < static_cast<long>(frames.size())) (*kept)[static_cast<std::size_t>(i)] = baseline.keptPoints();
    if (i < static_cast<long>(frames.size()))
      for (int k = 0; k < points; ++k) {
        const Eigen::Vector3d n = baseline.normal(k);
        if (!n.allFinite()) continue;
        err += angleDeg(n, trueNormal(frame));
        ++err_n;
      }
  }
  t.total = points;
  t.mean_normal_error_deg = err_n ? err / err_n : std::nan("");
  summarise(wall, cpu, &t);
  return t;
}

// Where the pipeline's time goes, stage by stage, timed one after another on each frame.
std::vector<Timing> timeStages(const PathFitterConfig& config, const CanonicalPath& path,
                               const std::vector<DepthFramePtr>& frames, long frames_n) {
  Segmenter segmenter(config.region, config.segmenter);
  CanonicalMap map;
  SurfacePoseEstimator estimator(config.pose);
  Segmentation fit_region;
  const int n = config.preview_points;
  std::vector<Eigen::Vector2d> canonical(static_cast<std::size_t>(n)), tangent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    canonical[static_cast<std::size_t>(i)] = path.at(s);
    tangent[static_cast<std::size_t>(i)] = path.tangentAt(s);
  }
  std::vector<std::vector<double>> samples(6);
  double sink = 0.0;
  for (long f = 0; f < frames_n + 5; ++f) {
    const DepthFrame& frame = *frames[static_cast<std::size_t>(f) % frames.size()];
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    // The physical floor: one read of the whole depth image. An integer OR of the bits, because a
    // float sum is a serial chain the compiler may not reorder and would time the adder, not memory.
    std::uint32_t bits = 0;
    for (float z : frame.depth_m) bits |= std::bit_cast<std::uint32_t>(z);
    sink += bits & 1u;
    const auto t1 = Clock::now();
    const Segmentation& seg = segmenter.run(frame);
    const auto t2 = Clock::now();
    map.fit(seg, config.rotation, config.shape,
            config.shape == MapShape::Rows ? windowRadiusPx(frame, seg, estimator) : 0.0);
    const auto t3 = Clock::now();
    estimator.maskEdges(frame, seg, &fit_region);
    const auto t4 = Clock::now();
    for (int i = 0; i < n; ++i)
      sink += estimator
                  .estimate(frame, &fit_region, map.toImage(canonical[static_cast<std::size_t>(i)]),
                            map.directionToImage(canonical[static_cast<std::size_t>(i)], tangent[static_cast<std::size_t>(i)]),
                            EdgePixels::AlreadyMasked,
                            config.preview_row_step)
                  .points_used;
    const auto t5 = Clock::now();
    sink += estimator
                .estimate(frame, &fit_region, map.toImage(path.at(0.5)), map.directionToImage(path.at(0.5), path.tangentAt(0.5)),
                          EdgePixels::AlreadyMasked, 1)
                .points_used;
    const auto t6 = Clock::now();
    if (f < 5) continue;  // warm-up
    const auto stamps = {t0, t1, t2, t3, t4, t5, t6};
    auto it = stamps.begin();
    for (std::size_t s = 0; s < samples.size(); ++s, ++it) samples[s].push_back(Ms(*(it + 1) - *it).count());
  }
  const char* names[6] = {"  floor: one read of the 512x424 depth image (no work)",
                          "  stage: segmentation (box filter) + bounding box + moments",
                          "  stage: canonical map",
                          "  stage: edge mask over the bounding box",
                          "  stage: 256 preview poses",
                          "  stage: current pose (every row)"};
  std::vector<Timing> out;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    Timing t{names[s]};
    summarise(samples[s], {}, &t);
    out.push_back(t);
  }
  if (sink == 12345.678) std::printf(" ");  // keeps the floor's read from being optimised away
  return out;
}

CommandSpec benchSpec() {
  return CommandSpec("bench", "time the per-frame perception job against PCL (table + JSON line)")
      .describe(
          "Times segmentation + bounding box + 256-pose preview + current pose per 512x424 frame,\n"
          "single-threaded, against the fastest stock-PCL ways of the same job in the same run;\n"
          "also both sides with a fixed 11x11 pixel window. Prints a table, then one JSON line.")
      .integer("frames", "N", Range::closed(10, 1000000), "frames timed for the pipeline (default 300)")
      .integer("pcl-frames", "N", Range::closed(5, 1000000), "frames timed for each PCL variant (default min(N, 100))")
      .real("radius-m", "R", Range::open(0.005, 0.2), "surface window radius in metres (default 0.03)")
      .unit("m");
}

// A JSON number, or null where there is none (printf's "nan" is not JSON).
std::string jsonNumberOrNull(bool have, double value) {
  if (!have || !std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

int runBench(const ParsedArgs& args) {
  const long frames_n = static_cast<long>(args.integer("frames", 300));
  const long pcl_frames_n = static_cast<long>(args.integer("pcl-frames", std::min<long>(frames_n, 100)));
  const double radius_m = args.real("radius-m", SurfacePoseConfig{}.window_radius_m);

  std::string error;
  auto path = makeLibraryPath("sinusoid", &error);
  if (!path) return fail("bench", error);
  const std::vector<DepthFramePtr> frames = makeFrames(16);
  const double load_before = loadAverage1();

  PathFitterConfig config;
  config.region.kind = RegionKind::Box;  // the paper's Cartesian filter, camera frame
  config.region.box_min = {-0.6, -0.6, 0.5};
  config.region.box_max = {0.6, 0.6, 1.5};
  config.pose.window_radius_m = radius_m;
  config.preview_points = 256;

  AllocCount allocs;
  const Timing pipeline = timePipeline("bathassist pipeline (segmentation + bbox + 256-pose preview + current pose)",
                                       config, *path, frames, frames_n, &allocs);
  PathFitterConfig full_config = config;
  full_config.preview_row_step = 1;
  const Timing full =
      timePipeline("  same job, preview windows using every row", full_config, *path, frames,
                   frames_n, nullptr);
  const std::vector<Timing> stages = timeStages(config, *path, frames, frames_n);

  // Like with like: a fixed 11 x 11 pixel window on both sides, every row.
  PathFitterConfig fixed_config = full_config;
  fixed_config.pose.fixed_window_half_px = 5;
  const Timing fixed = timePipeline("bathassist pipeline, fixed 11x11 px windows, every row", fixed_config, *path,
                                    frames, frames_n, nullptr);

  // The PCL side: every stock way of the same job; the fastest is what the ratio is against. The
  // z-only PassThrough counts only where it keeps exactly the CropBox's points on every frame.
  std::vector<Timing> pcl;
  std::vector<int> crop_kept, kept;
  pcl.push_back(timePcl(PclVariant::BallWindows, PclFilter::CropBox, config, radius_m, *path, frames, pcl_frames_n,
                        &crop_kept));
  for (PclVariant variant : {PclVariant::IntegralImageCovariance, PclVariant::IntegralImageAverage3DGradient})
    pcl.push_back(timePcl(variant, PclFilter::CropBox, config, radius_m, *path, frames, pcl_frames_n, &kept));
  Timing pass_z = timePcl(PclVariant::BallWindows, PclFilter::PassThroughZ, config, radius_m, *path, frames,
                          pcl_frames_n, &kept);
  const bool z_alone_suffices = kept == crop_kept;
  if (!z_alone_suffices) pass_z.name += " (keeps other points: not the same job)";
  // The same pixels as [A]: the preview windows on the pipeline's rows, the current pose on every row.
  Timing crop_rows = timePcl(PclVariant::BallWindows, PclFilter::CropBox, config, radius_m, *path, frames,
                             pcl_frames_n, &kept, config.preview_row_step);
  Timing pass_z_rows = timePcl(PclVariant::BallWindows, PclFilter::PassThroughZ, config, radius_m, *path, frames,
                               pcl_frames_n, &kept, config.preview_row_step);
  if (!z_alone_suffices) pass_z_rows.name += " (keeps other points: not the same job)";
  Timing pcl_fixed = timePcl(PclVariant::FixedWindow11, PclFilter::CropBox, config, radius_m, *path, frames,
                             pcl_frames_n, &kept);
  Timing pcl_fixed_z = timePcl(PclVariant::FixedWindow11, PclFilter::PassThroughZ, config, radius_m, *path, frames,
                               pcl_frames_n, &kept);
  // Fastest by CPU time: on a shared machine the wall clock of a few-millisecond job mostly measures
  // the other processes (the two agree on a quiet one).
  // [B] is the fastest of every stock way of [A]'s job: on [A]'s pixels, on every pixel of each
  // window, or through integral images. best_full: the fastest that reads every row of every window,
  // for the pipeline at full row density.
  const Timing* best_full = &pcl.front();
  for (const Timing& t : pcl)
    if (t.cpu_median_ms < best_full->cpu_median_ms) best_full = &t;
  if (z_alone_suffices && pass_z.cpu_median_ms < best_full->cpu_median_ms) best_full = &pass_z;
  const Timing* best = best_full;
  if (crop_rows.cpu_median_ms < best->cpu_median_ms) best = &crop_rows;
  if (z_alone_suffices && pass_z_rows.cpu_median_ms < best->cpu_median_ms) best = &pass_z_rows;
  const Timing* best_fixed =
      z_alone_suffices && pcl_fixed_z.cpu_median_ms < pcl_fixed.cpu_median_ms ? &pcl_fixed_z : &pcl_fixed;
  const SelfFilterBench self_filter = benchSelfFilter(frames_n);
  // The limb: the cylinder map's whole job against the Rows map's on the same frames, and its fit alone.
  const std::vector<DepthFramePtr> limb_frames = makeLimbFrames(16);
  PathFitterConfig limb_config = config;
  limb_config.region.box_min = {-0.3, -0.25, 0.5};
  limb_config.region.box_max = {0.3, 0.25, 1.3};
  limb_config.shape = MapShape::Cylinder;
  auto helix = makeLibraryPath("helix", &error);
  if (!helix) return fail("bench", error);
  const Timing limb_cylinder = timePipeline("limb, cylinder map (segmentation + cylinder fit + 256 poses + current)",
                                            limb_config, *helix, limb_frames, frames_n, nullptr, true);
  PathFitterConfig limb_rows = limb_config;
  limb_rows.shape = MapShape::Rows;
  const Timing limb_rows_t = timePipeline("  same limb, Rows map (the back's)", limb_rows, *helix, limb_frames,
                                          frames_n, nullptr, true);
  Timing limb_fit{"  stage: cylinder fit alone (PCA + RANSAC circles + Gauss-Newton cone)"};
  {
    Segmenter segmenter(limb_config.region, limb_config.segmenter);
    CylinderMap cylinder(limb_config.cylinder);
    std::vector<double> wall, cpu;
    for (long f = 0; f < frames_n + 5; ++f) {
      const DepthFrame& frame = *limb_frames[static_cast<std::size_t>(f) % limb_frames.size()];
      const Segmentation& seg = segmenter.run(frame);
      const double c0 = threadCpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      cylinder.fit(frame, seg, limb_config.pose.window_radius_m);
      const auto t1 = std::chrono::steady_clock::now();
      if (f < 5) continue;
      wall.push_back(Ms(t1 - t0).count());
      cpu.push_back(threadCpuMs() - c0);
    }
    summarise(wall, cpu, &limb_fit);
  }
  const double load_after = loadAverage1();

#if defined(__x86_64__)
  const bool wide = simd::cpuHasAvx2Fma();
#else
  const bool wide = false;
#endif
  std::printf("frames: 512x424 synthetic Kinect v2 (moving box, 0.5 x 0.6 m face at ~1 m, Kinect v2 noise); "
              "window: ball of radius %.3f m; preview windows sample every %d rows, the current pose every row; "
              "pipeline %ld frames, PCL %ld frames each; one thread; hot loops %s; "
              "load average %.2f before, %.2f after\n\n",
              radius_m, config.preview_row_step, frames_n, pcl_frames_n, wide ? "AVX2/FMA (8 lanes)" : "portable (4 lanes)",
              load_before, load_after);
  std::printf("%-4s %-96s %10s %8s %8s %11s %9s\n", "", "job", "median ms", "p99 ms", "cpu ms", "normal err", "valid");
  auto row = [](const char* tag, const Timing& t) {
    char cpu[32] = "";
    if (std::isfinite(t.cpu_median_ms)) std::snprintf(cpu, sizeof cpu, "%.3f", t.cpu_median_ms);
    if (t.total > 0)
      std::printf("%-4s %-96s %10.3f %8.3f %8s %10.2f° %5d/%d\n", tag, t.name.c_str(), t.median_ms, t.p99_ms, cpu,
                  t.mean_normal_error_deg, t.valid, t.total);
    else
      std::printf("%-4s %-96s %10.3f %8.3f %8s\n", tag, t.name.c_str(), t.median_ms, t.p99_ms, cpu);
  };
  row("[A]", pipeline);
  row("", full);
  for (const Timing& t : stages) row("", t);
  // Each stage beside the floor: how many reads of the frame its time is worth.
  const double floor_ms = stages.front().median_ms;
  std::printf("     stages in reads of the frame (median / floor %.3f ms):", floor_ms);
  const char* short_names[] = {"segmentation", "canonical map", "edge mask", "256 preview poses", "current pose"};
  for (std::size_t s = 1; s < stages.size(); ++s)
    std::printf("%s %s %.1f", s == 1 ? "" : ",", short_names[s - 1], floor_ms > 0.0 ? stages[s].median_ms / floor_ms : 0.0);
  std::printf("\n");
  for (const Timing& t : pcl) row(&t == best ? "[B]" : "", t);
  row(&pass_z == best ? "[B]" : "", pass_z);
  row(&crop_rows == best ? "[B]" : "", crop_rows);
  row(&pass_z_rows == best ? "[B]" : "", pass_z_rows);
  row("[C]", fixed);
  row(best_fixed == &pcl_fixed ? "[D]" : "", pcl_fixed);
  row(best_fixed == &pcl_fixed_z ? "[D]" : "", pcl_fixed_z);
  if (self_filter.error.empty())
    std::printf("%-4s %-96s %10.3f %8.3f %8.3f  (arm in view: %.1f %% of the pixels masked, %.0f %% of the tool's window)\n",
                "[E]", "self-filter: arm mask at the frame's stamp + surface memory + window check", self_filter.median_ms,
                self_filter.p99_ms, self_filter.cpu_median_ms, 100.0 * self_filter.masked_fraction,
                100.0 * self_filter.hidden_window_fraction);
  else
    std::printf("%-4s self-filter not timed: %s\n", "[E]", self_filter.error.c_str());
  row("[F]", limb_cylinder);
  row("", limb_rows_t);
  row("", limb_fit);

  const double ratio = best->median_ms / pipeline.median_ms;
  // On a loaded machine the longer PCL frames are preempted more often than the short pipeline
  // frames, which inflates the wall-clock ratio; the CPU-time ratio is not inflated that way, so the
  // ratio target counts as met only when both reach it.
  const double ratio_cpu = best->cpu_median_ms / pipeline.cpu_median_ms;
  const double full_ratio = best_full->median_ms / full.median_ms;
  const double fixed_ratio = best_fixed->median_ms / fixed.median_ms;
  auto verdict = [](bool ok) { return ok ? "met" : "NOT met"; };
  std::printf("\ntargets (wall clock, one core):\n");
  std::printf("  [A] median %.3f ms <= %.2f ms: %s\n", pipeline.median_ms, kTargetMedian_ms,
              verdict(pipeline.median_ms <= kTargetMedian_ms));
  std::printf("  [A] p99    %.3f ms <= %.2f ms: %s\n", pipeline.p99_ms, kTargetP99_ms,
              verdict(pipeline.p99_ms <= kTargetP99_ms));
  const bool ratio_met = ratio >= kTargetRatio && ratio_cpu >= kTargetRatio;
  std::printf("  ratio [B]/[A] = %.1fx wall clock, %.1fx CPU time, both >= %.0fx: %s  (the fastest stock-PCL\n"
              "    variant of the same job on the same pixels; both sides reading every row of every window:\n"
              "    %.1fx, the fastest such PCL variant over the pipeline's full-density line)\n",
              ratio, ratio_cpu, kTargetRatio, verdict(ratio_met), full_ratio);
  std::printf("  like with like, fixed 11x11 px windows on both sides, every row: [D]/[C] = %.1fx wall clock, "
              "%.1fx CPU time\n",
              fixed_ratio, best_fixed->cpu_median_ms / fixed.cpu_median_ms);
  std::printf("  [B], [D]: the fastest stock-PCL variant (one filter, reused buffers); PassThrough(z) %s\n",
              z_alone_suffices ? "keeps the same points as the CropBox in this scene, so it competes"
                               : "keeps other points than the CropBox here and does not compete");
  if (self_filter.error.empty())
    std::printf("  [E] median %.3f ms <= %.2f ms: %s\n", self_filter.median_ms, kSelfFilterTarget_ms,
                verdict(self_filter.median_ms <= kSelfFilterTarget_ms));
  std::printf("  the CPU-time medians (cpu ms) leave out the time the thread waited for a core; [A] %.3f ms\n",
              pipeline.cpu_median_ms);
  const double bytes_per_frame = static_cast<double>(allocs.bytes) / static_cast<double>(frames_n);
  const double allocs_per_frame = static_cast<double>(allocs.count) / static_cast<double>(frames_n);
  std::printf("\nheap: %.1f bytes and %.3f allocations per frame in the warm pipeline (operator new count)\n\n",
              bytes_per_frame, allocs_per_frame);
  std::printf("{\"pipeline_median_ms\": %.4f, \"pipeline_p99_ms\": %.4f, \"pcl_best_median_ms\": %.4f, \"ratio\": %.2f, "
              "\"ratio_cpu\": %.2f, \"pcl_best_variant\": \"%s\", \"pipeline_cpu_median_ms\": %.4f, "
              "\"full_density_median_ms\": %.4f, \"full_density_pcl_median_ms\": %.4f, \"full_density_ratio\": %.2f, "
              "\"fixed_window_pipeline_median_ms\": %.4f, \"fixed_window_pcl_median_ms\": %.4f, "
              "\"fixed_window_ratio\": %.2f, \"fixed_window_ratio_cpu\": %.2f, \"floor_median_ms\": %.4f, "
              "\"bytes_allocated_per_frame\": %.1f, "
              "\"allocations_per_frame\": %.3f, \"frames\": %ld, \"load_average\": %.2f, \"avx2\": %s, "
              "\"stages_median_ms\": {\"floor_one_read\": %.4f, \"segmentation\": %.4f, \"canonical_map\": %.4f, "
              "\"edge_mask\": %.4f, \"preview_256\": %.4f, \"current_pose\": %.4f}, "
              "\"targets\": {\"pipeline_median_ms\": %.2f, \"pipeline_p99_ms\": %.2f, \"ratio\": %.1f, "
              "\"compared\": \"pipeline_median_ms and pipeline_p99_ms (row A, wall clock) with their targets; ratio "
              "and ratio_cpu (pcl_best, on the pipeline's pixels, over the pipeline, both) with the ratio target; the "
              "full-density and fixed-window pairs are "
              "reported, not judged\"}, "
              "\"targets_met\": %s, \"self_filter_median_ms\": %s, \"self_filter_p99_ms\": %s, "
              "\"limb_cylinder_median_ms\": %.4f, \"limb_rows_median_ms\": %.4f, \"cylinder_fit_median_ms\": %.4f, "
              "\"limb_cylinder_normal_err_deg\": %s, \"limb_rows_normal_err_deg\": %s}\n",
              pipeline.median_ms, pipeline.p99_ms, best->median_ms, ratio, ratio_cpu, best->name.c_str(), pipeline.cpu_median_ms,
              full.median_ms, best_full->median_ms, full_ratio, fixed.median_ms, best_fixed->median_ms, fixed_ratio,
              best_fixed->cpu_median_ms / fixed.cpu_median_ms, stages.front().median_ms,
              bytes_per_frame, allocs_per_frame, frames_n, std::max(load_before, load_after), wide ? "true" : "false",
              stages[0].median_ms, stages[1].median_ms, stages[2].median_ms, stages[3].median_ms, stages[4].median_ms,
              stages[5].median_ms, kTargetMedian_ms, kTargetP99_ms, kTargetRatio,
              pipeline.median_ms <= kTargetMedian_ms && pipeline.p99_ms <= kTargetP99_ms && ratio_met
                  ? "true"
                  : "false",
              jsonNumberOrNull(self_filter.error.empty(), self_filter.median_ms).c_str(),
              jsonNumberOrNull(self_filter.error.empty(), self_filter.p99_ms).c_str(), limb_cylinder.median_ms,
              limb_rows_t.median_ms, limb_fit.median_ms, jsonNumberOrNull(true, limb_cylinder.mean_normal_error_deg).c_str(),
              jsonNumberOrNull(true, limb_rows_t.mean_normal_error_deg).c_str());
  return 0;
}

const Registrar kReg{"bench", &benchSpec, &runBench};

}  // namespace
}  // namespace bath::cli
