#include "devices/dds/ros2_camera.h"

#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_samples.h"
#include "devices/dds/ros2_type_hash.h"

#include <cctype>
#include <chrono>
#include <cstdio>

namespace bath {
namespace {

// A ROS 2 topic name on DDS: "rt" + the absolute name ("/camera/depth/image_rect_raw").
std::string ddsTopic(const std::string& ros_name) {
  return "rt" + (ros_name.front() == '/' ? ros_name : "/" + ros_name);
}

// Sensor-data QoS (rmw_qos_profile_sensor_data): best-effort, volatile, keep-last. A best-effort
// reader also matches reliable writers, so drivers that publish camera_info reliably are read too.
// XCDR1 as Humble writes it; the type hash as Iron and later announce it.
dds_qos_t* sensorQos(int depth, const std::string& ros_type) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const std::string user_data = ros2TypeHashUserData(ros_type);
  dds_qset_userdata(qos, user_data.data(), user_data.size());
  return qos;
}

bool sameInfo(const Ros2CameraInfo& a, const Ros2CameraInfo& b) {
  return a.frame_id == b.frame_id && a.width == b.width && a.height == b.height &&
         a.distortion_model == b.distortion_model && a.d == b.d && a.k == b.k && a.binning_x == b.binning_x &&
         a.binning_y == b.binning_y && a.roi_x == b.roi_x && a.roi_y == b.roi_y && a.roi_width == b.roi_width &&
         a.roi_height == b.roi_height;
}

}  // namespace

bool Ros2Camera::parseSpec(const std::string& spec, Ros2CameraOptions* options, std::string* error) {
  const std::string prefix = "ros2:";
  std::string topic = spec.rfind(prefix, 0) == 0 ? spec.substr(prefix.size()) : spec;
  auto fail = [&](const std::string& why) {
    if (error) *error = "camera \"" + spec + "\": " + why;
    return false;
  };
  if (topic.empty() || topic == "/") return fail("give the image topic after the colon, e.g. ros2:/camera/depth/image_rect_raw");
  for (char c : topic)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/'))
      return fail("a ROS 2 topic name has only letters, digits, '_' and '/'");
  if (topic.find("//") != std::string::npos || topic.back() == '/')
    return fail("a ROS 2 topic name has no empty parts");
  if (topic.front() != '/') topic = "/" + topic;
  options->image_topic = topic;
  options->info_topic = cameraInfoTopicFor(topic);
  std::string why;
  if (!DdsDomain::rosDomainFromEnvironment(&options->domain_id, &why)) return fail(why);
  return true;
}

std::unique_ptr<Ros2Camera> Ros2Camera::open(const Ros2CameraOptions& options, std::string* error) {
  std::unique_ptr<Ros2Camera> cam(new Ros2Camera(options));
  if (cam->options_.info_topic.empty()) cam->options_.info_topic = cameraInfoTopicFor(options.image_topic);
  cam->participant_ = DdsDomain::createParticipant(options.domain_id, &cam->domain_, error);
  if (cam->participant_ < 0) {
    cam->participant_ = 0;
    return nullptr;
  }
  auto fail = [&](const std::string& what, dds_return_t rc) -> std::unique_ptr<Ros2Camera> {
    if (error) *error = what + ": " + dds_strretcode(rc);
    return nullptr;  // the destructor deletes what was created
  };
  const std::string image_name = ddsTopic(cam->options_.image_topic);
  const std::string info_name = ddsTopic(cam->options_.info_topic);
  const dds_entity_t image_topic =
      dds_create_topic(cam->participant_, &sensor_msgs_msg_dds__Image__desc, image_name.c_str(), nullptr, nullptr);
  if (image_topic < 0) return fail("cannot create topic " + image_name, image_topic);
  const dds_entity_t info_topic = dds_create_topic(cam->participant_, &sensor_msgs_msg_dds__CameraInfo__desc,
                                                   info_name.c_str(), nullptr, nullptr);
  if (info_topic < 0) return fail("cannot create topic " + info_name, info_topic);
  // Depth 2 for images: the newest is taken, one more may arrive while a frame is converted.
  dds_qos_t* image_qos = sensorQos(2, "sensor_msgs/msg/Image");
  dds_qos_t* info_qos = sensorQos(1, "sensor_msgs/msg/CameraInfo");
  cam->image_reader_ = dds_create_reader(cam->participant_, image_topic, image_qos, nullptr);
  cam->info_reader_ = dds_create_reader(cam->participant_, info_topic, info_qos, nullptr);
  dds_delete_qos(image_qos);
  dds_delete_qos(info_qos);
  if (cam->image_reader_ < 0) return fail("cannot create the image reader", cam->image_reader_);
  if (cam->info_reader_ < 0) return fail("cannot create the camera_info reader", cam->info_reader_);
  dds_set_status_mask(cam->image_reader_, DDS_DATA_AVAILABLE_STATUS);
  dds_set_status_mask(cam->info_reader_, DDS_DATA_AVAILABLE_STATUS);
  cam->waitset_ = dds_create_waitset(cam->participant_);
  cam->wake_ = dds_create_guardcondition(cam->participant_);
  if (cam->waitset_ < 0) return fail("cannot create a waitset", cam->waitset_);
  if (cam->wake_ < 0) return fail("cannot create a guard condition", cam->wake_);
  dds_waitset_attach(cam->waitset_, cam->image_reader_, 0);
  dds_waitset_attach(cam->waitset_, cam->info_reader_, 0);
  dds_waitset_attach(cam->waitset_, cam->wake_, 0);
  cam->status_ = {SourceState::Stopped, {}};
  return cam;
}

