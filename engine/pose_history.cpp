#include "engine/pose_history.h"

#include <algorithm>
#include <chrono>

namespace bath {

PoseHistory::PoseHistory(std::size_t capacity) : ring_(std::max<std::size_t>(2, capacity)) {}

const PoseHistory::Sample& PoseHistory::sample(std::size_t i) const {
  return ring_[(next_ + ring_.size() - size_ + i) % ring_.size()];
}

bool PoseHistory::push(Clock::time_point stamp, const Pose& pose) {
  if (!pose.isFinite()) return false;
  if (size_ > 0 && stamp < sample(size_ - 1).stamp) return false;
  ring_[next_] = Sample{stamp, pose};
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
  return true;
}

PoseAtStamp PoseHistory::at(Clock::time_point stamp) const {
  PoseAtStamp out;
  if (size_ == 0) return out;
  const Sample& newest = sample(size_ - 1);
  if (stamp >= newest.stamp) {
    out.status = stamp == newest.stamp ? PoseLookup::Interpolated : PoseLookup::Extrapolated;
    out.pose = newest.pose;
    out.lag_s = std::chrono::duration<double>(stamp - newest.stamp).count();
    return out;
  }
  if (stamp < sample(0).stamp) {
    out.status = PoseLookup::TooOld;
    out.pose = sample(0).pose;
    out.lag_s = std::chrono::duration<double>(sample(0).stamp - stamp).count();
    return out;
  }
  // Binary search for the first sample newer than the stamp; the one before it is at or before.
  std::size_t lo = 0, hi = size_ - 1;  // sample(lo) <= stamp < sample(hi)
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (sample(mid).stamp <= stamp ? lo : hi) = mid;
  }
  const Sample& a = sample(lo);
  const Sample& b = sample(hi);
  const double span = std::chrono::duration<double>(b.stamp - a.stamp).count();
  const double f = span > 0.0 ? std::chrono::duration<double>(stamp - a.stamp).count() / span : 0.0;
  out.status = PoseLookup::Interpolated;
  out.pose.position = (1.0 - f) * a.pose.position + f * b.pose.position;
  out.pose.orientation = a.pose.orientation.slerp(f, b.pose.orientation).normalized();
  return out;
}

}  // namespace bath
