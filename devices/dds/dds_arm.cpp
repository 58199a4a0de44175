#include "devices/dds/dds_arm.h"

#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_samples.h"
#include "devices/dds/ros2_type_hash.h"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace bath {
namespace {

// Reliable/volatile, keep-last 10 (the ROS 2 default profile), XCDR1 only (Humble reads no XCDR2).
// A zero blocking time: a writer whose history is full drops the sample rather than stall the
// engine cycle; the next cycle sends a newer pose anyway.
// USER_DATA carries the type hash, as Iron and later announce it (Humble ignores it).
dds_qos_t* makeQos(const std::string& ros_type) {
  dds_qos_t* qos = dds_create_qos();
  const std::string user_data = ros2TypeHashUserData(ros_type);
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

// An executed pose from a received message; nullopt when the peer sent something unusable (a
// non-finite value, or a zero quaternion that has no rotation and would normalise to NaN).
std::optional<Pose> poseFromMessage(const geometry_msgs_msg_dds__PoseStamped_& m) {
  Pose p;
  p.position = {m.pose.position.x, m.pose.position.y, m.pose.position.z};
  p.orientation = Eigen::Quaterniond(m.pose.orientation.w, m.pose.orientation.x, m.pose.orientation.y,
                                     m.pose.orientation.z);
  if (!p.isFinite() || !(p.orientation.squaredNorm() > 0.0) || !std::isfinite(p.orientation.squaredNorm()))
    return std::nullopt;
  return p;
}

}  // namespace

std::optional<Pose> decodeExecutedPose(const std::uint8_t* data, std::size_t size, std::string* error) {
  auto fail = [&](const char* why) -> std::optional<Pose> {
    if (error) *error = std::string("executed pose: ") + why;
    return std::nullopt;
  };
  const std::uint32_t* ops = geometry_msgs_msg_dds__PoseStamped__desc.m_ops;
  geometry_msgs_msg_dds__PoseStamped_ msg{};
  std::string why;
  if (!ros2::decodeSerialized(data, size, ops, &msg, &why)) {
    if (error) *error = "executed pose: " + (why == "malformed" ? std::string("malformed geometry_msgs/PoseStamped") : why);
    return std::nullopt;
  }
  const std::optional<Pose> pose = poseFromMessage(msg);
  dds_stream_free_sample(&msg, ops);
  if (!pose) return fail("not a finite pose with a non-zero quaternion");
  return pose;
}

DdsArm::DdsArm(const ArmOptions& options) : options_(options) {}

DdsArm::~DdsArm() { DdsArm::stop(); }

std::string DdsArm::description() const {
  return "ROS 2 arm over DDS (domain " + std::to_string(options_.dds_domain_id) + ", rt/" +
         options_.dds_target_topic + ")";
}

bool DdsArm::start(std::string* error) {
  if (participant_ > 0) return true;
  participant_ = DdsDomain::createParticipant(options_.dds_domain_id, &domain_, error);
  if (participant_ < 0) {
    participant_ = 0;
    return false;
  }
  auto fail = [&](const char* what, dds_return_t rc) {
    if (error) *error = std::string(what) + ": " + dds_strretcode(rc);
    stop();
    return false;
  };
  const std::string target_name = "rt/" + options_.dds_target_topic;
  const std::string status_name = "rt/" + options_.dds_status_topic;
  const std::string executed_name = "rt/" + options_.dds_executed_topic;
  const dds_entity_t target_topic =
      dds_create_topic(participant_, &geometry_msgs_msg_dds__PoseStamped__desc, target_name.c_str(), nullptr, nullptr);
  if (target_topic < 0) return fail(("cannot create topic " + target_name).c_str(), target_topic);
  const dds_entity_t status_topic =
      dds_create_topic(participant_, &std_msgs_msg_dds__String__desc, status_name.c_str(), nullptr, nullptr);
  if (status_topic < 0) return fail(("cannot create topic " + status_name).c_str(), status_topic);
  const dds_entity_t executed_topic =
      target_name == executed_name
          ? target_topic
          : dds_create_topic(participant_, &geometry_msgs_msg_dds__PoseStamped__desc, executed_name.c_str(), nullptr,
                             nullptr);
  if (executed_topic < 0) return fail(("cannot create topic " + executed_name).c_str(), executed_topic);
  dds_qos_t* qos = makeQos("geometry_msgs/msg/PoseStamped");
  dds_qos_t* status_qos = makeQos("std_msgs/msg/String");
  target_writer_ = dds_create_writer(participant_, target_topic, qos, nullptr);
  status_writer_ = dds_create_writer(participant_, status_topic, status_qos, nullptr);
  executed_reader_ = dds_create_reader(participant_, executed_topic, qos, nullptr);
  dds_delete_qos(qos);
  dds_delete_qos(status_qos);
  if (target_writer_ < 0) return fail("cannot create the target-pose writer", target_writer_);
  if (status_writer_ < 0) return fail("cannot create the status writer", status_writer_);
  if (executed_reader_ < 0) return fail("cannot create the executed-pose reader", executed_reader_);
  std::lock_guard lock(mutex_);
  started_time_ = Clock::now();
  have_executed_ = false;
  return true;
}

void DdsArm::stop() {
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
  participant_ = domain_ = target_writer_ = status_writer_ = executed_reader_ = 0;
}

void DdsArm::command(const ArmCommand& cmd) {
  {
    std::lock_guard lock(mutex_);
    last_command_ = cmd;
  }
  if (target_writer_ <= 0) return;
  geometry_msgs_msg_dds__PoseStamped_ msg{};
  ros2::stampNow(&msg.header.stamp);
  msg.header.frame_id = const_cast<char*>(options_.dds_frame_id.c_str());
  msg.pose.position.x = cmd.pose.position.x();
  msg.pose.position.y = cmd.pose.position.y();
  msg.pose.position.z = cmd.pose.position.z();
  const Eigen::Quaterniond q = cmd.pose.orientation.normalized();
  msg.pose.orientation.x = q.x();
  msg.pose.orientation.y = q.y();
  msg.pose.orientation.z = q.z();
  msg.pose.orientation.w = q.w();
  if (dds_write(target_writer_, &msg) < 0) ++write_failures_;
  if (writes_++ % 10 == 0) publishStatus(cmd);
}

void DdsArm::publishStatus(const ArmCommand& cmd) {
  char text[256];
  std::snprintf(text, sizeof text, "state=%s halt=%s speed_m_s=%.4f seq=%llu write_failures=%llu", cmd.engine_state,
                cmd.halt_reason, cmd.linear_velocity_m_s.norm(), static_cast<unsigned long long>(cmd.sequence),
                static_cast<unsigned long long>(write_failures_));
  std_msgs_msg_dds__String_ msg{};
  msg.data = text;
  dds_write(status_writer_, &msg);
}

ArmCommand DdsArm::lastCommand() const {
  std::lock_guard lock(mutex_);
  return last_command_;
}

ArmFeedback DdsArm::feedback(Clock::time_point /*now*/) {
  ArmFeedback fb;
  if (participant_ <= 0) {
    fb.message = "DDS arm not started";
    return fb;
  }
  // Take everything that arrived; keep the newest executed pose.
  constexpr int kMax = 16;
  void* samples[kMax] = {};
  dds_sample_info_t infos[kMax];
  while (true) {
    const dds_return_t n = dds_take(executed_reader_, samples, infos, kMax, kMax);
    if (n <= 0) break;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const std::optional<Pose> p =
          poseFromMessage(*static_cast<const geometry_msgs_msg_dds__PoseStamped_*>(samples[i]));
      if (!p) continue;
      executed_ = *p;
      have_executed_ = true;
      executed_time_ = Clock::now();
    }
    dds_return_loan(executed_reader_, samples, n);
    if (n < kMax) break;
  }
  dds_publication_matched_status_t matched{};
  dds_get_publication_matched_status(target_writer_, &matched);
  const double since_s = have_executed_ ? std::chrono::duration<double>(Clock::now() - executed_time_).count() : 0.0;
  fb.executed = executed_;
  fb.executed_valid = have_executed_;
  if (matched.current_count == 0) {
    fb.connection = have_executed_ ? ArmConnection::Disconnected : ArmConnection::Connecting;
    fb.message = "no subscriber on rt/" + options_.dds_target_topic;
  } else if (!have_executed_) {
    fb.connection = ArmConnection::Connecting;
    fb.message = "waiting for the first executed pose on rt/" + options_.dds_executed_topic;
  } else if (since_s > options_.dds_peer_timeout_s) {
    char text[160];
    std::snprintf(text, sizeof text, "peer lost: no executed pose on rt/%s for %.2f s",
                  options_.dds_executed_topic.c_str(), since_s);
    fb.connection = ArmConnection::Disconnected;
    fb.message = text;
  } else {
    fb.connection = ArmConnection::Connected;
  }
  return fb;
}

}  // namespace bath
