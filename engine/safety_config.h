// The safety defaults (method.md, "Safety numbers from trusted arm interfaces") in one place.
#pragma once

#include <Eigen/Core>

#include <string>

namespace bath {

// An axis-aligned box in the robot base frame that the commanded tool position must stay inside.
struct WorkspaceBox {
  Eigen::Vector3d min_m{-1.0, -1.0, 0.2};
  Eigen::Vector3d max_m{1.0, 1.0, 2.5};
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min_m.array()).all() && (p.array() <= max_m.array()).all();
  }
};

struct SafetyConfig {
  // Controlled halt (IEC 60204-1 category 2): commanded velocity ramps to zero within this time.
  double stop_time_s = 0.25;  // the requirement is <= 0.3 s
  // A camera is stale after this many nominal frame periods without a new frame, or this long,
  // whichever is shorter.
  int stale_camera_periods = 3;
  double stale_camera_timeout_s = 0.150;
  // A gap between engine cycles longer than this many periods halts (a missed deadline).
  int max_cycle_gap_periods = 3;
  // Orthonormality tolerance of a pose's rotation (libfranka's checks).
  double orthonormal_tolerance = 1e-5;
  // A target that moves faster than this between two cycles is a glitch, not a motion: rejected
  // (UR targetWithinLimits). Far below industrial limits, far above any washing motion.
  double max_target_speed_m_s = 1.0;
  double max_target_angular_speed_rad_s = 10.0;  // 0.1 rad per 10 ms cycle: a flip, not noise
  // Commanded surface speed cap (carer-facing default); body regions may lower it.
  double surface_speed_cap_m_s = 0.10;
  double max_angular_speed_rad_s = 0.6;
  double max_accel_m_s2 = 0.5;
  double max_angular_accel_rad_s2 = 3.0;
  // Time constant with which the commanded pose pursues the target.
  double tracking_time_constant_s = 0.05;
  // After a transient fault (stale camera, lost region, bad or rejected pose, missed deadline)
  // clears, tracking resumes only after this long without a new fault. Stop and a lost arm latch.
  double resume_holdoff_s = 0.5;
  // A screen that has not shown it is alive for this long cannot take the carer's Stop: halt and
  // latch until a new Start. 0 = no screen watches (the headless CLI). The GUI sets it.
  double operator_timeout_s = 0.0;
  WorkspaceBox workspace;
};

// Surface speed cap of a body region, m/s: the lower of the region's own cap and `global_cap_m_s`.
// Unknown regions get the global cap.
double regionSpeedCap_m_s(const std::string& region, double global_cap_m_s);

}  // namespace bath
