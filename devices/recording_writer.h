// Writes the product's own recording format (docs/recording-format.md): a folder with
// manifest.txt and one raw little-endian float32 depth file per frame — lossless, NaN kept —
// with capture times, source sequence numbers and the ground-truth object pose when known.
#pragma once

#include "engine/depth_frame.h"

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

namespace bath {

inline constexpr const char* kRecordingManifest = "manifest.txt";
inline constexpr const char* kRecordingMagic = "bathassist-recording";

// Synchronous; Recorder runs one on its own thread.
class RecordingWriter {
 public:
  // Creates DIR (and parents) and its manifest. Null and *error when it cannot.
  static std::unique_ptr<RecordingWriter> create(const std::string& dir, const std::string& source_description,
                                                 std::string* error);
  ~RecordingWriter();
  // Appends one frame; every frame must have the first frame's size and intrinsics.
  bool write(const DepthFrame& frame, std::string* error);
  // Records how many frames the source offered that were not written, and closes the manifest.
  bool finish(std::uint64_t dropped_frames, std::string* error);
  std::size_t framesWritten() const { return frames_written_; }
  const std::string& dir() const { return dir_; }

 private:
  RecordingWriter() = default;
  std::string dir_;
  std::string description_;
  std::ofstream manifest_;
  bool header_written_ = false;
  bool finished_ = false;
  Intrinsics intrinsics_;
  Clock::time_point first_stamp_{};
  std::size_t frames_written_ = 0;
};

}  // namespace bath
