// The arm port: the one interface the engine hands commands to and reads feedback from. devices/
// implements it (simulated, ROS 2 over DDS) and creates arms from a spec (devices/arm.h); the
// engine depends only on this header, so the layers point one way (devices -> engine).
#pragma once

#include "engine/depth_frame.h"  // Clock
#include "engine/pose.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <string>

namespace bath {

// Zero value = disconnected: an arm is never assumed present.
enum class ArmConnection : int { Disconnected = 0, Connecting, Connected };

inline const char* armConnectionName(ArmConnection c) {
  switch (c) {
    case ArmConnection::Disconnected: return "disconnected";
    case ArmConnection::Connecting: return "connecting";
    case ArmConnection::Connected: return "connected";
  }
  return "disconnected";
}

// What the engine's safety filter sends every cycle: the commanded pose and the velocity it
// implies. A halted engine keeps sending the held pose with zero velocity.
struct ArmCommand {
  Pose pose;  // robot base frame
  Eigen::Vector3d linear_velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();
  Clock::time_point stamp{};  // engine (monotonic) time of the cycle
  std::uint64_t sequence = 0;
  // For status messages (static strings): the engine state and the active halt reason.
  const char* engine_state = "stopped";
  const char* halt_reason = "none";
};

struct ArmFeedback {
  ArmConnection connection = ArmConnection::Disconnected;
  std::string message;  // why, when not connected
  Pose executed;        // last executed (measured) pose, base frame
  bool executed_valid = false;
  Eigen::Vector3d executed_velocity_m_s = Eigen::Vector3d::Zero();
  // Distance along the tool axis to the surface (a range finder on the tool); NaN = no reading.
  double range_m = std::numeric_limits<double>::quiet_NaN();
};

class Arm {
 public:
  virtual ~Arm() = default;
  virtual std::string description() const = 0;
  // Connects (or starts the simulation). Returns false with a sentence in *error when it cannot.
  virtual bool start(std::string* error) = 0;
  // Disconnects. Idempotent; implementations call it from their destructor.
  virtual void stop() = 0;
  // Hands one command to the arm. Never blocks the caller (the engine cycle).
  virtual void command(const ArmCommand& cmd) = 0;
  // Connection state and the executed pose as of `now` (engine time).
  virtual ArmFeedback feedback(Clock::time_point now) = 0;
  // The last command handed to the arm (what a test checks: its velocity must reach zero).
  virtual ArmCommand lastCommand() const = 0;
};

}  // namespace bath
