#include "devices/pcd_sequence.h"

#include "devices/pcd_file.h"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace bath {

bool PcdSequence::looksLike(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".pcd") return true;
  return false;
}

std::unique_ptr<PcdSequence> PcdSequence::open(const std::string& path, std::string* error) {
  std::error_code ec;
  auto seq = std::unique_ptr<PcdSequence>(new PcdSequence);
  seq->path_ = path;
  if (fs::is_directory(path, ec)) {
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.path().extension() == ".pcd") seq->files_.push_back(e.path().string());
    std::sort(seq->files_.begin(), seq->files_.end());
    if (seq->files_.empty()) {
      if (error) *error = path + ": no .pcd files in folder";
      return nullptr;
    }
  } else if (fs::exists(path, ec)) {
    seq->files_.push_back(path);
  } else {
    if (error) *error = path + ": no such file";
    return nullptr;
  }
  auto first = seq->read(0, error);
  if (!first) return nullptr;
  seq->first_intrinsics_ = first->intrinsics;
  return seq;
}

std::shared_ptr<DepthFrame> PcdSequence::read(std::size_t index, std::string* error) const {
  auto frame = readPcdDepth(files_.at(index), error);
  if (frame) frame->sequence = index;
  return frame;
}

}  // namespace bath
