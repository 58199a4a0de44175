#include "devices/frame_sequence.h"

#include "devices/image_grabber_sequence.h"
#include "devices/pcd_sequence.h"
#include "devices/png_depth_sequence.h"
#include "devices/recording_sequence.h"

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace bath {

bool checkHasDepth(const DepthFrame& frame, const std::string& file, std::string* error) {
  for (const float z : frame.depth_m)
    if (std::isfinite(z) && z > 0.0f) return true;
  if (error) *error = file + ": no depth (every pixel is zero or NaN)";
  return false;
}

std::unique_ptr<FrameSequence> openSequence(const std::string& path, std::string* error) {
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    if (error) *error = path + ": no such file or folder";
    return nullptr;
  }
  if (!fs::is_directory(path, ec)) {
    if (fs::path(path).extension() == ".pcd") return PcdSequence::open(path, error);
    if (fs::path(path).filename() == "manifest.txt") return RecordingSequence::open(fs::path(path).parent_path().string(), error);
    if (error) *error = path + ": not a folder or a .pcd file";
    return nullptr;
  }
  // Most specific first: a recording's manifest, then TIFF pairs, PNG pairs, PCD clouds.
  if (RecordingSequence::looksLike(path)) return RecordingSequence::open(path, error);
  if (ImageGrabberSequence::looksLike(path)) return ImageGrabberSequence::open(path, error);
  if (PngDepthSequence::looksLike(path)) return PngDepthSequence::open(path, error);
  if (PcdSequence::looksLike(path)) return PcdSequence::open(path, error);
  if (error) *error = path + ": no recognised depth sequence (manifest.txt, *_depth.tiff, *.png or *.pcd)";
  return nullptr;
}

}  // namespace bath
