// Records any camera to the own format on a writer thread: the camera hands each frame over
// without waiting (a bounded queue); when the queue is full the frame is dropped and counted.
#pragma once

#include "devices/camera.h"
#include "devices/recording_writer.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace bath {

class Recorder {
 public:
  // queue_capacity: frames buffered between the camera and the disk (about 0.9 MB each at 512×424).
  explicit Recorder(std::unique_ptr<RecordingWriter> writer, std::size_t queue_capacity = 16);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Never blocks on the disk: queues the frame, or drops and counts it when the queue is full.
  void offer(const DepthFramePtr& frame);
  // A listener to give Camera::setFrameListener. The recorder must outlive the registration.
  FrameListener listener() {
    return [this](const DepthFramePtr& f) { offer(f); };
  }
  // Writes what is queued, stops the thread and closes the manifest (with the dropped count).
  // Returns false with *error when any write failed. Idempotent.
  bool finish(std::string* error);

  std::uint64_t offered() const;
  std::uint64_t written() const;
  std::uint64_t dropped() const;
  // The first write error, empty when none.
  std::string error() const;

 private:
  void run();

  std::unique_ptr<RecordingWriter> writer_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<DepthFramePtr> queue_;
  bool closing_ = false;
  bool finished_ = false;
  std::uint64_t offered_ = 0;
  std::uint64_t written_ = 0;
  std::uint64_t dropped_ = 0;
  std::string error_;
  std::thread thread_;
};

}  // namespace bath
