#include "widgets/robot_system.h"

#include "engine/engine_factory.h"
#if BATH_HAVE_DDS
#include "devices/dds/dds_domain.h"
#include "devices/dds/ros2_plan_publisher.h"
#else
namespace bath {
class Ros2PlanPublisher {};  // no DDS in this build: never made
}  // namespace bath
#endif

namespace bath {
namespace {

// Long enough for a slow repaint or a language change on a software-rendered screen, short
// enough that a carer's press during a freeze is not left waiting.
constexpr double kOperatorTimeout_s = 1.0;

std::unique_ptr<Arm> openArm(const std::string& spec, Camera* camera, std::string* error) {
  ArmOptions options;
  options.surface = [camera] { return camera ? camera->latest() : nullptr; };
  options.initial_pose.position = Eigen::Vector3d(0.0, 0.0, 0.5);
  auto arm = makeArm(spec, options, error);
  if (arm && !arm->start(error)) arm.reset();
  return arm;
}

}  // namespace

RobotSystem::RobotSystem(const std::string& camera_spec, const std::string& arm_spec)
    : camera_spec_(camera_spec), arm_spec_(arm_spec), recorder_(std::make_unique<SessionRecorder>()) {
  std::string error;
  if (!recorder_->openStore(defaultSessionDbPath(), &error)) sessions_problem_ = error;
  camera_ = makeCamera(camera_spec, &error);
  if (!camera_) problem_ = "camera: " + error;
  if (camera_) camera_->start();
  if (!arm_spec.empty()) {
    arm_ = openArm(arm_spec, camera_.get(), &error);
    if (!arm_) problem_ += (problem_.empty() ? "" : "; ") + std::string("arm: ") + error;
  }
  rebuildEngine();
  reopenPlanPublisher();
}

RobotSystem::~RobotSystem() {
  plan_.reset();
  if (engine_) {
    engine_->stop();
    engine_->stopThread();
  }
  engine_.reset();
  if (arm_) arm_->stop();
  if (camera_) camera_->stop();
}

bool RobotSystem::idle() const {
  const EngineState s = engine_->state();
  return s != EngineState::Running && s != EngineState::Halting;
}

void RobotSystem::rebuildEngine() {
  if (engine_) {
    engine_->stop();
    engine_->stopThread();
  }
  if (!camera_ || !arm_) {
    engine_ = std::make_unique<Engine>();  // no devices: the stop latch and commands still work
    return;
  }
  EngineConfig config;
  config.camera_rate_hz = camera_->nominalRateHz();
  // The carer's screen watches this engine: if it stops answering for this long, Stop could not
  // be pressed, so the arm halts (latched until a new Start).
  config.safety.operator_timeout_s = kOperatorTimeout_s;
  Camera* cam = camera_.get();
  engine_ = makeMethodEngine(config, [cam] { return cam->latest(); }, arm_.get());
  engine_->setRecordSink(recorder_->sink());
  engine_->startThread();
}

bool RobotSystem::setCamera(const std::string& spec, std::string* error) {
  if (!idle()) {
    if (error) *error = "the arm is moving: stop it before changing the camera";
    return false;
  }
  auto camera = makeCamera(spec, camera_options_, error);
  if (!camera) return false;
  if (engine_) {
    engine_->stop();
    engine_->stopThread();
  }
  plan_.reset();  // it reads the old camera's frames
  if (camera_) camera_->stop();
  camera_ = std::move(camera);
  camera_->start();
  camera_spec_ = spec;
  // The simulated arm's range finder looks into the camera's frames: reopen it on the new camera.
  if (arm_) {
    arm_->stop();
    std::string arm_error;
    arm_ = openArm(arm_spec_, camera_.get(), &arm_error);
    problem_ = arm_ ? std::string() : "arm: " + arm_error;
  } else {
    problem_.clear();
  }
  rebuildEngine();
  reopenPlanPublisher();
  return true;
}

bool RobotSystem::setArm(const std::string& spec, std::string* error) {
  if (!idle()) {
    if (error) *error = "the arm is moving: stop it before changing the arm";
    return false;
  }
  auto arm = openArm(spec, camera_.get(), error);
  if (!arm) return false;
  if (engine_) {
    engine_->stop();
    engine_->stopThread();
  }
  if (arm_) arm_->stop();
  arm_ = std::move(arm);
  arm_spec_ = spec;
  problem_ = camera_ ? std::string() : problem_;
  rebuildEngine();
  reopenPlanPublisher();
  return true;
}

bool RobotSystem::planPublishedByItself() const {
  return camera_spec_.rfind("ros2:", 0) == 0 || arm_spec_ == "dds";
}

bool RobotSystem::setPublishPlan(bool on, std::string* error) {
  plan_wanted_ = on;
  reopenPlanPublisher();
  if (!plan_problem_.empty() && error) *error = plan_problem_;
  return plan_problem_.empty();
}

void RobotSystem::offerPlan(const EngineSnapshot& snapshot, const std::string& region_spec) {
#if BATH_HAVE_DDS
  if (!plan_) return;
  plan_->setRegionSpec(region_spec);
  std::lock_guard lock(plan_mutex_);
  plan_snapshot_ = snapshot;
  plan_ready_ = true;
#else
  (void)snapshot;
  (void)region_spec;
#endif
}

// Opened with the devices: the camera's frames give the region and the transform's child frame.
// Opening creates a DDS participant (no waiting on peers); publishing is on the publisher's thread.
void RobotSystem::reopenPlanPublisher() {
  plan_.reset();
  plan_problem_.clear();
  {
    std::lock_guard lock(plan_mutex_);
    plan_ready_ = false;
  }
  if (!plan_wanted_ && !planPublishedByItself()) return;
#if BATH_HAVE_DDS
  Ros2PlanOptions options;
  if (!DdsDomain::rosDomainFromEnvironment(&options.domain_id, &plan_problem_)) return;
  Camera* cam = camera_.get();
  std::string error;
  plan_ = Ros2PlanPublisher::open(
      options,
      [this](EngineSnapshot* out) {
        std::lock_guard lock(plan_mutex_);
        if (plan_ready_) *out = plan_snapshot_;
        return plan_ready_;
      },
      &error, [cam] { return cam ? cam->latest() : nullptr; });
  if (!plan_) {
    plan_problem_ = error;
    return;
  }
  plan_->start();
#else
  plan_problem_ = "this build has no ROS 2 / DDS support";
#endif
}

}  // namespace bath
