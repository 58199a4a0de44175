// One organized .pcd file, or a folder of them played in name order, as a frame sequence.
#pragma once

#include "devices/frame_sequence.h"

#include <vector>

namespace bath {

class PcdSequence final : public FrameSequence {
 public:
  // path: a .pcd file or a folder holding .pcd files.
  static std::unique_ptr<PcdSequence> open(const std::string& path, std::string* error);
  static bool looksLike(const std::string& dir);

  std::string description() const override { return "PCD " + path_; }
  std::size_t size() const override { return files_.size(); }
  Intrinsics intrinsics() const override { return first_intrinsics_; }
  std::shared_ptr<DepthFrame> read(std::size_t index, std::string* error) const override;
  std::optional<double> recordedTime_s(std::size_t) const override { return std::nullopt; }

 private:
  std::string path_;
  std::vector<std::string> files_;
  Intrinsics first_intrinsics_;
};

}  // namespace bath
