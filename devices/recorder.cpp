#include "devices/recorder.h"

namespace bath {

Recorder::Recorder(std::unique_ptr<RecordingWriter> writer, std::size_t queue_capacity)
    : writer_(std::move(writer)), capacity_(queue_capacity > 0 ? queue_capacity : 1) {
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() { finish(nullptr); }

void Recorder::offer(const DepthFramePtr& frame) {
  if (!frame) return;
  {
    std::lock_guard lock(mutex_);
    ++offered_;
    // After a write error nothing more reaches the disk: count it as dropped, never silently lost.
    if (closing_ || queue_.size() >= capacity_ || !error_.empty()) {
      ++dropped_;
      return;
    }
    queue_.push_back(frame);
  }
  wake_.notify_one();
}

void Recorder::run() {
  for (;;) {
    DepthFramePtr frame;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    std::string error;
    const bool ok = writer_->write(*frame, &error);  // disk I/O outside the lock
    std::lock_guard lock(mutex_);
    if (ok) {
      ++written_;
    } else {
      ++dropped_;
      if (error_.empty()) error_ = error;
    }
  }
}

bool Recorder::finish(std::string* error) {
  {
    std::lock_guard lock(mutex_);
    if (finished_) {
      if (error && !error_.empty()) *error = error_;
      return error_.empty();
    }
    finished_ = true;
    closing_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  std::uint64_t dropped = 0;
  {
    std::lock_guard lock(mutex_);  // the camera may still be offering (and counting) frames
    dropped = dropped_;
  }
  std::string close_error;
  const bool closed = writer_->finish(dropped, &close_error);
  std::lock_guard lock(mutex_);
  if (!closed && error_.empty()) error_ = close_error;
  if (error && !error_.empty()) *error = error_;
  return error_.empty();
}

std::uint64_t Recorder::offered() const {
  std::lock_guard lock(mutex_);
  return offered_;
}
std::uint64_t Recorder::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}
std::uint64_t Recorder::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}
std::string Recorder::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace bath
