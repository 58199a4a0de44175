// Arms from a spec string: the simulated arm and the ROS 2 arm over DDS, behind the engine's arm
// port (engine/arm_port.h).
#pragma once

#include "engine/arm_port.h"
#include "engine/depth_frame.h"
#include "engine/pose.h"

#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <string>

namespace bath {

// What an arm created from a spec may need to know about the rest of the set-up.
struct ArmOptions {
  // Simulated arm: the surface its range finder sees, and where that camera sits.
  std::function<DepthFramePtr()> surface;
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  Pose initial_pose;
  // DDS arm (ROS 2 interop, method.md): topics get the "rt/" prefix on the wire.
  int dds_domain_id = 0;
  std::string dds_frame_id = "base_link";
  std::string dds_target_topic = "bathassist/target_pose";
  std::string dds_status_topic = "bathassist/status";
  std::string dds_executed_topic = "bathassist/executed_pose";
  // No executed pose for this long = peer lost; 0.4 s so that, with the cycle and the peer's own
  // publishing period on top, a lost peer is always noticed within 0.5 s.
  double dds_peer_timeout_s = 0.4;
};

// Creates an arm from "sim" or "dds". Null and a sentence in *error for an unknown or unavailable spec.
std::unique_ptr<Arm> makeArm(const std::string& spec, const ArmOptions& options, std::string* error);

}  // namespace bath
