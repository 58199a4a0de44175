// `bathassist-cli fit`: fits a library path onto the region of each camera frame and writes every
// pose as CSV, for researchers and the command-line tests.
#include "cli/command.h"
#include "devices/camera.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

namespace bath::cli {
namespace {

constexpr const char* kUsage =
    "usage: bathassist-cli fit --camera SPEC --region SPEC --path NAME [--frames N] [--points K]\n"
    "                          [--radius-m R] [--standoff-m D] [--rotate] --out FILE\n"
    "  --region box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX   Cartesian filter, camera frame, metres\n"
    "           mask:FILE                            8-bit image, non-zero = region\n"
    "           rect:U0,V0,U1,V1                     nearest connected surface in that rectangle\n"
    "           preset:back                          a torso seen from behind\n"
    "  --frames N      frames to fit (default 1)     --points K   poses along the path (default 256)\n"
    "  --radius-m R    surface window radius (default 0.03; larger on sensors with coarse depth steps)\n"
    "  --standoff-m D  tool distance along the normal (default 0)\n"
    "  --rotate        rotate the canonical square to the region's principal axis\n"
    "CSV columns: frame,index,u,v,x,y,z,nx,ny,nz,tx,ty,tz,qx,qy,qz,qw,valid (camera frame, metres;\n"
    "n the unit normal towards the camera, t the unit tangent, q the tool frame z = -n, x = t).\n";

// Collects up to `count` distinct frames from a live/simulated/recorded camera.
std::vector<DepthFramePtr> grabFrames(Camera& camera, long count, std::string* error) {
  std::vector<DepthFramePtr> frames;
  camera.start();
  std::uint64_t last_sequence = 0;
  bool have_last = false;
  auto last_new = std::chrono::steady_clock::now();
  while (static_cast<long>(frames.size()) < count) {
    DepthFramePtr frame = camera.latest();
    if (frame && (!have_last || frame->sequence != last_sequence)) {
      frames.push_back(frame);
      last_sequence = frame->sequence;
      have_last = true;
      last_new = std::chrono::steady_clock::now();
      continue;
    }
    const SourceStatus status = camera.status();
    if (status.state == SourceState::Error) {
      *error = "camera: " + status.message;
      break;
    }
    if (status.state == SourceState::Ended) break;
    if (std::chrono::steady_clock::now() - last_new > std::chrono::seconds(10)) {
      *error = "camera: no new frame for 10 s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  camera.stop();
  return frames;
}

void writeNumber(std::ostream& out, double v) {
  if (std::isfinite(v)) out << v;
  else out << "nan";
}

int runFit(const Args& args) {
  if (hasFlag(args, "help")) {
    std::cout << kUsage;
    return 0;
  }
  std::string camera_spec, region_text, path_name, out_path, text;
  if (!optionValue(args, "camera", &camera_spec)) return fail("fit", "--camera SPEC is required (see --help)");
  if (!optionValue(args, "region", &region_text)) return fail("fit", "--region SPEC is required (see --help)");
  if (!optionValue(args, "path", &path_name)) return fail("fit", "--path NAME is required (see --help)");
  if (!optionValue(args, "out", &out_path)) return fail("fit", "--out FILE is required (see --help)");
  long frames_n = 1, points = 256;
  double radius_m = SurfacePoseConfig{}.window_radius_m, standoff_m = 0.0;
  if (optionValue(args, "frames", &text) && !parseInt(text, "--frames", &frames_n)) return 2;
  if (optionValue(args, "points", &text) && !parseInt(text, "--points", &points)) return 2;
  if (optionValue(args, "radius-m", &text) && !parseDouble(text, "--radius-m", &radius_m)) return 2;
  if (optionValue(args, "standoff-m", &text) && !parseDouble(text, "--standoff-m", &standoff_m)) return 2;
  if (frames_n < 1 || frames_n > 100000) return fail("fit", "--frames must be between 1 and 100000");
  if (points < 2 || points > 100000) return fail("fit", "--points must be between 2 and 100000");
  if (!(radius_m >= 0.005 && radius_m <= 0.2)) return fail("fit", "--radius-m must be between 0.005 and 0.2");
  if (!(std::abs(standoff_m) <= 2.0)) return fail("fit", "--standoff-m must be within 2 m");

  std::string error;
  auto path = makeLibraryPath(path_name, &error);
  if (!path) return fail("fit", "--path: " + error);

  PathFitterConfig config;
  if (region_text.rfind("mask:", 0) == 0) {
    const std::string file = region_text.substr(5);
    // Checked first: OpenCV would print its own warning for a missing file.
    if (!std::filesystem::is_regular_file(file)) return fail("fit", "--region mask:" + file + ": no such file");
    const cv::Mat mask = cv::imread(file, cv::IMREAD_GRAYSCALE);
    if (mask.empty()) return fail("fit", "--region mask:" + file + ": cannot read the image");
    config.region.kind = RegionKind::Mask;
    config.region.mask_width = mask.cols;
    config.region.mask_height = mask.rows;
    config.region.mask.assign(mask.datastart, mask.dataend);
  } else {
    auto region = parseRegionSpec(region_text, &error);
    if (!region) return fail("fit", "--region: " + error);
    config.region = *region;
  }
  config.rotation = hasFlag(args, "rotate") ? MapRotation::PrincipalAxis : MapRotation::None;
  config.pose.window_radius_m = radius_m;
  config.pose.standoff_m = standoff_m;
  // Large windows close to the camera may need more than the default pixel radius.
  config.pose.max_window_px = 120;
  config.preview_points = static_cast<int>(points);

  std::string camera_error;
  auto camera = makeCamera(camera_spec, &camera_error);
  if (!camera) return fail("fit", "--camera: " + camera_error);
  const std::vector<DepthFramePtr> frames = grabFrames(*camera, frames_n, &error);
  if (frames.empty()) return fail("fit", error.empty() ? "no frame from the camera" : error);
  if (!error.empty()) std::cerr << "bathassist-cli fit: " << error << " (continuing with " << frames.size() << " frames)\n";

  std::ofstream out(out_path);
  if (!out) return fail("fit", "--out " + out_path + ": cannot open for writing");
  out.precision(9);
  out << "frame,index,u,v,x,y,z,nx,ny,nz,tx,ty,tz,qx,qy,qz,qw,valid\n";
  PathFitter fitter(config, *path);
  long valid_total = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    fitter.update(frames[f], 0.0);
    if (!fitter.segmentation().valid())
      std::cerr << "bathassist-cli fit: frame " << f << ": " << fitter.segmentation().reason << "\n";
    const auto& poses = fitter.preview();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const SurfacePose& p = poses[i];
      out << f << ',' << i << ',';
      writeNumber(out, p.pixel.x());
      out << ',';
      writeNumber(out, p.pixel.y());
      const double nan = std::nan("");
      const Eigen::Vector3d x = p.valid() ? p.tool_cam.position : Eigen::Vector3d::Constant(nan);
      const Eigen::Vector3d n = p.valid() ? p.normal_cam : Eigen::Vector3d::Constant(nan);
      const Eigen::Vector3d t = p.valid() ? p.tangent_cam : Eigen::Vector3d::Constant(nan);
      const Eigen::Vector4d q = p.valid() ? p.tool_cam.orientation.coeffs() : Eigen::Vector4d::Constant(nan);  // x y z w
      for (const Eigen::Vector3d* vec : {&x, &n, &t})
        for (int k = 0; k < 3; ++k) {
          out << ',';
          writeNumber(out, (*vec)[k]);
        }
      for (int k = 0; k < 4; ++k) {
        out << ',';
        writeNumber(out, q[k]);
      }
      out << ',' << (p.valid() ? 1 : 0) << '\n';
    }
    valid_total += fitter.validPreviewCount();
  }
  out.close();
  if (!out) return fail("fit", "--out " + out_path + ": write failed");
  std::printf("fit: %zu frame(s), %ld poses each, %ld of %ld valid -> %s\n", frames.size(), points, valid_total,
              static_cast<long>(frames.size()) * points, out_path.c_str());
  return 0;
}

const Registrar kReg{"fit", "fit a library path onto the region of camera frames, write poses as CSV", &runFit};

}  // namespace
}  // namespace bath::cli
