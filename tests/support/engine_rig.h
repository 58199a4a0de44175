// Test doubles and a rig for driving the engine cycle by hand: a straight-line MotionSource, a
// plane SurfaceMapper with switchable faults, a hand-cranked frame source, and the simulated arm.
#pragma once

#include "devices/simulated_arm.h"
#include "engine/engine.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace bath::test {

// Moves q from (0.2, 0.5) to (0.8, 0.5) at a fixed canonical rate; heading +x.
class StraightLineMotion final : public MotionSource {
 public:
  explicit StraightLineMotion(double rate_units_s) : rate_(rate_units_s) {}
  void reset() override { x_ = 0.2; }
  void hold() override {}
  MotionSample step(const MotionStepInput& in) override {
    x_ = std::min(0.8, x_ + rate_ * in.dt_s);
    return current();
  }
  MotionSample current() const override {
    MotionSample s;
    s.point = {x_, 0.5};
    s.tangent = {1.0, 0.0};
    s.progress = (x_ - 0.2) / 0.6;
    s.status = x_ >= 0.8 ? MotionStatus::Finished : MotionStatus::Moving;
    return s;
  }
  std::vector<Eigen::Vector2d> preview(int n) const override {
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i < n; ++i) p.emplace_back(x_ + (0.8 - x_) * i / std::max(1, n - 1), 0.5);
    return p;
  }

 private:
  double rate_;
  double x_ = 0.2;
};

enum class MapperFault { None = 0, RegionLost, TooFewPixels, NaN, NonOrthonormal, Jump, OutsideWorkspace };

// A 0.4 m x 0.4 m plane facing the camera at z = 1 m; canonical (x, y) -> ((x-0.5)*0.4, (y-0.5)*0.4).
class PlaneMapper final : public SurfaceMapper {
 public:
  MapResult update(const DepthFramePtr&) override {
    if (fault == MapperFault::RegionLost) return {MapStatus::RegionLost, "test: region lost"};
    return {MapStatus::Ok, {}};
  }
  MappedPose map(const Eigen::Vector2d& q, const Eigen::Vector2d& t, double standoff_m) const override {
    MappedPose out;
    if (fault == MapperFault::RegionLost) {
      out.status = MapStatus::RegionLost;
      out.reason = "test: region lost";
      return out;
    }
    if (fault == MapperFault::TooFewPixels) {
      out.status = MapStatus::TooFewPixels;
      out.reason = "test: window has 3 valid pixels";
      return out;
    }
    out.status = MapStatus::Ok;
    out.pose = poseAt(q, t, standoff_m);
    if (fault == MapperFault::NaN) out.pose.position.y() = std::numeric_limits<double>::quiet_NaN();
    if (fault == MapperFault::NonOrthonormal) out.pose.orientation.coeffs() *= 1.01;
    if (fault == MapperFault::Jump) out.pose.position.x() += 0.2;
    if (fault == MapperFault::OutsideWorkspace) out.pose.position.z() = 5.0;
    return out;
  }
  double metresPerUnit() const override { return 0.4; }

  static Pose poseAt(const Eigen::Vector2d& q, const Eigen::Vector2d& t, double standoff_m) {
    Pose p;
    const Eigen::Vector3d normal(0.0, 0.0, -1.0);
    p.position = Eigen::Vector3d((q.x() - 0.5) * 0.4, (q.y() - 0.5) * 0.4, 1.0) + standoff_m * normal;
    p.orientation = Eigen::Quaterniond(toolFrame(normal, Eigen::Vector3d(t.x(), t.y(), 0.0)));
    return p;
  }

  MapperFault fault = MapperFault::None;
};

inline Routine testRoutine(double standoff_m = 0.2, const std::string& region = "back") {
  Routine r;
  r.path_name = "straight";
  r.path = CanonicalPath("straight", {{0.2, 0.5}, {0.8, 0.5}});
  r.standoff_m = standoff_m;
  r.region = region;
  return r;
}

// Drives an engine with synthetic time: a 100 Hz cycle and a 30 Hz camera that can be frozen.
class EngineRig {
 public:
  explicit EngineRig(double rate_units_s = 0.125, const std::string& region = "back", SafetyConfig safety = {})
      : arm_(armConfig()) {
    std::string error;
    arm_.start(&error);
    auto mapper = std::make_unique<PlaneMapper>();
    mapper_ = mapper.get();
    EngineConfig config;
    config.safety = safety;
    engine_ = std::make_unique<Engine>(
        config, [this] { return frame_; }, std::move(mapper), &arm_,
        [rate_units_s](const Routine&) { return std::make_unique<StraightLineMotion>(rate_units_s); });
    engine_->loadRoutine(testRoutine(0.2, region));
    engine_->start();
  }

  static SimulatedArmConfig armConfig() {
    SimulatedArmConfig c;
    c.initial_pose = PlaneMapper::poseAt({0.2, 0.5}, {1.0, 0.0}, 0.2);
    return c;
  }

  // One 10 ms cycle; a new frame every 1/30 s unless frozen.
  void cycle() {
    now_ += std::chrono::milliseconds(10);
    if (!frozen_ && now_ - last_frame_ >= std::chrono::microseconds(33333)) {
      auto f = std::make_shared<DepthFrame>();
      f->intrinsics = {8, 8, 5.0, 5.0, 4.0, 4.0};
      f->depth_m.assign(64, 1.0f);
      f->stamp = now_;
      f->sequence = ++sequence_;
      frame_ = f;
      last_frame_ = now_;
    }
    engine_->runCycle(now_);
  }
  // Time passes without a cycle (the engine thread was not scheduled).
  void skip(std::chrono::milliseconds gap) { now_ += gap; }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds * 100.0));
    for (int i = 0; i < n; ++i) cycle();
  }
  double commandedSpeed() const {
    const ArmCommand c = arm_.lastCommand();
    return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
  }
  double elapsed(Clock::time_point since) const { return std::chrono::duration<double>(now_ - since).count(); }

  // Runs until the arm's commanded velocity is exactly zero, expects that within `within_s`,
  // then expects it to stay exactly zero for `hold_s`.
  void expectHaltWithin(double within_s, double hold_s = 2.0) {
    const auto start = now_;
    while (commandedSpeed() != 0.0 && elapsed(start) <= within_s + 1.0) cycle();
    EXPECT_EQ(commandedSpeed(), 0.0) << "commanded velocity never reached zero";
    EXPECT_LE(elapsed(start), within_s + 1e-9) << "halt took " << elapsed(start) << " s";
    const auto held = now_;
    double worst = 0.0;
    while (elapsed(held) < hold_s) {
      cycle();
      worst = std::max(worst, commandedSpeed());
    }
    EXPECT_EQ(worst, 0.0) << "the arm moved again while halted";
  }

  EngineSnapshot snap() {
    EngineSnapshot s;
    engine_->snapshot(&s);
    return s;
  }

  Engine& engine() { return *engine_; }
  SimulatedArm& arm() { return arm_; }
  PlaneMapper& mapper() { return *mapper_; }
  void freezeCamera(bool frozen) { frozen_ = frozen; }
  Clock::time_point now() const { return now_; }

 private:
  SimulatedArm arm_;
  PlaneMapper* mapper_ = nullptr;
  std::unique_ptr<Engine> engine_;
  DepthFramePtr frame_;
  Clock::time_point now_ = Clock::time_point{} + std::chrono::hours(1);
  Clock::time_point last_frame_{};
  std::uint64_t sequence_ = 0;
  bool frozen_ = false;
};

}  // namespace bath::test
