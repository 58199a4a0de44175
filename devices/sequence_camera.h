// Plays a recorded FrameSequence as a camera: at the recorded rate (or a multiple) or as fast as
// possible, once or looping, with pause and single-step from ThreadedCamera.
#pragma once

#include "devices/camera.h"
#include "devices/frame_sequence.h"

namespace bath {

class SequenceCamera final : public ThreadedCamera {
 public:
  // rate_hz paces sequences that carry no capture times.
  SequenceCamera(std::unique_ptr<FrameSequence> sequence, const CameraOptions& options);
  ~SequenceCamera() override;
  std::string description() const override { return sequence_->description(); }
  Intrinsics intrinsics() const override { return sequence_->intrinsics(); }
  const FrameSequence& sequence() const { return *sequence_; }

 protected:
  DepthFramePtr produce(std::uint64_t sequence) override;
  double secondsAfter(std::uint64_t sequence) const override;

 private:
  std::unique_ptr<FrameSequence> sequence_;
  LoopMode loop_;
  double rate_hz_;
};

}  // namespace bath
