// The safe move between two steps of a wash (engine/routine.h WashPlan): retreat along the tool
// axis from the finished step's last pose to the transfer distance, move across at that distance
// from the skin to above the next step's start, and approach it along its normal to the stand-off.
// Every cycle the commanded tool and the target are checked against the live depth: nearer the
// body than the stand-off (the ends of the retreat and the approach allow the fit's own error; the
// retreat no nearer than where the step left the tool, the approach than the next start, if those
// are nearer already; a next start not mapped in a frame holds the approach where it is) and
// the target is refused with a one-line reason, which halts the arm. Across the move, a point of
// the straight line nearer the surface than the transfer distance is lifted towards the camera.
#pragma once

#include "engine/pose.h"
#include "engine/surface_clearance.h"
#include "engine/surface_mapper.h"

#include <Eigen/Core>

#include <string>

namespace bath {

// Zero value = no transfer.
enum class TransferPhase : int { None = 0, Retreat, Traverse, Approach };
const char* transferPhaseName(TransferPhase phase);

struct TransferConfig {
  double speed_m_s = 0.08;            // of the target along the transfer
  double max_turn_rate_rad_s = 0.4;   // the tool turns no faster across the move
  double arrive_tolerance_m = 0.01;   // the commanded tool this close to a leg's end moves on
  // At the stand-off ends of the retreat and the approach the check allows this much less than the
  // stand-off: the fitted surface's own error there (a few millimetres on the simulated back).
  double end_tolerance_m = 0.02;
  int lift_iterations = 3;
  // The target moves and turns no faster than this (a lift, the next step's start seen afresh in
  // each frame): well inside the safety filter's step check.
  double max_target_speed_m_s = 0.16;
  double max_target_turn_rad_s = 0.8;
};

class StepTransfer {
 public:
  explicit StepTransfer(TransferConfig config = {}) : config_(config) {}

  // Starts at `from` (the finished step's last target, `from_standoff_m` off the skin).
  void begin(const Pose& from, double from_standoff_m, double to_standoff_m, double distance_m);
  void cancel() { phase_ = TransferPhase::None; }
  TransferPhase phase() const { return phase_; }
  bool active() const { return phase_ != TransferPhase::None; }
  // True once after the retreat ended: the engine moves to the next step (region, motion) then.
  bool takeRetreatDone() {
    const bool due = retreat_done_;
    retreat_done_ = false;
    return due;
  }
  // True when the tool waits above the retreat point for the next step's region to be seen.
  bool waiting() const { return waiting_; }
  // True once the next step's start was mapped in this transfer (the move across has begun).
  bool nextStartSeen() const { return next_seen_; }

  // This cycle's target. `next_far` and `next_near`: the next step's first point mapped at the
  // transfer distance and at its stand-off (ignored while retreating; not ok = not seen yet, the
  // tool waits). `commanded`: the commanded tool position. Not ok = halt, with the reason.
  MappedPose target(const MappedPose& next_far, const MappedPose& next_near, const SurfaceClearance& live,
                    const Eigen::Vector3d& camera_position, const Eigen::Vector3d& commanded, double dt_s);
  // The arm followed the last target over dt_s: move on along the transfer (and to the next leg
  // once the commanded tool is at this one's end).
  void advance(double dt_s, const Eigen::Vector3d& commanded);
  // The commanded tool's distance from the live surface at the last target(); NaN before.
  double clearance_m() const { return clearance_m_; }
  // The stand-off the check holds the tool to in the current phase.
  double limit_m() const;

 private:
  TransferConfig config_;
  TransferPhase phase_ = TransferPhase::None;
  Pose from_;          // the finished step's last target
  Pose retreat_end_;   // from_ moved back along its tool axis to the transfer distance
  Pose leg_end_;       // where the current leg ends (as of the last target())
  Pose last_target_;   // the last target handed out
  bool clamped_ = false;  // ... held back by the rate limit
  double from_standoff_m_ = 0.2;
  double to_standoff_m_ = 0.2;
  double distance_m_ = 0.3;
  double u_ = 0.0;     // 0..1 along the current leg
  double rate_ = 0.0;  // of u, per second, as of the last target()
  bool retreat_done_ = false;
  bool waiting_ = false;
  bool leg_known_ = false;
  bool next_seen_ = false;
  double clearance_m_ = 0.0;
  double retreat_start_clearance_m_ = 0.0;  // the live depth's distance from `from_` (NaN: not yet seen)
  double approach_end_clearance_m_ = 0.0;   // ... from the next step's start at its stand-off
};

}  // namespace bath
