#include "devices/camera.h"

#include <chrono>

namespace bath {

ThreadedCamera::~ThreadedCamera() { ThreadedCamera::stop(); }

void ThreadedCamera::start() {
  if (thread_.joinable()) return;
  stop_requested_ = false;
  {
    std::lock_guard lock(status_mutex_);
    status_ = {SourceState::Running, {}};
  }
  thread_ = std::thread([this] { run(); });
}

void ThreadedCamera::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(status_mutex_);
  if (status_.state == SourceState::Running || status_.state == SourceState::Paused)
    status_ = {SourceState::Stopped, {}};
}

void ThreadedCamera::setPaused(bool paused) {
  paused_ = paused;
  std::lock_guard lock(status_mutex_);
  if (status_.state == SourceState::Running && paused) status_.state = SourceState::Paused;
  if (status_.state == SourceState::Paused && !paused) status_.state = SourceState::Running;
}

SourceStatus ThreadedCamera::status() const {
  std::lock_guard lock(status_mutex_);
  return status_;
}

void ThreadedCamera::setError(const std::string& message) {
  std::lock_guard lock(status_mutex_);
  status_ = {SourceState::Error, message};
}

void ThreadedCamera::setEnded(const std::string& message) {
  std::lock_guard lock(status_mutex_);
  status_ = {SourceState::Ended, message};
}

void ThreadedCamera::setRunningMessage(const std::string& message) {
  std::lock_guard lock(status_mutex_);
  status_.message = message;
}

void ThreadedCamera::run() {
  using namespace std::chrono;
  const auto period = duration_cast<Clock::duration>(duration<double>(1.0 / rate_hz_));
  auto next = Clock::now();
  std::uint64_t sequence = 0;
  while (!stop_requested_) {
    if (!paused_) {
      DepthFramePtr frame = produce(sequence);
      if (!frame) return;  // ended or failed; status already says why
      slot_.publish(std::move(frame));
      ++sequence;
    }
    next += period;
    const auto now = Clock::now();
    if (next < now) next = now;  // never try to catch up with a burst
    std::this_thread::sleep_until(next);
  }
}

}  // namespace bath
