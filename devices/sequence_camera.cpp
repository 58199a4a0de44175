#include "devices/sequence_camera.h"

namespace bath {

SequenceCamera::SequenceCamera(std::unique_ptr<FrameSequence> sequence, const CameraOptions& options)
    : ThreadedCamera(options.rate_hz, options.pace),
      sequence_(std::move(sequence)),
      loop_(options.loop),
      rate_hz_(options.rate_hz > 0.0 ? options.rate_hz : 30.0) {}

SequenceCamera::~SequenceCamera() { stop(); }

DepthFramePtr SequenceCamera::produce(std::uint64_t sequence) {
  const std::size_t n = sequence_->size();
  if (loop_ == LoopMode::Once && sequence >= n) {
    setEnded("end of " + sequence_->description() + " (" + std::to_string(n) + " frames)");
    return nullptr;
  }
  const std::size_t index = static_cast<std::size_t>(sequence % n);
  std::string error;
  std::shared_ptr<DepthFrame> frame = sequence_->read(index, &error);
  if (!frame) {
    setError(error);
    return nullptr;
  }
  // The consumer sees one increasing sequence number across loops, and a fresh monotonic stamp.
  frame->sequence = sequence;
  frame->stamp = Clock::now();
  setRunningMessage("frame " + std::to_string(index + 1) + " of " + std::to_string(n));
  return frame;
}

double SequenceCamera::secondsAfter(std::uint64_t sequence) const {
  const std::size_t n = sequence_->size();
  const std::size_t index = static_cast<std::size_t>(sequence % n);
  if (index + 1 < n) {
    const auto t0 = sequence_->recordedTime_s(index);
    const auto t1 = sequence_->recordedTime_s(index + 1);
    if (t0 && t1 && *t1 >= *t0 && *t1 - *t0 < 10.0) return *t1 - *t0;
  }
  return 1.0 / rate_hz_;
}

}  // namespace bath
