// `run`'s figures for a wash of several steps: each step's coverage (the share of its region's
// visible surface within 3 cm of the tool's surface points during the step) and the transfers'
// clearance from the body (against the scene's truth depth where the frame has one).
#pragma once

#include "engine/depth_frame.h"
#include "engine/pose.h"
#include "engine/surface_clearance.h"

#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <vector>

namespace bath::cli {

class StepCoverage {
 public:
  static constexpr double kReach_m = 0.03;

  StepCoverage(std::size_t steps, const Eigen::Isometry3d& camera_to_base);

  // The step's region from `frame`: a preset naming a part of the body (preset:back = the torso,
  // preset:left-upper-arm, ...) on a frame whose truth labels the parts is the part's true visible
  // pixels; otherwise segmented with `region_spec` (the truth depth at its pixels where the frame has
  // it, else the measured depth). Only the first call per step counts; false with *error when the
  // region could not be found (the next frame is tried then).
  bool setRegion(std::size_t step, const DepthFrame& frame, const std::string& region_spec, std::string* error);
  bool hasRegion(std::size_t step) const { return step < steps_.size() && !steps_[step].region.empty(); }
  // True when the step's region is the scene's own labelled part (see setRegion()).
  bool regionFromTruth(std::size_t step) const { return step < steps_.size() && steps_[step].truth_region; }
  // The tool at `tool` (executed pose, `standoff_m` off the skin along its z axis) during `step`.
  void addTool(std::size_t step, const Pose& tool, double standoff_m);
  // Share of the step's region points within kReach_m of a tool surface point; NaN without a region.
  double coverage(std::size_t step) const;
  // The tool at `position` while moving between steps, judged against `frame`'s truth depth (else
  // its measured depth).
  void addTransfer(const Eigen::Vector3d& position, const DepthFramePtr& frame);
  // Least distance seen by addTransfer(); NaN when there was none.
  double minTransferClearance_m() const { return min_clearance_m_; }
  bool transferAgainstTruth() const { return transfer_truth_; }

 private:
  struct Step {
    std::vector<Eigen::Vector3f> region;
    std::vector<Eigen::Vector3f> tool;
    bool truth_region = false;
  };
  std::vector<Step> steps_;
  Eigen::Isometry3d camera_to_base_;
  SurfaceClearance clearance_;
  DepthFramePtr clearance_frame_;
  double min_clearance_m_ = std::numeric_limits<double>::quiet_NaN();
  bool transfer_truth_ = false;
};

}  // namespace bath::cli
