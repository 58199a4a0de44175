// The ROS 2 arm over DDS (Eclipse Cyclone DDS): publishes the commanded pose as
// geometry_msgs/PoseStamped on rt/<target topic>, a std_msgs/String status on rt/<status topic>
// (10 Hz), and subscribes to the executed pose (geometry_msgs/PoseStamped on rt/<executed topic>).
// Wire settings follow method.md: XCDR1, reliable/volatile, no type information, ROS 2 type names,
// system-clock stamps.
//
// Connection: Connected while a subscriber is matched on the target topic AND an executed pose
// arrived within dds_peer_timeout_s (0.4 s); Connecting before the first executed pose; otherwise
// Disconnected with the reason. A killed peer is therefore noticed within 0.5 s, without waiting
// for the DDS lease to expire.
#pragma once

#include "devices/arm.h"

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

namespace bath {

class DdsArm final : public Arm {
 public:
  explicit DdsArm(const ArmOptions& options);
  ~DdsArm() override;

  std::string description() const override;
  bool start(std::string* error) override;
  void stop() override;
  void command(const ArmCommand& cmd) override;
  ArmFeedback feedback(Clock::time_point now) override;
  ArmCommand lastCommand() const override;

 private:
  void publishStatus(const ArmCommand& cmd);

  ArmOptions options_;
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t target_writer_ = 0;
  dds_entity_t status_writer_ = 0;
  dds_entity_t executed_reader_ = 0;
  mutable std::mutex mutex_;  // lastCommand() may be read from another thread than the engine's
  ArmCommand last_command_;
  std::uint64_t writes_ = 0;
  std::uint64_t write_failures_ = 0;
  Pose executed_;
  bool have_executed_ = false;
  Clock::time_point executed_time_{};
  Clock::time_point started_time_{};
};

// Decodes one executed pose as it arrives on the wire: a serialized geometry_msgs/PoseStamped
// (4-byte encapsulation header, then XCDR1 little- or big-endian), validated the way the Cyclone
// reader validates incoming data, then converted as feedback() converts taken samples. nullopt and
// a one-line *error for malformed data or a pose that is not finite or has a zero quaternion.
std::optional<Pose> decodeExecutedPose(const std::uint8_t* data, std::size_t size, std::string* error);

}  // namespace bath
