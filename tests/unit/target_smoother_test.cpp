// The target smoother (engine/target_smoother.h): it keeps a still but noisy target as steady as
// the first-order filter it replaced did, follows a steadily turning or moving surface without that
// filter's lag of one time constant, passes jumps through and limits its turn rate.
#include "engine/target_smoother.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace bath {
namespace {

constexpr double kStandoff = 0.2;
constexpr double kTau = 0.1;        // what the method engine uses (engine/engine_factory.cpp)
constexpr double kDt = 0.01;        // 100 Hz engine
constexpr double kCamera = 1.0 / 30.0;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

MappedPose target(const Eigen::Vector3d& surface, const Eigen::Quaterniond& q) {
  MappedPose m;
  m.status = MapStatus::Ok;
  m.pose.orientation = q.normalized();
  m.pose.position = surface - kStandoff * m.pose.rotation().col(2);
  return m;
}

// The filter before the second-order one: first order on the surface point and the orientation
// (slerp), the same turn-rate limit. The yardstick for the noise test.
struct FirstOrder {
  bool have = false;
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  MappedPose filter(const MappedPose& raw) {
    const Eigen::Vector3d s = raw.pose.position + kStandoff * raw.pose.rotation().col(2);
    if (!have) {
      have = true;
      surface = s;
      q = raw.pose.orientation;
      return raw;
    }
    const double alpha = 1.0 - std::exp(-kDt / kTau);
    surface += alpha * (s - surface);
    const double turn = raw.pose.orientation.angularDistance(q);
    if (turn > 1e-12) q = q.slerp(std::min(1.0, std::min(alpha * turn, 2.0 * kDt) / turn), raw.pose.orientation);
    return target(surface, q);
  }
};

TEST(TargetSmoother, StillNoisyTargetIsAsSteadyAsTheFirstOrderFilter) {
  // The fitter's normal wobbling by 3 degrees (each axis) from camera frame to frame.
  std::mt19937 rng(7);
  std::normal_distribution<double> wobble(0.0, 3.0 * kDeg);
  const Eigen::Vector3d surface(0.0, 0.0, 0.6);
  TargetSmoother smoother({kTau});
  FirstOrder old;
  MappedPose raw = target(surface, Eigen::Quaterniond::Identity());
  double err_new = 0, err_old = 0, step_new = 0, step_old = 0;
  Eigen::Vector3d last_new = Eigen::Vector3d::Zero(), last_old = Eigen::Vector3d::Zero();
  int n = 0;
  for (int c = 0; c < 20000; ++c) {
    if (c % 3 == 0)  // about 30 Hz
      raw = target(surface, Eigen::Quaterniond(Eigen::AngleAxisd(wobble(rng), Eigen::Vector3d::UnitX()) *
                                               Eigen::AngleAxisd(wobble(rng), Eigen::Vector3d::UnitY())));
    const MappedPose a = smoother.filter(raw, kStandoff, kDt);
    const MappedPose b = old.filter(raw);
    if (c > 100) {
      const double ea = a.pose.orientation.angularDistance(Eigen::Quaterniond::Identity());
      const double eb = b.pose.orientation.angularDistance(Eigen::Quaterniond::Identity());
      err_new += ea * ea;
      err_old += eb * eb;
      step_new += (a.pose.position - last_new).squaredNorm();
      step_old += (b.pose.position - last_old).squaredNorm();
      ++n;
    }
    last_new = a.pose.position;
    last_old = b.pose.position;
  }
  const double rms_new = std::sqrt(err_new / n) / kDeg, rms_old = std::sqrt(err_old / n) / kDeg;
  const double jitter_new = std::sqrt(step_new / n) * 1000.0, jitter_old = std::sqrt(step_old / n) * 1000.0;
  RecordProperty("orientation_rms_deg_new", std::to_string(rms_new));
  RecordProperty("orientation_rms_deg_old", std::to_string(rms_old));
  std::printf("still noisy target: orientation rms %.3f deg (first order %.3f), tool step rms %.3f mm (first order %.3f)\n",
              rms_new, rms_old, jitter_new, jitter_old);
  EXPECT_LT(rms_new, 1.1 * rms_old);
  EXPECT_LT(jitter_new, 1.1 * jitter_old);
  EXPECT_LT(rms_new, 0.5 * std::sqrt(2.0) * 3.0);  // well below the raw wobble
}

TEST(TargetSmoother, SteadilyTurningTargetIsFollowedWithoutLag) {
  // The moving box's peak rate, 4.7 deg/s, about the normal (yaw) and about y; frames at 30 Hz.
  const double rate = 4.7 * kDeg;
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, 1.0, 1.0).normalized();
  const Eigen::Vector3d surface(0.0, 0.0, 0.6);
  for (const double lead : {0.0, 0.05}) {
    TargetSmoother smoother({kTau});
    double worst = 0.0;
    for (int c = 0; c < 400; ++c) {
      const double t = c * kDt;
      const double frame_t = std::floor(t / kCamera + 1e-9) * kCamera;
      const MappedPose raw = target(surface, Eigen::Quaterniond(Eigen::AngleAxisd(rate * frame_t, axis)));
      const MappedPose out = smoother.filter(raw, kStandoff, kDt, lead);
      if (t < 2.0) continue;
      // Against the target as it is now plus the lead: a first-order filter is tau * rate = 0.47 deg
      // behind; what remains here is the camera's hold of a frame (half a frame on average).
      const Eigen::Quaterniond now(Eigen::AngleAxisd(rate * (t + lead), axis));
      worst = std::max(worst, out.pose.orientation.angularDistance(now) / kDeg);
    }
    EXPECT_LT(worst, 0.2) << "lead " << lead;
  }
}

