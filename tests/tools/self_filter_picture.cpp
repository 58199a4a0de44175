// Draws the picture of docs/self-filter.md: one sim:back frame with the arm over the back, as the
// self-filter labels it. Body pixels in grey by depth (near = bright), the arm's pixels red, its
// padded outline's shadow band blue, pixels given their remembered depth green, pixels filled in
// across the band for the segmentation (DepthFrame::unobserved) purple, no return black.
// With --region, the back preset's region of the filtered frame is outlined in yellow; with
// --tool X,Y,Z the tool stands still there (camera frame, metres) instead of sweeping; --base and
// --elbow move the arm's base and its elbow hint (RobotMount) for trying other mounts.
// usage: bath_self_filter_picture OUT.png [--region] [--tool X,Y,Z] [--base X,Y,Z] [--elbow X,Y,Z]
#include "devices/back_scene.h"
#include "devices/robot_self_filter.h"
#include "devices/simulated_camera.h"
#include "engine/segmentation.h"

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>

int main(int argc, char** argv) {
  using namespace bath;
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
