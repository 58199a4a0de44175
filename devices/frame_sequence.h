// A finite, random-access sequence of recorded depth frames (files on disk), whatever the format;
// SequenceCamera plays one back.
#pragma once

#include "engine/depth_frame.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

namespace bath {

class FrameSequence {
 public:
  virtual ~FrameSequence() = default;
  virtual std::string description() const = 0;
  virtual std::size_t size() const = 0;
  // Intrinsics of the first frame (what the camera announces before playing).
  virtual Intrinsics intrinsics() const = 0;
  // Reads frame `index`; sequence = index unless the format records one, stamp left at zero.
  // Null and a one-line *error naming the file when it is missing, truncated or has no depth.
  virtual std::shared_ptr<DepthFrame> read(std::size_t index, std::string* error) const = 0;
  // Seconds since the first frame, when the format records capture times.
  virtual std::optional<double> recordedTime_s(std::size_t index) const = 0;
};

// Opens a folder (format detected: own recording, PCL ImageGrabber TIFF, PNG + FileStorage
// calibration, PCD files) or a single .pcd file. Null and *error when nothing readable is there.
std::unique_ptr<FrameSequence> openSequence(const std::string& path, std::string* error);

// Fails with "FILE: no depth (every pixel is zero or NaN)" for a frame without a single return,
// which a reader must not pass on as a valid frame.
bool checkHasDepth(const DepthFrame& frame, const std::string& file, std::string* error);

}  // namespace bath
