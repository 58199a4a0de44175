#include "devices/recording_sequence.h"

#include "devices/recording_writer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace bath {

bool RecordingSequence::looksLike(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::path(dir) / kRecordingManifest, ec);
}

std::string RecordingSequence::description() const {
  return "recording " + dir_ + (source_.empty() ? "" : " of " + source_);
}

std::unique_ptr<RecordingSequence> RecordingSequence::open(const std::string& dir, std::string* error) {
  const std::string path = (fs::path(dir) / kRecordingManifest).string();
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open recording manifest";
    return nullptr;
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parseManifest(text.str(), dir, error);
}

std::unique_ptr<RecordingSequence> RecordingSequence::parseManifest(const std::string& text, const std::string& dir,
                                                                    std::string* error) {
  const std::string path = (fs::path(dir) / kRecordingManifest).string();
  std::istringstream in(text);
  auto fail = [&](long line, const std::string& why) -> std::unique_ptr<RecordingSequence> {
    if (error) *error = path + ":" + std::to_string(line) + ": " + why;
    return nullptr;
  };
  std::unique_ptr<RecordingSequence> seq(new RecordingSequence);
  seq->dir_ = dir;
  std::string line;
  long number = 0;
  bool magic = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (!magic) {
      int version = 0;
      if (key != kRecordingMagic || !(s >> version)) return fail(number, "not a bathassist recording manifest");
      if (version != 1) return fail(number, "unsupported recording version " + std::to_string(version));
      magic = true;
      continue;
    }
    Intrinsics& k = seq->intrinsics_;
    bool ok = true;
    if (key == "source") { std::getline(s >> std::ws, seq->source_); }
    else if (key == "width") ok = static_cast<bool>(s >> k.width);
    else if (key == "height") ok = static_cast<bool>(s >> k.height);
    else if (key == "fx") ok = static_cast<bool>(s >> k.fx);
    else if (key == "fy") ok = static_cast<bool>(s >> k.fy);
    else if (key == "cx") ok = static_cast<bool>(s >> k.cx);
    else if (key == "cy") ok = static_cast<bool>(s >> k.cy);
    else if (key == "encoding") {
      std::string enc;
      s >> enc;
      if (enc != "float32-le") return fail(number, "unsupported encoding \"" + enc + "\"");
    } else if (key == "frame") {
      Entry e;
      std::size_t index = 0;
      ok = static_cast<bool>(s >> index >> e.sequence >> e.time_ns >> e.file);
      if (ok && index != seq->frames_.size()) return fail(number, "frames out of order");
      // Times count from the first frame on a monotonic clock; this also keeps recordedTime_s's
      // difference from overflowing.
      if (ok && (e.time_ns < 0 || (!seq->frames_.empty() && e.time_ns < seq->frames_.back().time_ns)))
        return fail(number, "frame time is negative or goes backwards");
      std::string tag;
      if (ok && (s >> tag)) {
        double qw, qx, qy, qz, tx, ty, tz;
        ok = tag == "pose" && static_cast<bool>(s >> qw >> qx >> qy >> qz >> tx >> ty >> tz);
        if (ok) {
          Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
          pose.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
          pose.translation() = Eigen::Vector3d(tx, ty, tz);
          e.pose = pose;
        }
      }
      if (ok && e.file.find('/') != std::string::npos) return fail(number, "frame file must be in the folder");
      if (ok) seq->frames_.push_back(std::move(e));
    } else if (key == "dropped") ok = static_cast<bool>(s >> seq->dropped_);
    else if (key == "end") seq->complete_ = true;
    if (!ok) return fail(number, "malformed \"" + key + "\" line");
  }
  if (!magic) return fail(1, "empty recording manifest");
  if (seq->frames_.empty()) {
    if (error) *error = path + ": the recording has no frames";
    return nullptr;
  }
  if (!seq->intrinsics_.plausible() || seq->intrinsics_.width > 8192 || seq->intrinsics_.height > 8192) {
    if (error) *error = path + ": missing or implausible width/height/fx/fy/cx/cy";
    return nullptr;
  }
  return seq;
}

std::shared_ptr<DepthFrame> RecordingSequence::read(std::size_t index, std::string* error) const {
  const Entry& e = frames_.at(index);
  const std::string file = (fs::path(dir_) / e.file).string();
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  frame->sequence = e.sequence;
  const std::size_t n = static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height;
  frame->depth_m.resize(n);
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) {
    if (error) *error = file + ": missing frame file";
    return nullptr;
  }
  const std::size_t got = std::fread(frame->depth_m.data(), sizeof(float), n, f);
  const bool extra = std::fgetc(f) != EOF;
  std::fclose(f);
  if (got != n || extra) {
    if (error) *error = file + ": " + (got != n ? "truncated" : "too long") + " (" + std::to_string(got) + " of " +
                        std::to_string(n) + " depth values)";
    return nullptr;
  }
  if (e.pose) {
    auto truth = std::make_shared<FrameTruth>();
    truth->object_pose = e.pose;
    truth->description = "recorded object pose";
    frame->truth = std::move(truth);
  }
  if (!checkHasDepth(*frame, file, error)) return nullptr;
  return frame;
}

std::optional<double> RecordingSequence::recordedTime_s(std::size_t index) const {
  return static_cast<double>(frames_.at(index).time_ns - frames_.front().time_ns) * 1e-9;
}

}  // namespace bath
