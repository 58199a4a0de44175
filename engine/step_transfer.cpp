#include "engine/step_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bath {
namespace {

Pose lerp(const Pose& a, const Pose& b, double u) {
  Pose p;
  p.position = a.position + u * (b.position - a.position);
  p.orientation = a.orientation.slerp(u, b.orientation).normalized();
  return p;
}

MappedPose refuse(const std::string& reason) {
  MappedPose m;
  m.status = MapStatus::Invalid;
  m.reason = reason;
  return m;
}

}  // namespace

const char* transferPhaseName(TransferPhase phase) {
  switch (phase) {
    case TransferPhase::None: return "none";
    case TransferPhase::Retreat: return "retreat";
    case TransferPhase::Traverse: return "traverse";
    case TransferPhase::Approach: return "approach";
  }
  return "none";
}

void StepTransfer::begin(const Pose& from, double from_standoff_m, double to_standoff_m, double distance_m) {
  from_ = from;
  from_.orientation.normalize();
  from_standoff_m_ = from_standoff_m;
  to_standoff_m_ = to_standoff_m;
  distance_m_ = distance_m;
  retreat_end_ = from_;
  // The tool's z axis points at the skin: back along it.
  retreat_end_.position -= std::max(0.0, distance_m - from_standoff_m) * from_.rotation().col(2);
  leg_end_ = retreat_end_;
  last_target_ = from_;
  phase_ = TransferPhase::Retreat;
  u_ = 0.0;
  rate_ = 0.0;
  retreat_done_ = waiting_ = leg_known_ = clamped_ = next_seen_ = false;
  clearance_m_ = std::numeric_limits<double>::quiet_NaN();
  retreat_start_clearance_m_ = approach_end_clearance_m_ = std::numeric_limits<double>::quiet_NaN();
}

double StepTransfer::limit_m() const {
  switch (phase_) {
    case TransferPhase::Retreat:
      // Backing away comes no nearer than the stand-off, or than where the step left the tool.
      return (std::isfinite(retreat_start_clearance_m_) ? std::min(from_standoff_m_, retreat_start_clearance_m_) : from_standoff_m_) -
             config_.end_tolerance_m;
    case TransferPhase::Approach:
      // Coming in comes no nearer than the stand-off, or than the next step's start is itself.
      return (std::isfinite(approach_end_clearance_m_) ? std::min(to_standoff_m_, approach_end_clearance_m_) : to_standoff_m_) -
             config_.end_tolerance_m;
    case TransferPhase::Traverse: return std::max(from_standoff_m_, to_standoff_m_);
    case TransferPhase::None: break;
  }
  return 0.0;
}

