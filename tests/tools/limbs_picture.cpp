// Draws one frame of a camera with the body parts the scene labels (its truth, in colour, where the
// scene has one) and the outlines of the regions the given specs find (white), so a reader sees what
// the limb presets take against what is true. Prints each region's status and reason.
// usage: bath_limbs_picture CAMERA[#FRAME] OUT.png [--crop U0,V0,U1,V1] [--from-front] [REGION...]
//   (e.g. sim:arms out.png preset:left-upper-arm); --crop draws only that rectangle, 4 times larger;
//   --from-front: the camera faces the person (sim:legs), whose left is the image's right.
// With a scene's truth, a limb preset's region is also scored (IoU against the part's true pixels) and
// drawn: found and true green, found only blue, true only red.
#include "devices/camera.h"
#include "devices/simulated_camera.h"
#include "engine/body_part.h"
#include "engine/segmentation.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

// A true pixel of a part counts when the sensor measured the part there: within this of its true
// depth (a pixel mixing the arm's edge with the wall behind is measured nowhere near either).
constexpr float kSeenWithin_m = 0.05f;

int main(int argc, char** argv) {
  using namespace bath;
  if (argc < 3) {
    std::fprintf(stderr, "usage: bath_limbs_picture CAMERA OUT.png [REGION...]\n");
    return 2;
  }
  std::string error;
  std::string camera_spec = argv[1];
  std::uint64_t frame_number = 0;
  if (const auto hash = camera_spec.find('#'); hash != std::string::npos) {
    frame_number = std::stoull(camera_spec.substr(hash + 1));
    camera_spec.resize(hash);
  }
  auto camera = makeCamera(camera_spec, &error);
  if (!camera) {
    std::fprintf(stderr, "bath_limbs_picture: %s\n", error.c_str());
    return 1;
  }
  // The regions, each with its own segmenter: a simulated frame N comes after frames 0..N-1 were
  // rendered and segmented, so its noise and the presets' memory of earlier frames are a run's.
  std::vector<Segmenter> segmenters;
  bool from_front = false;  // --from-front (before the regions): the camera faces the person
  for (int a = 3; a < argc; ++a) {
    if (std::string(argv[a]) == "--crop") {
      ++a;
      continue;
    }
    if (std::string(argv[a]) == "--from-front") {
      from_front = true;
      continue;
    }
    auto spec = parseRegionSpec(argv[a], &error);
    if (!spec) {
      std::fprintf(stderr, "bath_limbs_picture: %s\n", error.c_str());
      return 1;
    }
    SegmenterConfig config;
    config.limbs.seen_from_front = from_front;
    segmenters.emplace_back(*spec, config);
  }
  DepthFramePtr frame;
  if (auto* sim = dynamic_cast<SimulatedCamera*>(camera.get())) {
    for (std::uint64_t f = 0; f < frame_number; ++f) {
      const DepthFramePtr earlier = sim->renderFrame(f);
      for (Segmenter& seg : segmenters) seg.run(*earlier);
    }
    frame = sim->renderFrame(frame_number);
  } else {
    camera->start();
    for (int tries = 0; tries < 500 && !frame; ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      frame = camera->latest();
    }
    camera->stop();
  }
  if (!frame) {
    std::fprintf(stderr, "bath_limbs_picture: no frame from %s\n", argv[1]);
    return 1;
  }
  const Intrinsics& k = frame->intrinsics;
  static const cv::Vec3b kColours[kBodyPartCount] = {
      {0, 0, 0},       {150, 150, 150}, {120, 120, 200}, {60, 60, 230},  {230, 90, 40},
      {60, 200, 230},  {230, 200, 60},  {40, 120, 120}, {120, 120, 40}, {90, 160, 90},
      {160, 90, 160},  {80, 220, 80},   {220, 80, 220}, {50, 90, 50},   {90, 50, 90}};
  cv::Mat image(k.height, k.width, CV_8UC3);
  const std::vector<std::uint8_t>* parts = frame->truth ? &frame->truth->body_part : nullptr;
  if (parts && parts->empty()) parts = nullptr;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float z = frame->depth_m[i];
      cv::Vec3b c(0, 0, 0);
      if (std::isfinite(z)) {
        const auto g = static_cast<unsigned char>(std::clamp(200.0 - (z - 0.7) / 2.0 * 200.0, 20.0, 200.0));
        c = cv::Vec3b(g, g, g);
        if (parts && (*parts)[i] != 0 && (*parts)[i] < kBodyPartCount) {
          const cv::Vec3b p = kColours[(*parts)[i]];
          for (int ch = 0; ch < 3; ++ch) c[ch] = static_cast<unsigned char>((p[ch] + g) / 2);
        }
      }
      image.at<cv::Vec3b>(v, u) = c;
    }
  cv::Rect crop(0, 0, k.width, k.height);
  std::size_t next_segmenter = 0;
  for (int a = 3; a < argc; ++a) {
    if (std::string(argv[a]) == "--from-front") continue;
    if (std::string(argv[a]) == "--crop" && a + 1 < argc) {
      int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
      if (std::sscanf(argv[++a], "%d,%d,%d,%d", &u0, &v0, &u1, &v1) != 4 || u0 < 0 || v0 < 0 || u1 >= k.width ||
          v1 >= k.height || u1 <= u0 || v1 <= v0) {
        std::fprintf(stderr, "bath_limbs_picture: --crop wants U0,V0,U1,V1 inside the image\n");
        return 1;
      }
      crop = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
      continue;
    }
    Segmenter& seg = segmenters[next_segmenter++];
    const RegionSpec* spec = &seg.spec();
    const Segmentation& s = seg.run(*frame);
    const LimbDiagnostics& d = seg.limbFinder().diagnostics();
    std::printf("%s: %s, %d points%s%s", argv[a], s.valid() ? "found" : "refused", s.pixel_count,
                s.valid() ? "" : ": ", s.valid() ? "" : s.reason);
    if (spec->kind == RegionKind::LimbPreset)
      std::printf(" (trunk %d points, %d thin parts, limb %.2f m, bend %.0f deg%s, elbow cut at pixel %.1f, %.1f)",
                  d.torso_pixels, d.candidates, d.length_m, d.bend_deg, d.split_by_bend ? "" : ", split by length",
                  d.elbow.z() > 0.0 ? k.fx * d.elbow.x() / d.elbow.z() + k.cx : -1.0,
                  d.elbow.z() > 0.0 ? k.fy * d.elbow.y() / d.elbow.z() + k.cy : -1.0);
    if (parts && spec->kind == RegionKind::LimbPreset) {
      std::size_t both = 0, either = 0;
      for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
          const bool truth = (*parts)[i] == static_cast<std::uint8_t>(spec->limb) &&
                             std::abs(frame->depth_m[i] - frame->truth->depth_m[i]) < kSeenWithin_m;
          const bool found = s.mask[i] != 0;
          both += truth && found;
          either += truth || found;
          if (truth || found)
            image.at<cv::Vec3b>(v, u) = truth && found ? cv::Vec3b(60, 200, 60) : found ? cv::Vec3b(230, 60, 60) : cv::Vec3b(60, 60, 230);
        }
      std::printf(" IoU %.3f", either ? static_cast<double>(both) / static_cast<double>(either) : 0.0);
    }
    std::printf("\n");
    for (int v = 1; v + 1 < k.height; ++v)
      for (int u = 1; u + 1 < k.width; ++u)
        if (s.inside(u, v) && (!s.inside(u - 1, v) || !s.inside(u + 1, v) || !s.inside(u, v - 1) || !s.inside(u, v + 1)))
          image.at<cv::Vec3b>(v, u) = cv::Vec3b(255, 255, 255);
  }
  if (crop.width != k.width || crop.height != k.height)
    cv::resize(image(crop).clone(), image, cv::Size(), 4.0, 4.0, cv::INTER_NEAREST);
  if (!cv::imwrite(argv[2], image)) {
    std::fprintf(stderr, "bath_limbs_picture: %s cannot be written\n", argv[2]);
    return 1;
  }
  return 0;
}
