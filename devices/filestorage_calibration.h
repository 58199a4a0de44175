// Reads a camera calibration written by OpenCV's cv::FileStorage (XML or YAML) without OpenCV: only
// the top-level 3x3 intrinsic matrix (type_id / tag "opencv-matrix") and an optional depth_scale
// scalar. Our own small parser, because Debian's OpenCV 4.6 reader crashes on truncated text
// (found by tests/fuzz/png_fuzz); every malformed input gets a one-line error instead.
#pragma once

#include "engine/depth_frame.h"

#include <string>

namespace bath {

// The keys looked up for the intrinsic matrix, in this order.
inline constexpr const char* kCalibrationMatrixKeys[] = {"camera_matrix", "K",          "intrinsic",
                                                         "intrinsics",    "cameraMatrix", "depth_camera_matrix"};
// Larger calibration text is refused before it is parsed.
inline constexpr std::size_t kMaxCalibrationBytes = 1 << 20;

// The intrinsic matrix (and depth_scale, metres per depth unit, default 0.001) of a FileStorage
// calibration file's text; `what` names the source in the one-line error.
bool parseFileStorageCalibration(const std::string& text, const std::string& what, int width, int height,
                                 Intrinsics* k, double* depth_scale, std::string* error);
// The same from a file.
bool readFileStorageCalibration(const std::string& path, int width, int height, Intrinsics* k, double* depth_scale,
                                std::string* error);

}  // namespace bath
