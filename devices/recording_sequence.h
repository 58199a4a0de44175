// Reads the product's own recording format (docs/recording-format.md) back as a frame sequence.
#pragma once

#include "devices/frame_sequence.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace bath {

class RecordingSequence final : public FrameSequence {
 public:
  static std::unique_ptr<RecordingSequence> open(const std::string& dir, std::string* error);
  // The same from the manifest's text in memory (fuzzing); frames are then read from `dir`.
  static std::unique_ptr<RecordingSequence> parseManifest(const std::string& text, const std::string& dir,
                                                          std::string* error);
  static bool looksLike(const std::string& dir);

  std::string description() const override;
  std::size_t size() const override { return frames_.size(); }
  Intrinsics intrinsics() const override { return intrinsics_; }
  // The frame keeps its recorded sequence number; the recorded object pose becomes its truth.
  std::shared_ptr<DepthFrame> read(std::size_t index, std::string* error) const override;
  std::optional<double> recordedTime_s(std::size_t index) const override;
  // Frames the recorder reported as dropped (the manifest's "dropped" line).
  std::uint64_t droppedFrames() const { return dropped_; }
  // False when the manifest has no "end" line (the recorder did not finish).
  bool complete() const { return complete_; }
  const std::string& sourceDescription() const { return source_; }

 private:
  struct Entry {
    std::uint64_t sequence = 0;
    std::int64_t time_ns = 0;
    std::string file;
    std::optional<Eigen::Isometry3d> pose;
  };
  std::string dir_;
  std::string source_;
  Intrinsics intrinsics_;
  std::vector<Entry> frames_;
  std::uint64_t dropped_ = 0;
  bool complete_ = false;
};

}  // namespace bath
