// 16-bit PNG depth images (millimetres) with an OpenCV FileStorage calibration (XML or YAML, read
// by devices/filestorage_calibration.h):
// either NAME_depth.png beside NAME_camera.xml/.yml per frame, or one calibration file for the
// folder. The 3×3 matrix is looked for under camera_matrix, K, intrinsic(s) or cameraMatrix;
// an optional depth_scale gives metres per unit (default 0.001).
#pragma once

#include "devices/filestorage_calibration.h"
#include "devices/frame_sequence.h"

#include <vector>

namespace bath {

class PngDepthSequence final : public FrameSequence {
 public:
  static std::unique_ptr<PngDepthSequence> open(const std::string& dir, std::string* error);
  static bool looksLike(const std::string& dir);

  std::string description() const override { return "PNG depth sequence " + dir_; }
  std::size_t size() const override { return frames_.size(); }
  Intrinsics intrinsics() const override { return first_intrinsics_; }
  std::shared_ptr<DepthFrame> read(std::size_t index, std::string* error) const override;
  std::optional<double> recordedTime_s(std::size_t) const override { return std::nullopt; }

  // Writes DIR/NAME_depth.png (whole millimetres) and DIR/NAME_camera.xml.
  static bool writeFrame(const std::string& dir, const std::string& name, const DepthFrame& frame, std::string* error);

 private:
  struct Entry {
    std::string depth_file;
    std::string calibration_file;
  };
  std::string dir_;
  std::vector<Entry> frames_;
  Intrinsics first_intrinsics_;
};

// One frame from memory, as PngDepthSequence::read does from files: the encoded 16-bit PNG and its
// calibration text, each named in the one-line error.
std::shared_ptr<DepthFrame> decodePngDepthFrame(const std::string& png_bytes, const std::string& png_name,
                                                const std::string& calibration_text,
                                                const std::string& calibration_name, std::string* error);

}  // namespace bath
