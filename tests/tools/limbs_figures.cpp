// The limb presets' figures over a run of simulated frames, for docs/researcher-guide.md: per preset
// the IoU with the scene's true part (mean, worst, 5th percentile, median), the largest and the 95th
// percentile frame-to-frame change of the point count, and the cost per frame; with --detail, per
// frame where the pixels are lost (found pixels by their true part; missed pixels by what took them:
// the trunk, the neighbouring preset, nothing).
// usage: bath_limbs_figures CAMERA FRAMES [--detail] [--from-front] [PRESET...]   (default: the four
// arm presets; --from-front: the camera faces the person, as sim:legs)
// A true pixel of a part counts where the sensor measured the part (within 5 cm of its true depth),
// as in tests/unit/segmentation_limbs_test.cpp.
#include "devices/camera.h"
#include "devices/simulated_camera.h"
#include "engine/body_part.h"
#include "engine/segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr float kSeenWithin_m = 0.05f;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bath;
  if (argc < 3) {
    std::fprintf(stderr, "usage: bath_limbs_figures CAMERA FRAMES [--detail] [--from-front] [PRESET...]\n");
    return 2;
  }
  std::string error;
  auto camera = makeCamera(argv[1], &error);
  auto* sim = dynamic_cast<SimulatedCamera*>(camera.get());
  if (!sim) {
    std::fprintf(stderr, "bath_limbs_figures: %s\n", camera ? "not a simulated camera" : error.c_str());
    return 1;
  }
  const int frames = std::max(1, std::atoi(argv[2]));
  bool detail = false, from_front = false;
  std::vector<BodyPart> parts;
  for (int a = 3; a < argc; ++a) {
    if (std::strcmp(argv[a], "--detail") == 0) {
      detail = true;
      continue;
    }
    if (std::strcmp(argv[a], "--from-front") == 0) {
      from_front = true;
      continue;
    }
    const auto part = bodyPartFromName(argv[a]);
    if (!part) {
      std::fprintf(stderr, "bath_limbs_figures: %s: not a body part\n", argv[a]);
      return 1;
    }
    parts.push_back(*part);
  }
  if (parts.empty())
    parts = {BodyPart::LeftUpperArm, BodyPart::RightUpperArm, BodyPart::LeftForearm, BodyPart::RightForearm};
  std::vector<Segmenter> segs;
  for (BodyPart p : parts) {
    RegionSpec spec;
    spec.kind = RegionKind::LimbPreset;
    spec.limb = p;
    SegmenterConfig config;
    config.limbs.seen_from_front = from_front;
    segs.emplace_back(spec, config);
  }
  const std::size_t np = parts.size();
  std::vector<std::vector<double>> iou(np), change(np);
  std::vector<int> previous(np, 0), refused(np, 0);
  std::vector<double> ms(np, 0.0);
  for (int f = 0; f < frames; ++f) {
    const DepthFramePtr frame = sim->renderFrame(static_cast<std::uint64_t>(f));
    if (!frame->truth || frame->truth->body_part.empty()) {
      std::fprintf(stderr, "bath_limbs_figures: %s labels no body parts\n", argv[1]);
      return 1;
    }
    const auto& labels = frame->truth->body_part;
    const std::size_t n = labels.size();
    std::vector<std::vector<std::uint8_t>> masks(np);
    for (std::size_t p = 0; p < np; ++p) {
      const auto t0 = std::chrono::steady_clock::now();
      const Segmentation& s = segs[p].run(*frame);
      ms[p] += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      masks[p] = s.mask;
      if (!s.valid()) {
        ++refused[p];
        if (detail) std::printf("frame %3d %-16s refused: %s\n", f, bodyPartName(parts[p]), s.reason);
      }
      if (previous[p] > 0) change[p].push_back(std::abs(s.pixel_count - previous[p]) / double(previous[p]));
      previous[p] = s.pixel_count;
    }
    for (std::size_t p = 0; p < np; ++p) {
      const auto want = static_cast<std::uint8_t>(parts[p]);
      std::size_t both = 0, either = 0, fp_flying = 0, fp_torso = 0, fp_other_part = 0, fp_none = 0;
      std::size_t fn_trunk = 0, fn_other_preset = 0, fn_nothing = 0, unmeasured = 0;
      const auto& torso = segs[p].limbFinder().torso();
      for (std::size_t i = 0; i < n; ++i) {
        const bool seen = std::abs(frame->depth_m[i] - frame->truth->depth_m[i]) < kSeenWithin_m;
        const bool truth = labels[i] == want && seen;
        const bool found = masks[p][i] != 0;
        unmeasured += labels[i] == want && !seen;
        both += truth && found;
        either += truth || found;
        if (found && !truth) {
          if (labels[i] == want) ++fp_flying;
          else if (labels[i] == static_cast<std::uint8_t>(BodyPart::Torso)) ++fp_torso;
          else if (labels[i] != 0) ++fp_other_part;
          else ++fp_none;
        }
        if (truth && !found) {
          bool other = false;
          for (std::size_t q = 0; q < np; ++q) other = other || (q != p && masks[q][i]);
          if (other) ++fn_other_preset;
          else if (torso.size() == n && torso[i]) ++fn_trunk;
          else ++fn_nothing;
        }
      }
      // The truth's elbow: the mean 3-D point of the upper arm's pixels next to the forearm's (and
      // the other way round), against the cut's plane: signed distance along its normal.
      if (detail) {
        const BodyPart upper = parts[p] == BodyPart::LeftForearm || parts[p] == BodyPart::LeftUpperArm
                                   ? BodyPart::LeftUpperArm
                                   : BodyPart::RightUpperArm;
        const auto a = static_cast<std::uint8_t>(upper), b = static_cast<std::uint8_t>(upper == BodyPart::LeftUpperArm ? BodyPart::LeftForearm : BodyPart::RightForearm);
        const int w = frame->width();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int count = 0;
        for (std::size_t i = static_cast<std::size_t>(w); i + static_cast<std::size_t>(w) < n; ++i) {
          if (labels[i] != a && labels[i] != b) continue;
          const std::uint8_t other = labels[i] == a ? b : a;
          if (labels[i - 1] != other && labels[i + 1] != other && labels[i - static_cast<std::size_t>(w)] != other &&
              labels[i + static_cast<std::size_t>(w)] != other)
            continue;
          const int v = static_cast<int>(i) / w, u = static_cast<int>(i) - v * w;
          sum += frame->intrinsics.backProject(u, v, frame->truth->depth_m[i]);
          ++count;
        }
        const LimbDiagnostics& d = segs[p].limbFinder().diagnostics();
        if (count > 0 && d.elbow_normal.norm() > 0.5)
          std::printf("frame %3d %-16s elbow cut %.1f mm %s the truth's\n", f, bodyPartName(parts[p]),
                      1000.0 * std::abs((sum / count - d.elbow).dot(d.elbow_normal)),
                      (sum / count - d.elbow).dot(d.elbow_normal) > 0.0 ? "short of" : "beyond");
      }
      const double v = either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
      iou[p].push_back(v);
      if (detail)
        std::printf(
            "frame %3d %-16s IoU %.3f  true %zu found %zu | found, not true: same part off depth %zu, torso %zu, other "
            "part %zu, not body %zu | missed: in trunk %zu, in another preset %zu, nowhere %zu | unmeasured %zu | limb "
            "%d px, bend %.0f deg%s, cut at %.0f of %.0f px\n",
            f, bodyPartName(parts[p]), v, both + (either - both) - (fp_flying + fp_torso + fp_other_part + fp_none),
            both + fp_flying + fp_torso + fp_other_part + fp_none, fp_flying, fp_torso, fp_other_part, fp_none, fn_trunk,
            fn_other_preset, fn_nothing, unmeasured, segs[p].limbFinder().diagnostics().chosen_pixels,
            segs[p].limbFinder().diagnostics().bend_deg, segs[p].limbFinder().diagnostics().split_by_bend ? "" : " (by length)",
            segs[p].limbFinder().diagnostics().split_px, segs[p].limbFinder().diagnostics().end_px);
    }
  }
  for (std::size_t p = 0; p < np; ++p) {
    double sum = 0.0;
    for (double v : iou[p]) sum += v;
    std::printf(
        "%-16s IoU mean %.3f, worst %.3f, 5th percentile %.3f, median %.3f; frame-to-frame change of the point "
        "count: largest %.1f %%, 95th percentile %.1f %%; refused %d of %d; %.2f ms per frame\n",
        bodyPartName(parts[p]), sum / frames, percentile(iou[p], 0.0), percentile(iou[p], 0.05),
        percentile(iou[p], 0.5), 100.0 * percentile(change[p], 1.0), 100.0 * percentile(change[p], 0.95), refused[p],
        frames, ms[p] / frames);
  }
  return 0;
}
