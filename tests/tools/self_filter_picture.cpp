// Draws the picture of docs/self-filter.md: one sim:back frame with the arm over the back, as the
// self-filter labels it. Body pixels in grey by depth (near = bright), the arm's pixels red, its
// padded outline's shadow band blue, pixels given their remembered depth green, pixels filled in
// across the band for the segmentation (DepthFrame::unobserved) purple, no return black.
// With --region, the back preset's region of the filtered frame is outlined in yellow; with
// --tool X,Y,Z the tool stands still there (camera frame, metres) instead of sweeping; --base and
// --elbow move the arm's base and its elbow hint (RobotMount) for trying other mounts.
// With --occlusion it draws nothing and measures instead how much of the fitter's window under a
// tool sweeping at 0.1 m/s is hidden: by the arm itself (the frame's truth) and by the filter with and
// without its padding, and for how long (docs/self-filter.md, "Is the hiding real?").
// usage: bath_self_filter_picture OUT.png [--region] [--tool X,Y,Z] [--base X,Y,Z] [--elbow X,Y,Z]
//        bath_self_filter_picture --occlusion
#include "devices/back_scene.h"
#include "devices/robot_renderer.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_camera.h"
#include "engine/segmentation.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

// The sweep of --occlusion: the tool 0.2 m before the back at 0.1 m/s from right to left across its
// middle, pointing along the optical axis (the skin's normal there), 30 frames a second for 3 s.
int measureOcclusion() {
  using namespace bath;
  std::string error;
  auto model = RobotModel::load(RobotModel::defaultPath(), &error);
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  if (!model || !scene) {
    std::fprintf(stderr, "bath_self_filter_picture: %s\n", error.c_str());
    return 1;
  }
  SimulatedCamera camera(std::move(scene), 30.0, 11);
  constexpr double kSpeed = 0.1, kStandoff = 0.2, kWindow = 0.03;
  auto toolAt = [&](double t_s) {
    Pose p;
    p.position = Eigen::Vector3d(0.15 - kSpeed * t_s, 0.02, 0.80);
    return p;
  };
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::hours(1);
  auto stamp = [&](double t_s) { return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s)); };
  camera.setRobot(model, RobotMount{}, [&](Clock::time_point t, Pose* p) {
    *p = toolAt(std::chrono::duration<double>(t - t0).count());
    return true;
  });
  RobotSelfFilterConfig padded;
  RobotSelfFilterConfig bare = padded;
  bare.padding_a_per_m = 0.0;
  bare.padding_c_m = 0.0;
  RobotSelfFilter with_padding(model, padded), without_padding(model, bare);
  // Per pixel: since when it has been hidden (truth, filter with padding, filter without); NaN = seen.
  std::vector<double> since[3];
  double frac_sum[3] = {0, 0, 0}, oldest_sum[3] = {0, 0, 0}, oldest_max[3] = {0, 0, 0};
  int judged = 0;
  constexpr int kFrames = 90;
  for (int i = 0; i <= kFrames; ++i) {
    const double t = i / 30.0;
    with_padding.recordPose(stamp(t), toolAt(t));
    without_padding.recordPose(stamp(t), toolAt(t));
    const DepthFramePtr f = camera.renderFrame(static_cast<std::uint64_t>(i), stamp(t));
    if (!with_padding.filter(f).ok || !without_padding.filter(f).ok || !f->truth) return 1;
    const Intrinsics& k = f->intrinsics;
    const std::size_t n = f->depth_m.size();
    for (auto& s : since)
      if (s.size() != n) s.assign(n, std::nan(""));
    for (std::size_t p = 0; p < n; ++p) {
      const bool hidden[3] = {f->truth->robot[p] != kTruthBody, with_padding.labels()[p] != kLabelBody,
                              without_padding.labels()[p] != kLabelBody};
      for (int m = 0; m < 3; ++m) {
        if (!hidden[m]) since[m][p] = std::nan("");
        else if (std::isnan(since[m][p])) since[m][p] = t;
      }
    }
    if (t < 0.8 || t > 2.2) continue;  // the tool's whole stack over the back, past its start
    // The window under the tool: the skin point the tool's axis meets, 3 cm round it.
    const Eigen::Vector3d s = toolAt(t).position + Eigen::Vector3d(0.0, 0.0, kStandoff);
    const double uc = k.fx * s.x() / s.z() + k.cx, vc = k.fy * s.y() / s.z() + k.cy;
    const double r = kWindow * k.fx / s.z();
    int total = 0, hidden[3] = {0, 0, 0};
    double oldest[3] = {0, 0, 0};
    for (int v = static_cast<int>(vc - r); v <= static_cast<int>(vc + r) + 1; ++v)
      for (int u = static_cast<int>(uc - r); u <= static_cast<int>(uc + r) + 1; ++u) {
        if ((u - uc) * (u - uc) + (v - vc) * (v - vc) > r * r || u < 0 || v < 0 || u >= k.width || v >= k.height) continue;
        ++total;
        const std::size_t p = static_cast<std::size_t>(v) * k.width + u;
        for (int m = 0; m < 3; ++m)
          if (!std::isnan(since[m][p])) {
            ++hidden[m];
            oldest[m] = std::max(oldest[m], t - since[m][p]);
          }
      }
    ++judged;
    for (int m = 0; m < 3; ++m) {
      frac_sum[m] += static_cast<double>(hidden[m]) / std::max(1, total);
      oldest_sum[m] += oldest[m];
      oldest_max[m] = std::max(oldest_max[m], oldest[m]);
    }
  }
  const char* names[3] = {"the arm itself (truth: arm + illuminator shadow)", "the filter, padded (default)",
                          "the filter, without the padding (a = c = 0)"};
  std::printf("window under a tool sweeping at %.2f m/s, %d frames judged:\n", kSpeed, judged);
  for (int m = 0; m < 3; ++m)
    std::printf("  hidden by %-50s %5.1f %% of the window, oldest pixel hidden %.2f s (mean) %.2f s (max)\n", names[m],
                100.0 * frac_sum[m] / judged, oldest_sum[m] / judged, oldest_max[m]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bath;
  if (argc == 2 && std::string(argv[1]) == "--occlusion") return measureOcclusion();
  bool region = false, still = false;
  Eigen::Vector3d still_at = Eigen::Vector3d::Zero();
  RobotMount mount;
  Eigen::Vector3d base = mount.base_in_camera.translation();
  for (int a = 2; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--region") region = true;
    else if (arg == "--tool" && a + 1 < argc &&
             std::sscanf(argv[++a], "%lf,%lf,%lf", &still_at.x(), &still_at.y(), &still_at.z()) == 3) still = true;
    else if (arg == "--base" && a + 1 < argc && std::sscanf(argv[++a], "%lf,%lf,%lf", &base.x(), &base.y(), &base.z()) == 3)
      mount.base_in_camera.translation() = base;
    else if (arg == "--elbow" && a + 1 < argc &&
             std::sscanf(argv[++a], "%lf,%lf,%lf", &mount.elbow_hint.x(), &mount.elbow_hint.y(), &mount.elbow_hint.z()) == 3)
      ;
    else argc = 0;
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: bath_self_filter_picture OUT.png [--region] [--tool X,Y,Z] [--base X,Y,Z] [--elbow X,Y,Z]\n");
    return 2;
  }
  std::string error;
  auto model = RobotModel::load(RobotModel::defaultPath(), &error);
  auto scene = BackScene::load(BackScene::defaultMeshPath(), &error);
  if (!model || !scene) {
    std::fprintf(stderr, "bath_self_filter_picture: %s\n", error.c_str());
    return 1;
  }
  SimulatedCamera camera(std::move(scene), 30.0, 11);
  // The tool sweeps right to left across the middle of the back, 0.2 m before it.
  auto toolAt = [&](double t_s) {
    Pose p;
    p.position = still ? still_at : Eigen::Vector3d(0.12 - 0.05 * t_s, 0.02, 0.78);
    return p;
  };
  const Clock::time_point t0 = Clock::time_point{} + std::chrono::hours(1);
  auto stamp = [&](double t_s) {
    return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s));
  };
  camera.setRobot(model, mount, [&](Clock::time_point t, Pose* p) {
    *p = toolAt(std::chrono::duration<double>(t - t0).count());
    return true;
  });
  RobotSelfFilterConfig filter_config;
  filter_config.mount = mount;
  RobotSelfFilter filter(model, filter_config);
  SelfFilterResult r;
  for (int i = 0; i <= 30; ++i) {  // one second at 30 Hz: the memory fills under the moving tool
    const double t = i / 30.0;
    filter.recordPose(stamp(t), toolAt(t));
    r = filter.filter(camera.renderFrame(static_cast<std::uint64_t>(i), stamp(t)));
    if (!r.ok) {
      std::fprintf(stderr, "bath_self_filter_picture: %s\n", r.reason.c_str());
      return 1;
    }
  }
  const Intrinsics& k = r.frame->intrinsics;
  cv::Mat image(k.height, k.width, CV_8UC3);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float z = r.frame->depth_m[i];
      cv::Vec3b c(0, 0, 0);
      if (filter.remembered()[i]) c = cv::Vec3b(60, 200, 60);
      else if (r.frame->unobserved[i]) c = cv::Vec3b(200, 60, 200);
      else if (filter.labels()[i] == kLabelRobot) c = cv::Vec3b(40, 40, 220);
      else if (filter.labels()[i] == kLabelShadow) c = cv::Vec3b(220, 120, 40);
      else if (std::isfinite(z)) {
        const auto g = static_cast<unsigned char>(std::clamp(255.0 - (z - 0.7) / 1.2 * 255.0, 30.0, 255.0));
        c = cv::Vec3b(g, g, g);
      }
      image.at<cv::Vec3b>(v, u) = c;
    }
  if (region) {
    Segmenter segmenter(*parseRegionSpec("preset:back", &error));
    const Segmentation& seg = segmenter.run(*r.frame);
    for (int v = 1; v + 1 < k.height; ++v)
      for (int u = 1; u + 1 < k.width; ++u)
        if (seg.inside(u, v) && (!seg.inside(u - 1, v) || !seg.inside(u + 1, v) || !seg.inside(u, v - 1) ||
                                 !seg.inside(u, v + 1)))
          image.at<cv::Vec3b>(v, u) = cv::Vec3b(0, 230, 255);
    std::printf("region: %s (%d pixels)\n", seg.valid() ? "valid" : seg.reason, seg.pixel_count);
  }
  if (!cv::imwrite(argv[1], image)) {
    std::fprintf(stderr, "bath_self_filter_picture: %s cannot be written\n", argv[1]);
    return 1;
  }
  const SelfFilterFrameStats& s = filter.lastStats();
  std::printf("%s: %zu robot, %zu shadow, %zu remembered, %zu filled pixels\n", argv[1], s.robot_pixels,
              s.shadow_pixels, s.remembered_pixels, s.filled_pixels);
  return 0;
}
