#include "devices/dds/ros2_plan_publisher.h"

#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_samples.h"
#include "engine/segmentation.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <vector>

namespace bath {
namespace {

// visualization_msgs/Marker constants.
constexpr int32_t kLineStrip = 4;
constexpr int32_t kAdd = 0;
constexpr int32_t kDelete = 2;

dds_qos_t* planQos(bool transient_local, const std::string& ros_type, Ros2Layout layout) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, 0);
  dds_qset_durability(qos, transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const std::string user_data = ros2TypeHashUserData(ros_type, layout);
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  return qos;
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

// The Marker's descriptor with the ROS 2 type name, whichever layout's ops it carries.
std::unique_ptr<dds_topic_descriptor_t> markerDescriptor(Ros2Layout layout) {
  const dds_topic_descriptor_t& d =
      layout == Ros2Layout::Jazzy ? bath_jazzy_Marker__desc : visualization_msgs_msg_dds__Marker__desc;
  return std::unique_ptr<dds_topic_descriptor_t>(new dds_topic_descriptor_t{
      d.m_size, d.m_align, d.m_flagset, d.m_nkeys, visualization_msgs_msg_dds__Marker__desc.m_typename, d.m_keys,
      d.m_nops, d.m_ops, d.m_meta, d.type_information, d.type_mapping, d.restrict_data_representation});
}

// Fills the fields both layouts share and writes the marker; the newer layout's texture and mesh
// file stay empty.
template <typename MarkerT>
void writeMarker(dds_entity_t writer, const std_msgs_msg_dds__Header_& header, int32_t action,
                 std::vector<geometry_msgs_msg_dds__Point_>& points, MarkerT* m) {
  char empty[] = "";
  char ns[] = "bathassist_region";
  m->header = header;
  m->ns = ns;
  m->id = 0;
  m->type = kLineStrip;
  m->action = action;
  m->pose.orientation.w = 1.0;
  m->scale.x = 0.006;  // line width, metres
  m->color = {0.1f, 0.8f, 0.3f, 1.0f};
  m->points._buffer = points.data();
  m->points._length = m->points._maximum = static_cast<uint32_t>(points.size());
  m->points._release = false;
  m->text = empty;
  m->mesh_resource = empty;
  if constexpr (std::is_same_v<MarkerT, bath_jazzy_Marker_>) {
    m->texture_resource = empty;
    m->texture.header.frame_id = empty;
    m->texture.format = empty;
    m->mesh_file.filename = empty;
  }
  dds_write(writer, m);
}

}  // namespace

std::vector<Eigen::Vector3d> regionOutline(const Segmentation& seg, const DepthFrame& frame, int row_step) {
  std::vector<Eigen::Vector3d> left, right;
  if (!seg.valid() || seg.bbox.empty() || seg.width != frame.width() || seg.height != frame.height()) return {};
  const int step = std::max(1, row_step);
  for (int v = seg.bbox.v_min;; v = std::min(v + step, seg.bbox.v_max)) {  // the last row closes the bottom
    int first = -1, last = -1;
    for (int u = seg.bbox.u_min; u <= seg.bbox.u_max; ++u)
      if (seg.inside(u, v) && std::isfinite(frame.at(u, v))) {
        if (first < 0) first = u;
        last = u;
      }
    if (first >= 0) {
      left.push_back(frame.intrinsics.backProject(first, v, frame.at(first, v)));
      right.push_back(frame.intrinsics.backProject(last, v, frame.at(last, v)));
    }
    if (v == seg.bbox.v_max) break;
  }
  if (left.size() < 2) return {};
  std::vector<Eigen::Vector3d> outline = left;
  outline.insert(outline.end(), right.rbegin(), right.rend());
  outline.push_back(left.front());
  return outline;
}

Ros2PlanPublisher::Ros2PlanPublisher(const Ros2PlanOptions& options, SnapshotSource source, FrameSource frames)
    : options_(options), source_(std::move(source)), frames_(std::move(frames)) {}

std::unique_ptr<Ros2PlanPublisher> Ros2PlanPublisher::open(const Ros2PlanOptions& options, SnapshotSource source,
                                                           std::string* error, FrameSource frames) {
  std::unique_ptr<Ros2PlanPublisher> pub(new Ros2PlanPublisher(options, std::move(source), std::move(frames)));
  pub->participant_ = DdsDomain::createParticipant(options.domain_id, &pub->domain_, error);
  if (pub->participant_ < 0) {
    pub->participant_ = 0;
    return nullptr;
  }
  pub->marker_desc_ = markerDescriptor(options.marker_layout);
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
      {pub->marker_desc_.get(), ddsName(options.ns, "region"), "visualization_msgs/msg/Marker", false,
       &pub->region_writer_},
      {&tf2_msgs_msg_dds__TFMessage__desc, "rt/tf_static", "tf2_msgs/msg/TFMessage", true, &pub->tf_writer_},
  };
  for (const Endpoint& e : endpoints) {
    if (e.writer == &pub->tf_writer_ && options.camera_frame.empty() && !pub->frames_) continue;
    const dds_entity_t topic = dds_create_topic(pub->participant_, e.desc, e.name.c_str(), nullptr, nullptr);
    if (topic < 0) {
      if (error) *error = "cannot create topic " + e.name + ": " + dds_strretcode(topic);
      return nullptr;
    }
    dds_qos_t* qos = planQos(e.transient_local, e.ros_type, options.marker_layout);
    *e.writer = dds_create_writer(pub->participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (*e.writer < 0) {
      if (error) *error = "cannot create the writer of " + e.name + ": " + dds_strretcode(*e.writer);
      return nullptr;
    }
  }
  if (!options.camera_frame.empty()) pub->publishStaticTransform(options.camera_frame);
  return pub;
}

Ros2PlanPublisher::~Ros2PlanPublisher() {
  stop();
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

void Ros2PlanPublisher::setRegionSpec(const std::string& spec) {
  std::lock_guard lock(region_mutex_);
  if (spec == region_spec_) return;
  region_spec_ = spec;
  region_spec_changed_ = true;
}

void Ros2PlanPublisher::publishStaticTransform(const std::string& camera_frame) {
  tf_sent_ = true;
  geometry_msgs_msg_dds__TransformStamped_ t{};
  ros2::stampNow(&t.header.stamp);
  t.header.frame_id = const_cast<char*>(options_.base_frame.c_str());
  t.child_frame_id = const_cast<char*>(camera_frame.c_str());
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
  const DepthFramePtr frame = frames_ ? frames_() : nullptr;
  // The camera's frame from its images when not given (a ROS 2 camera names its optical frame).
  if (tf_writer_ > 0 && !tf_sent_ && frame)
    publishStaticTransform(frame->frame_id.empty() ? std::string("bathassist_camera") : frame->frame_id);
  publishRegion(frame);
  publishPlan();
}

void Ros2PlanPublisher::publishPlan() {
  EngineSnapshot snap;
  if (!source_ || !source_(&snap)) return;
  if (snap.cycle == last_cycle_) return;  // nothing new since the last round
  last_cycle_ = snap.cycle;
  std_msgs_msg_dds__Header_ header{};
  ros2::stampNow(&header.stamp);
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

void Ros2PlanPublisher::publishRegion(const DepthFramePtr& frame) {
  {
    std::lock_guard lock(region_mutex_);
    if (region_spec_changed_) {
      region_spec_changed_ = false;
      std::string why;
      const std::optional<RegionSpec> spec = region_spec_.empty() ? std::nullopt : parseRegionSpec(region_spec_, &why);
      SegmenterConfig config;
      config.camera_to_base = options_.camera_to_base;
      segmenter_ = spec ? std::make_unique<Segmenter>(*spec, config) : nullptr;
      last_frame_ = ~std::uint64_t{0};
    }
  }
  if (!segmenter_ || !frame) {
    outline_.clear();
  } else if (frame->sequence != last_frame_ || frame->stamp != last_frame_stamp_) {  // a new frame
    last_frame_ = frame->sequence;
    last_frame_stamp_ = frame->stamp;
    outline_ = regionOutline(segmenter_->run(*frame), *frame, options_.outline_row_step);
  }
  // Sent every round, so a viewer that joins later (volatile QoS) gets it too; nothing to show:
  // remove the outline RViz2 still draws, once.
  const std::vector<Eigen::Vector3d>& outline = outline_;
  if (outline.empty() && !region_shown_) return;
  std::vector<geometry_msgs_msg_dds__Point_> points(outline.size());
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector3d p = options_.camera_to_base * outline[i];
    points[i] = {p.x(), p.y(), p.z()};
  }
  std_msgs_msg_dds__Header_ header{};
  ros2::stampNow(&header.stamp);
  header.frame_id = const_cast<char*>(options_.base_frame.c_str());
  const int32_t action = outline.empty() ? kDelete : kAdd;
  if (options_.marker_layout == Ros2Layout::Jazzy) {
    bath_jazzy_Marker_ m{};
    writeMarker(region_writer_, header, action, points, &m);
  } else {
    visualization_msgs_msg_dds__Marker_ m{};
    writeMarker(region_writer_, header, action, points, &m);
  }
  region_shown_ = !outline.empty();
  regions_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace bath
