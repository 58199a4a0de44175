#include "devices/camera.h"

#include <chrono>

namespace bath {

ThreadedCamera::~ThreadedCamera() { ThreadedCamera::stop(); }

void ThreadedCamera::start() {
  if (thread_.joinable()) {
    const SourceState state = status().state;
    if (state != SourceState::Ended && state != SourceState::Error) return;  // already running
    thread_.join();  // a finished source starts again from its first frame
  }
  stop_requested_ = false;
  frames_produced_ = 0;
  {
    std::lock_guard lock(status_mutex_);
    status_ = {paused_ ? SourceState::Paused : SourceState::Running, {}};
  }
  thread_ = std::thread([this] { run(); });
}

void ThreadedCamera::stop() {
  {
    std::lock_guard lock(wake_mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(status_mutex_);
  if (status_.state == SourceState::Running || status_.state == SourceState::Paused)
    status_ = {SourceState::Stopped, {}};
}

void ThreadedCamera::setPaused(bool paused) {
  {
    std::lock_guard lock(wake_mutex_);
    paused_ = paused;
  }
  wake_.notify_all();
  std::lock_guard lock(status_mutex_);
  if (status_.state == SourceState::Running && paused) status_.state = SourceState::Paused;
  if (status_.state == SourceState::Paused && !paused) status_.state = SourceState::Running;
}

void ThreadedCamera::stepOnce() {
  {
    std::lock_guard lock(wake_mutex_);
    pending_steps_.fetch_add(1);
  }
  wake_.notify_all();
}

void ThreadedCamera::setPace(PlaybackPace pace, double speed_factor) {
  pace_ = pace;
  speed_factor_ = (speed_factor > 0.0 && std::isfinite(speed_factor)) ? speed_factor : 1.0;
  wake_.notify_all();
}

void ThreadedCamera::setFrameListener(FrameListener listener) {
  std::lock_guard lock(listener_mutex_);
  listener_ = std::move(listener);
}

SourceStatus ThreadedCamera::status() const {
  std::lock_guard lock(status_mutex_);
  return status_;
}

double ThreadedCamera::secondsAfter(std::uint64_t /*sequence*/) const { return 1.0 / rate_hz_; }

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
  auto next = Clock::now();
  std::uint64_t sequence = 0;
  while (!stop_requested_) {
    bool stepping = false;
    if (paused_) {
      int steps = pending_steps_.load();
      while (steps > 0 && !pending_steps_.compare_exchange_weak(steps, steps - 1)) {
      }
      stepping = steps > 0;
    } else {
      pending_steps_ = 0;  // a step asked for while running means nothing
    }
    if (!paused_ || stepping) {
      DepthFramePtr frame = produce(sequence);
      if (!frame) return;  // ended or failed; status already says why
      {
        // A frame finished after setPaused(true) returned is dropped: once paused, nothing new
        // appears (setPaused takes the same mutex).
        std::lock_guard lock(wake_mutex_);
        if (paused_ && !stepping) continue;
        slot_.publish(frame);
      }
      frames_produced_.fetch_add(1, std::memory_order_relaxed);
      {
        std::lock_guard lock(listener_mutex_);
        if (listener_) listener_(frame);
      }
      const double wait_s = secondsAfter(sequence);
      ++sequence;
      if (pace_ == PlaybackPace::AsFastAsPossible) {
        next = Clock::now();
        continue;
      }
      next += duration_cast<Clock::duration>(duration<double>(wait_s / speed_factor_));
      const auto now = Clock::now();
      if (next < now) next = now;  // never try to catch up with a burst
    } else {
      next = Clock::now() + milliseconds(50);  // paused: wake for steps, unpause or stop
    }
    std::unique_lock lock(wake_mutex_);
    wake_.wait_until(lock, next, [this] {
      return stop_requested_.load() || (paused_.load() && pending_steps_.load() > 0);
    });
  }
}

}  // namespace bath
