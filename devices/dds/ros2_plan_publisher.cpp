#include "devices/dds/ros2_plan_publisher.h"

#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_type_hash.h"
#include "ros2_msgs.h"

#include <chrono>
#include <vector>

namespace bath {
namespace {

dds_qos_t* planQos(bool transient_local, const std::string& ros_type) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, 0);
  dds_qset_durability(qos, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const std::string user_data = ros2TypeHashUserData(ros_type);
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  return qos;
}

void stampNow(builtin_interfaces_msg_dds__Time_* stamp) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch()).count();
  stamp->sec = static_cast<int32_t>(ns / 1000000000LL);
  stamp->nanosec = static_cast<uint32_t>(ns % 1000000000LL);
}

void toMsg(const Pose& p, geometry_msgs_msg_dds__Pose_* m) {
  m->position = {p.position.x(), p.position.y(), p.position.z()};
  const Eigen::Quaterniond q = p.orientation.normalized();
  m->orientation = {q.x(), q.y(), q.z(), q.w()};
}

std::string ddsName(const std::string& ns, const std::string& leaf) {
  std::string n = ns;
  while (!n.empty() && n.back() == '/') n.pop_back();
  if (n.empty() || n.front() != '/') n = "/" + n;
  return "rt" + (n == "/" ? std::string() : n) + "/" + leaf;
}

}  // namespace

std::unique_ptr<Ros2PlanPublisher> Ros2PlanPublisher::open(const Ros2PlanOptions& options, SnapshotSource source,
                                                           std::string* error) {
  std::unique_ptr<Ros2PlanPublisher> pub(new Ros2PlanPublisher(options, std::move(source)));
  pub->participant_ = DdsDomain::createParticipant(options.domain_id, &pub->domain_, error);
  if (pub->participant_ < 0) {
    pub->participant_ = 0;
    return nullptr;
  }
  struct Endpoint {
    const dds_topic_descriptor_t* desc;
    std::string name;
    const char* ros_type;
    bool transient_local;
    dds_entity_t* writer;
  };
  const Endpoint endpoints[] = {
      {&nav_msgs_msg_dds__Path__desc, ddsName(options.ns, "preview_path"), "nav_msgs/msg/Path", false,
       &pub->path_writer_},
      {&geometry_msgs_msg_dds__PoseArray__desc, ddsName(options.ns, "preview_poses"), "geometry_msgs/msg/PoseArray",
       false, &pub->poses_writer_},
      {&geometry_msgs_msg_dds__PoseStamped__desc, ddsName(options.ns, "target"), "geometry_msgs/msg/PoseStamped",
       false, &pub->target_writer_},
      {&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", "tf2_msgs/msg/TFMessage", true, &pub->tf_writer_},
  };
  for (const Endpoint& e : endpoints) {
    if (e.writer == &pub->tf_writer_ && options.camera_frame.empty()) continue;
    const dds_entity_t topic = dds_create_topic(pub->participant_, e.desc, e.name.c_str(), nullptr, nullptr);
    if (topic < 0) {
      if (error) *error = "cannot create topic " + e.name + ": " + dds_strretcode(topic);
      return nullptr;
    }
    dds_qos_t* qos = planQos(e.transient_local, e.ros_type);
    *e.writer = dds_create_writer(pub->participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (*e.writer < 0) {
      if (error) *error = "cannot create the writer of " + e.name + ": " + dds_strretcode(*e.writer);
      return nullptr;
    }
  }
  if (pub->tf_writer_ > 0) pub->publishStaticTransform();
  return pub;
}

Ros2PlanPublisher::~Ros2PlanPublisher() {
  stop();
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

void Ros2PlanPublisher::publishStaticTransform() {
  geometry_msgs_msg_dds__TransformStamped_ t{};
  stampNow(&t.header.stamp);
  t.header.frame_id = const_cast<char*>(options_.base_frame.c_str());
  t.child_frame_id = const_cast<char*>(options_.camera_frame.c_str());
  const Eigen::Vector3d p = options_.camera_to_base.translation();
  const Eigen::Quaterniond q(options_.camera_to_base.rotation());
  t.transform.translation = {p.x(), p.y(), p.z()};
  t.transform.rotation = {q.x(), q.y(), q.z(), q.w()};
  tf2_msgs_msg_dds__TFMessage_ msg{};
  msg.transforms._buffer = &t;
  msg.transforms._length = msg.transforms._maximum = 1;
  msg.transforms._release = false;
  dds_write(tf_writer_, &msg);
}

void Ros2PlanPublisher::start() {
  if (thread_.joinable()) return;
  stop_requested_ = false;
  thread_ = std::thread([this] {
    const auto period = std::chrono::duration<double>(1.0 / (options_.rate_hz > 0.0 ? options_.rate_hz : 5.0));
    auto next = Clock::now();
    while (!stop_requested_) {
      publishOnce();
      next += std::chrono::duration_cast<Clock::duration>(period);
      // Sleep in short steps so stop() returns promptly.
      while (!stop_requested_ && Clock::now() < next) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
}

void Ros2PlanPublisher::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
}

void Ros2PlanPublisher::publishOnce() {
  EngineSnapshot snap;
  if (!source_ || !source_(&snap)) return;
  if (snap.cycle == last_cycle_) return;  // nothing new since the last round
  last_cycle_ = snap.cycle;
  std_msgs_msg_dds__Header_ header{};
  stampNow(&header.stamp);
  header.frame_id = const_cast<char*>(options_.base_frame.c_str());

  const std::vector<Pose> empty;
  const std::vector<Pose>& poses = snap.preview_path ? *snap.preview_path : empty;
  std::vector<geometry_msgs_msg_dds__PoseStamped_> stamped(poses.size());
  std::vector<geometry_msgs_msg_dds__Pose_> plain(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    toMsg(poses[i], &plain[i]);
    stamped[i].header = header;
    stamped[i].pose = plain[i];
  }
  nav_msgs_msg_dds__Path_ path{};
  path.header = header;
  path.poses._buffer = stamped.data();
  path.poses._length = path.poses._maximum = static_cast<uint32_t>(stamped.size());
  path.poses._release = false;
  dds_write(path_writer_, &path);
  geometry_msgs_msg_dds__PoseArray_ array{};
  array.header = header;
  array.poses._buffer = plain.data();
  array.poses._length = array.poses._maximum = static_cast<uint32_t>(plain.size());
  array.poses._release = false;
  dds_write(poses_writer_, &array);
  if (snap.target_valid && snap.target.isFinite()) {
    geometry_msgs_msg_dds__PoseStamped_ target{};
    target.header = header;
    toMsg(snap.target, &target.pose);
    dds_write(target_writer_, &target);
  }
  rounds_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace bath