Ros2Camera::~Ros2Camera() {
  stop();
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

std::string Ros2Camera::description() const {
  return "ROS 2 camera " + options_.image_topic + " (domain " + std::to_string(options_.domain_id) + ")";
}

Intrinsics Ros2Camera::intrinsics() const {
  std::lock_guard lock(mutex_);
  return intrinsics_;
}

SourceStatus Ros2Camera::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void Ros2Camera::setFrameListener(FrameListener listener) {
  std::lock_guard lock(mutex_);
  listener_ = std::move(listener);
}

void Ros2Camera::setStatus(SourceState state, const std::string& message) {
  std::lock_guard lock(mutex_);
  status_ = {state, message};
}

void Ros2Camera::start() {
  if (thread_.joinable()) return;
  stop_requested_ = false;
  have_image_ = false;
  waiting_for_info_ = false;
  setStatus(SourceState::Running, "waiting for images on " + options_.image_topic);
  thread_ = std::thread([this] { run(); });
}

void Ros2Camera::stop() {
  stop_requested_ = true;
  if (wake_ > 0) dds_set_guardcondition(wake_, true);
  if (thread_.joinable()) thread_.join();
  if (wake_ > 0) dds_set_guardcondition(wake_, false);
  std::lock_guard lock(mutex_);
  status_ = {SourceState::Stopped, {}};
}

void Ros2Camera::run() {
  const auto started = Clock::now();
  while (!stop_requested_) {
    dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(50));
    if (stop_requested_) break;
    const auto now = Clock::now();
    takeCameraInfo();
    takeImage(now);
    // A stream that stops: the engine halts on the frame age; the status says why.
    const double silent_s = std::chrono::duration<double>(now - (have_image_ ? last_image_ : started)).count();
    if (have_image_ && silent_s > options_.stale_after_s) {
      char text[200];
      std::snprintf(text, sizeof text, "stream stopped: no image on %s for %.1f s", options_.image_topic.c_str(),
                    silent_s);
      setStatus(SourceState::Error, text);
    }
  }
}

void Ros2Camera::takeCameraInfo() {
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  // Keep-last 1: this is the newest camera_info, if one came.
  while (dds_take(info_reader_, samples, info, 1, 1) > 0) {
    if (info[0].valid_data) {
      const Ros2CameraInfo c = ros2::cameraInfo(*static_cast<const sensor_msgs_msg_dds__CameraInfo_*>(samples[0]));
      // Drivers resend the same camera_info with every image; rebuilding the undistortion map
      // only on a change keeps the camera thread's work per frame small.
      if (!have_last_info_ || !sameInfo(c, last_info_)) {
        last_info_ = c;
        have_last_info_ = true;
        info_error_.clear();
        if (converter_.setCameraInfo(c, &info_error_)) {
          std::lock_guard lock(mutex_);
          intrinsics_ = converter_.intrinsics();
        }
      }
    }
    dds_return_loan(info_reader_, samples, 1);
  }
}

void Ros2Camera::takeImage(Clock::time_point now) {
  constexpr int kMax = 4;
  void* samples[kMax] = {};
  dds_sample_info_t infos[kMax];
  const dds_return_t n = dds_take(image_reader_, samples, infos, kMax, kMax);
  if (n <= 0) return;
  int newest = -1;
  for (int i = 0; i < n; ++i)
    if (infos[i].valid_data) newest = i;
  if (newest >= 0) {
    have_image_ = true;
    last_image_ = now;
    const Ros2ImageView view = ros2::imageView(*static_cast<const sensor_msgs_msg_dds__Image_*>(samples[newest]));
    std::string why;
    DepthFramePtr frame;
    if (!converter_.haveCameraInfo()) {
      if (!have_last_info_ && !waiting_for_info_) {
        waiting_for_info_ = true;
        first_image_without_info_ = now;
      }
      // Drivers publish camera_info next to each image; the first image may simply come first.
      const bool grace = !have_last_info_ &&
                         std::chrono::duration<double>(now - first_image_without_info_).count() < kInfoGrace_s;
      if (grace) {
        setStatus(SourceState::Running, "waiting for camera_info on " + options_.info_topic);
        dds_return_loan(image_reader_, samples, n);
        return;
      }
      why = have_last_info_ ? info_error_ + " (on " + options_.info_topic + ")"
                            : "images without camera_info: nothing on " + options_.info_topic;
    } else {
      frame = converter_.convert(view, now, frames_.load(std::memory_order_relaxed), &why);
    }
    if (!frame) {
      rejected_.fetch_add(1, std::memory_order_relaxed);
      setStatus(SourceState::Error, options_.image_topic + ": " + why + "; no frames");
    } else if (!paused_) {
      slot_.publish(frame);
      frames_.fetch_add(1, std::memory_order_relaxed);
      FrameListener listener;
      {
        std::lock_guard lock(mutex_);
        status_ = {SourceState::Running, {}};
        listener = listener_;
      }
      if (listener) listener(frame);
    }
  }
  dds_return_loan(image_reader_, samples, n);
}

}  // namespace bath
