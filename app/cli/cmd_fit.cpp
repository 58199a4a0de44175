// `bathassist-cli fit`: fits a library path onto the region of each camera frame and writes every
// pose as CSV, for researchers and the command-line tests.
#include "cli/command.h"
#include "devices/camera.h"
#include "engine/fitter_mapper.h"
#include "engine/path_fit.h"
#include "engine/path_library.h"
#include "engine/routine.h"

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

void writeNumber(std::ostream& out, double v) {
  if (std::isfinite(v)) out << v;
  else out << "nan";
}

CommandSpec fitSpec() {
  return CommandSpec("fit", "fit a library path onto the region of camera frames, write poses as CSV")
      .describe("Fits a library path onto the region of each camera frame and writes every pose as CSV.\n"
                "With --routine FILE, each step's path onto its region, in order, with a first column\n"
                "`step` (from 1).")
      .text("camera", "SPEC", "depth source (see docs/devices.md)")
      .required()
      .words(cameraWords())
      .text("region", "SPEC",
            "box:XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX  Cartesian filter, camera frame, metres\n"
            "mask:FILE  8-bit image, non-zero = region\n"
            "rect:U0,V0,U1,V1  nearest connected surface in that rectangle\n"
            "preset:back  a torso seen from behind\n"
            "preset:LIMB[@U0,V0,U1,V1]  a limb found by itself (optionally in that box): left-upper-arm,\n"
            "  right-upper-arm, left-forearm, right-forearm, left-lower-leg, right-lower-leg")
      .words({"preset:back", "preset:left-upper-arm", "preset:right-upper-arm", "preset:left-forearm",
              "preset:right-forearm", "preset:left-lower-leg", "preset:right-lower-leg", "rect:", "box:", "mask:"})
      .text("path", "NAME", "a library path")
      .words(pathWords())
      .text("routine", "FILE", "a routine file (a wash of several steps: docs/routine-file.md) instead of\n"
                               "--region and --path: each step's path on its region")
      .files()
      .notTogether("routine", "region")
      .notTogether("routine", "path")
      .text("out", "FILE", "the CSV to write")
      .required()
      .files()
      .integer("frames", "N", Range::closed(1, 100000), "frames to fit (default 1)")
      .integer("points", "K", Range::closed(2, 100000), "poses along the path (default 256)")
      .real("radius-m", "R", Range::closed(0.005, 0.2),
            "surface window radius (default 0.03; larger on sensors with coarse depth steps)")
      .unit("m")
      .real("standoff-m", "D", Range::closed(-2.0, 2.0), "tool distance along the normal (default 0)")
      .unit("m")
      .flag("rotate", "rotate the canonical square to the region's principal axis")
      .choice("map-shape", "S", {"rows", "box", "cylinder"},
              "rows (default, as the engine): each row of the square spans the region's own extent on\n"
              "it, a window inside its edge; box: the paper's map onto the bounding box; cylinder: the\n"
              "square wrapped round a limb's fitted axis (x round it, y along it), as the engine does\n"
              "for arm and leg routines; with --routine each step gets its own (cylinder for a limb step,\n"
              "else rows) unless this is given")
      .footnote(
          "CSV columns: frame,index,u,v,x,y,z,nx,ny,nz,tx,ty,tz,qx,qy,qz,qw,valid (camera frame, metres;\n"
          "n the unit normal towards the camera, t the unit tangent, q the tool frame z = -n, x = t).");
}

int runFit(const ParsedArgs& args) {
  const std::string camera_spec = args.text("camera"), region_text = args.text("region");
  const std::string path_name = args.text("path"), out_path = args.text("out");
  const long frames_n = static_cast<long>(args.integer("frames", 1));
  const long points = static_cast<long>(args.integer("points", 256));
  const double radius_m = args.real("radius-m", SurfacePoseConfig{}.window_radius_m);
  const double standoff_m = args.real("standoff-m", 0.0);

  std::string error;
  const bool routine_mode = args.has("routine");
  if (!routine_mode && (!args.has("region") || !args.has("path")))
    return fail("fit", "give --region SPEC and --path NAME, or --routine FILE");
  // The steps to fit: the routine's, or the one of --region and --path.
  std::vector<Routine> steps;
  if (routine_mode) {
    auto wash = loadWashPlanFile(args.text("routine"), &error);
    if (!wash) return fail("fit", "--routine " + error);
    steps = wash->steps;
  } else {
    auto path = makeLibraryPath(path_name, &error);
    if (!path) return fail("fit", "--path: " + error);
    Routine one;
    one.path = std::move(*path);
    steps.push_back(std::move(one));
  }

  PathFitterConfig config;
  if (routine_mode) {
    // Each step's region, below.
  } else if (region_text.rfind("mask:", 0) == 0) {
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
  config.rotation = args.flag("rotate") ? MapRotation::PrincipalAxis : MapRotation::None;
  const std::string shape = args.text("map-shape", "rows");
  config.shape = shape == "box" ? MapShape::Box : shape == "cylinder" ? MapShape::Cylinder : MapShape::Rows;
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
  out << (routine_mode ? "step," : "") << "frame,index,u,v,x,y,z,nx,ny,nz,tx,ty,tz,qx,qy,qz,qw,valid\n";
  long valid_total = 0;
  for (std::size_t step = 0; step < steps.size(); ++step) {
  if (routine_mode) {
    auto region = parseRegionSpec(steps[step].region_spec, &error);
    if (!region) return fail("fit", "--routine step " + std::to_string(step + 1) + ": " + error);
    config.region = *region;
    // Each step's own map, as the engine picks it (a limb: the cylinder), unless --map-shape says.
    if (!args.has("map-shape")) config.shape = isLimbRoutine(steps[step]) ? MapShape::Cylinder : MapShape::Rows;
  }
  PathFitter fitter(config, steps[step].path);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    fitter.update(frames[f], 0.0);
    if (!fitter.segmentation().valid())
      std::cerr << "bathassist-cli fit: " << (routine_mode ? "step " + std::to_string(step + 1) + ", " : std::string())
                << "frame " << f << ": " << fitter.segmentation().reason << "\n";
    else if (config.shape == MapShape::Cylinder && !fitter.cylinderMap().valid())
      std::cerr << "bathassist-cli fit: " << (routine_mode ? "step " + std::to_string(step + 1) + ", " : std::string())
                << "frame " << f << ": " << fitter.cylinderMap().reason() << "\n";
    const auto& poses = fitter.preview();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const SurfacePose& p = poses[i];
      if (routine_mode) out << step + 1 << ',';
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
  }
  out.close();
  if (!out) return fail("fit", "--out " + out_path + ": write failed");
  std::printf("fit: %s%zu frame(s), %ld poses each, %ld of %ld valid -> %s\n",
              routine_mode ? (std::to_string(steps.size()) + " step(s), ").c_str() : "", frames.size(), points, valid_total,
              static_cast<long>(frames.size() * steps.size()) * points, out_path.c_str());
  return 0;
}

const Registrar kReg{"fit", &fitSpec, &runFit};

}  // namespace
}  // namespace bath::cli