MappedPose StepTransfer::target(const MappedPose& next_far, const MappedPose& next_near, const SurfaceClearance& live,
                                const Eigen::Vector3d& camera_position, const Eigen::Vector3d& commanded,
                                double dt_s) {
  if (phase_ == TransferPhase::None) return refuse("no transfer under way");
  char text[240];
  if (live.empty()) return refuse("transfer halted: no depth to check the way against");
  // Where the retreat begins, the finished step left the tool: something other than the skin under
  // it (a stool's edge below a back's lowest row) may be nearer than the stand-off there already.
  if (phase_ == TransferPhase::Retreat && !std::isfinite(retreat_start_clearance_m_))
    retreat_start_clearance_m_ = live.distance(from_.position);
  const double limit = limit_m();
  clearance_m_ = live.distance(commanded);
  if (clearance_m_ < limit) {
    std::snprintf(text, sizeof text,
                  "transfer halted (%s): the body is %.3f m from the tool, nearer than the %.2f m stand-off",
                  transferPhaseName(phase_), clearance_m_, limit);
    return refuse(text);
  }
  Pose target;
  waiting_ = false;
  if (phase_ == TransferPhase::Retreat) {
    const double length = (retreat_end_.position - from_.position).norm();
    rate_ = length > 1e-6 ? config_.speed_m_s / length : 1e6;
    leg_end_ = retreat_end_;
    target = lerp(from_, retreat_end_, u_);
  } else if (phase_ == TransferPhase::Traverse) {
    if (!next_far.ok()) {
      // The next step's region is not seen yet: wait above the retreat point.
      waiting_ = true;
      rate_ = 0.0;
      leg_known_ = false;
      target = retreat_end_;
    } else {
      leg_end_ = next_far.pose;
      leg_end_.orientation.normalize();
      leg_known_ = next_seen_ = true;
      const double length = (leg_end_.position - retreat_end_.position).norm();
      const double turn = retreat_end_.orientation.angularDistance(leg_end_.orientation);
      rate_ = std::min(length > 1e-6 ? config_.speed_m_s / length : 1e6,
                       turn > 1e-6 ? config_.max_turn_rate_rad_s / turn : 1e6);
      target = lerp(retreat_end_, leg_end_, u_);
      // Keep the way at the transfer distance: lift a point nearer the surface towards the camera.
      for (int i = 0; i < config_.lift_iterations; ++i) {
        const double c = live.distance(target.position);
        if (!(c < distance_m_ - 1e-3)) break;
        const Eigen::Vector3d up = camera_position - target.position;
        if (up.norm() < 1e-6) break;
        target.position += (distance_m_ - c) * up.normalized();
      }
    }
  } else if (!next_far.ok() || !next_near.ok()) {
    // The next start is not mapped in this frame (its window flickers): hold where the approach is.
    waiting_ = true;
    rate_ = 0.0;
    target = last_target_;
  } else {
    // The approach ends at the next step's start, which the step itself would take the tool to:
    // something beside it (the torso beside an upper arm) may be nearer than the stand-off there.
    approach_end_clearance_m_ = live.distance(next_near.pose.position);
    const double length = (next_near.pose.position - next_far.pose.position).norm();
    rate_ = length > 1e-6 ? config_.speed_m_s / length : 1e6;
    leg_end_ = next_near.pose;
    leg_known_ = true;
    target = lerp(next_far.pose, next_near.pose, u_);
  }
  // Rate limits: a lift or a new view of the next start comes in over a few cycles, not as a jump.
  const double dt = std::max(0.0, dt_s);
  const Eigen::Vector3d move = target.position - last_target_.position;
  const double max_move = config_.max_target_speed_m_s * dt;
  clamped_ = move.norm() > max_move;
  if (clamped_) target.position = last_target_.position + move * (max_move / move.norm());
  const double turn = last_target_.orientation.angularDistance(target.orientation);
  const double max_turn = config_.max_target_turn_rad_s * dt;
  if (turn > max_turn) target.orientation = last_target_.orientation.slerp(max_turn / turn, target.orientation).normalized();
  last_target_ = target;
  const double target_clearance = live.distance(target.position);
  if (target_clearance < limit) {
    std::snprintf(text, sizeof text,
                  "transfer halted (%s): the way comes within %.3f m of the body, nearer than the %.2f m stand-off",
                  transferPhaseName(phase_), target_clearance, limit);
    return refuse(text);
  }
  MappedPose out;
  out.status = MapStatus::Ok;
  out.pose = target;
  return out;
}

void StepTransfer::advance(double dt_s, const Eigen::Vector3d& commanded) {
  if (phase_ == TransferPhase::None || !(dt_s > 0.0)) return;
  u_ = std::min(1.0, u_ + rate_ * dt_s);
  if (u_ < 1.0 || waiting_) return;
  if (phase_ == TransferPhase::Traverse && !leg_known_) return;
  // At the leg's end: the target reached it (lifted, in the traverse) and the commanded tool is there.
  if (clamped_ || (commanded - last_target_.position).norm() > config_.arrive_tolerance_m) return;
  u_ = 0.0;
  rate_ = 0.0;
  leg_known_ = false;
  if (phase_ == TransferPhase::Retreat) {
    phase_ = TransferPhase::Traverse;
    retreat_done_ = true;
  } else if (phase_ == TransferPhase::Traverse) {
    phase_ = TransferPhase::Approach;
  } else {
    phase_ = TransferPhase::None;
  }
}

}  // namespace bath
