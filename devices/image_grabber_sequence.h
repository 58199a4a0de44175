// PCL ImageGrabber sequences: frame_<YYYYMMDDTHHMMSS.ffffff>_depth.tiff (16-bit depth) with
// frame_<stamp>.xml holding the depth intrinsics and z_multiplication_factor (metres per unit).
#pragma once

#include "devices/frame_sequence.h"

#include <vector>

namespace bath {

class ImageGrabberSequence final : public FrameSequence {
 public:
  // Null and *error when the folder has no *_depth.tiff or no readable intrinsics XML.
  static std::unique_ptr<ImageGrabberSequence> open(const std::string& dir, std::string* error);
  // True when the folder looks like one (for format detection).
  static bool looksLike(const std::string& dir);

  std::string description() const override { return "PCL ImageGrabber sequence " + dir_; }
  std::size_t size() const override { return frames_.size(); }
  Intrinsics intrinsics() const override { return first_intrinsics_; }
  std::shared_ptr<DepthFrame> read(std::size_t index, std::string* error) const override;
  std::optional<double> recordedTime_s(std::size_t index) const override;

  // Writes one frame (depth rounded to whole millimetres) and its XML; t_s names the file.
  static bool writeFrame(const std::string& dir, const DepthFrame& frame, double t_s, std::string* error);

 private:
  struct Entry {
    std::string depth_file;
    std::string xml_file;  // its own, or the nearest earlier one (PCL reuses the last intrinsics)
    std::optional<double> stamp_s;
  };
  std::string dir_;
  std::vector<Entry> frames_;
  Intrinsics first_intrinsics_;
};

// Reads the <depth> intrinsics of an ImageGrabber XML; z_factor defaults to 0.001.
bool readGrabberXml(const std::string& path, int width, int height, Intrinsics* k, double* z_factor, std::string* error);
// The same from the XML text in memory; `what` names the source in the one-line error.
bool parseGrabberXml(const std::string& text, const std::string& what, int width, int height, Intrinsics* k,
                     double* z_factor, std::string* error);
// One frame from memory, as ImageGrabberSequence::read does from files: the encoded 16-bit depth
// image (TIFF) and its intrinsics XML text, each named in the one-line error.
std::shared_ptr<DepthFrame> decodeGrabberFrame(const std::string& image_bytes, const std::string& image_name,
                                               const std::string& xml_text, const std::string& xml_name,
                                               std::string* error);

}  // namespace bath