TEST(TargetSmoother, SteadilyMovingSurfacePointIsFollowedWithoutLag) {
  // The plan moving the point along the skin at 0.1 m/s: a first-order filter trails by 1 cm.
  TargetSmoother smoother({kTau});
  double worst = 0.0;
  for (int c = 0; c < 400; ++c) {
    const double t = c * kDt;
    const Eigen::Vector3d s(0.1 * t, 0.0, 0.6);
    const MappedPose out = smoother.filter(target(s, Eigen::Quaterniond::Identity()), kStandoff, kDt);
    if (t >= 2.0) worst = std::max(worst, (out.pose.position - target(s, Eigen::Quaterniond::Identity()).pose.position).norm());
  }
  EXPECT_LT(worst, 0.5e-3);
}

TEST(TargetSmoother, JumpsPassThroughAndForgetTheVelocity) {
  TargetSmoother smoother({kTau});
  for (int c = 0; c < 200; ++c)
    smoother.filter(target(Eigen::Vector3d(0.1 * c * kDt, 0.0, 0.6), Eigen::Quaterniond::Identity()), kStandoff, kDt);
  const MappedPose jump = target(Eigen::Vector3d(0.5, 0.0, 0.6), Eigen::Quaterniond::Identity());
  const MappedPose out = smoother.filter(jump, kStandoff, kDt);
  EXPECT_LT((out.pose.position - jump.pose.position).norm(), 1e-12);
  // A still target after the jump: no drift along the velocity the moving target had.
  MappedPose still = out;
  for (int c = 0; c < 100; ++c) still = smoother.filter(jump, kStandoff, kDt, 0.1);
  EXPECT_LT((still.pose.position - jump.pose.position).norm(), 1e-9);
}

TEST(TargetSmoother, TurnsNoFasterThanItsLimit) {
  TargetSmoother smoother({kTau});
  const Eigen::Vector3d s(0.0, 0.0, 0.6);
  Eigen::Quaterniond last = smoother.filter(target(s, Eigen::Quaterniond::Identity()), kStandoff, kDt).pose.orientation;
  const MappedPose turned = target(s, Eigen::Quaterniond(Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX())));
  for (int c = 0; c < 200; ++c) {
    const Eigen::Quaterniond q = smoother.filter(turned, kStandoff, kDt).pose.orientation;
    EXPECT_LE(q.angularDistance(last), 2.0 * kDt + 1e-9) << "cycle " << c;
    last = q;
  }
  EXPECT_LT(last.angularDistance(turned.pose.orientation), 0.02);
}

TEST(TargetSmoother, InvalidTargetsAndAZeroTimeConstantPassUnchanged) {
  TargetSmoother smoother({kTau});
  MappedPose bad;
  bad.status = MapStatus::TooFewPixels;
  bad.pose.position = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(smoother.filter(bad, kStandoff, kDt).pose.position, bad.pose.position);
  EXPECT_FALSE(smoother.filter(bad, kStandoff, kDt).ok());
  TargetSmoother off;
  const MappedPose t = target(Eigen::Vector3d(0.0, 0.0, 0.6), Eigen::Quaterniond::Identity());
  off.filter(t, kStandoff, kDt);
  const MappedPose moved = target(Eigen::Vector3d(0.01, 0.0, 0.6), Eigen::Quaterniond::Identity());
  EXPECT_EQ(off.filter(moved, kStandoff, kDt, 0.1).pose.position, moved.pose.position);
}

}  // namespace
}  // namespace bath
