// Organized PCD files (PCL's point cloud format, VERSION 0.7) as depth frames: a reader for the
// ascii, binary and binary_compressed (LZF) encodings and a writer for all three.
#pragma once

#include "engine/depth_frame.h"

#include <memory>
#include <string>

namespace bath {

enum class PcdEncoding { Ascii = 0, Binary, BinaryCompressed };

// Reads an organized cloud with at least x y z float fields into a depth frame (z per pixel).
// Pinhole intrinsics are not stored in PCD: they are fitted to the points (u = fx·x/z + cx).
std::shared_ptr<DepthFrame> readPcdDepth(const std::string& path, std::string* error);
// The same from the file's bytes in memory (fuzzing); `what` names the source in the one-line error.
std::shared_ptr<DepthFrame> parsePcdDepth(const std::string& bytes, const std::string& what, std::string* error);
// Writes the frame's back-projected points as an organized x y z cloud (NaN for no return).
bool writePcdDepth(const std::string& path, const DepthFrame& frame, PcdEncoding encoding, std::string* error);

}  // namespace bath
