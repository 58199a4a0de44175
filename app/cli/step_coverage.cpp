#include "cli/step_coverage.h"

#include "engine/body_part.h"
#include "engine/segmentation.h"

#include <algorithm>
#include <cmath>

namespace bath::cli {

StepCoverage::StepCoverage(std::size_t steps, const Eigen::Isometry3d& camera_to_base)
    : steps_(steps), camera_to_base_(camera_to_base) {}

bool StepCoverage::setRegion(std::size_t step, const DepthFrame& frame, const std::string& region_spec,
                             std::string* error) {
  if (step >= steps_.size() || hasRegion(step)) return true;
  auto spec = parseRegionSpec(region_spec, error);
  if (!spec) return false;
  // The region's visible surface as the scene knows it: a preset that names a part of the body is
  // judged against the pixels the scene labels with that part (the back: the torso), not against
  // what the segmentation found (a region segmented short would flatter the figure).
  const bool labels = frame.truth && frame.truth->body_part.size() == frame.depth_m.size() &&
                      frame.truth->depth_m.size() == frame.depth_m.size();
  const BodyPart part = spec->kind == RegionKind::LimbPreset  ? spec->limb
                        : spec->kind == RegionKind::BackPreset ? BodyPart::Torso
                                                               : BodyPart::None;
  if (labels && part != BodyPart::None) {
    std::vector<Eigen::Vector3f>& points = steps_[step].region;
    const auto label = static_cast<std::uint8_t>(part);
    for (int v = 0; v < frame.height(); v += 2)
      for (int u = 0; u < frame.width(); u += 2) {
        const std::size_t i = static_cast<std::size_t>(v) * frame.width() + u;
        const float z = frame.truth->depth_m[i];
        if (frame.truth->body_part[i] != label || !std::isfinite(z) || z <= 0.0f) continue;
        points.push_back((camera_to_base_ * frame.intrinsics.backProject(u, v, z)).cast<float>());
      }
    if (points.empty()) {
      *error = std::string("the scene shows no ") + bodyPartName(part);
      return false;
    }
    steps_[step].truth_region = true;
    return true;
  }
  SegmenterConfig config;
  config.camera_to_base = camera_to_base_;
  Segmenter segmenter(*spec, config);
  const Segmentation& seg = segmenter.run(frame);
  if (!seg.valid()) {
    *error = std::string("region not found: ") + seg.reason;
    return false;
  }
  const bool truth = frame.truth && frame.truth->depth_m.size() == frame.depth_m.size();
  const std::vector<float>& depth = truth ? frame.truth->depth_m : frame.depth_m;
  std::vector<Eigen::Vector3f>& points = steps_[step].region;
  // Every second pixel each way: about a centimetre apart on a back at a metre, finer than the reach.
  for (int v = seg.bbox.v_min; v <= seg.bbox.v_max; v += 2)
    for (int u = seg.bbox.u_min; u <= seg.bbox.u_max; u += 2) {
      if (!seg.inside(u, v)) continue;
      const float z = depth[static_cast<std::size_t>(v) * frame.width() + u];
      if (!std::isfinite(z) || z <= 0.0f) continue;
      points.push_back((camera_to_base_ * frame.intrinsics.backProject(u, v, z)).cast<float>());
    }
  if (points.empty()) {
    *error = "region has no depth";
    return false;
  }
  return true;
}

void StepCoverage::addTool(std::size_t step, const Pose& tool, double standoff_m) {
  if (step >= steps_.size() || !tool.isFinite()) return;
  const Eigen::Vector3d on_skin = tool.position + standoff_m * tool.rotation().col(2);
  steps_[step].tool.push_back(on_skin.cast<float>());
}

double StepCoverage::coverage(std::size_t step) const {
  if (step >= steps_.size() || steps_[step].region.empty()) return std::nan("");
  const Step& s = steps_[step];
  const float reach2 = static_cast<float>(kReach_m * kReach_m);
  std::size_t covered = 0;
  for (const Eigen::Vector3f& p : s.region)
    if (std::any_of(s.tool.begin(), s.tool.end(), [&](const Eigen::Vector3f& t) { return (t - p).squaredNorm() <= reach2; }))
      ++covered;
  return static_cast<double>(covered) / static_cast<double>(s.region.size());
}

void StepCoverage::addTransfer(const Eigen::Vector3d& position, const DepthFramePtr& frame) {
  if (!frame) return;
  if (frame != clearance_frame_) {
    const bool truth = frame->truth && frame->truth->depth_m.size() == frame->depth_m.size();
    clearance_.build(truth ? frame->truth->depth_m : frame->depth_m, frame->intrinsics, camera_to_base_, 2);
    clearance_frame_ = frame;
    transfer_truth_ = truth;
  }
  const double c = clearance_.distance(position);
  if (std::isfinite(c)) min_clearance_m_ = std::isfinite(min_clearance_m_) ? std::min(min_clearance_m_, c) : c;
}

}  // namespace bath::cli
