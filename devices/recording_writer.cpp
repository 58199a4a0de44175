#include "devices/recording_writer.h"

#include <bit>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace bath {

static_assert(std::endian::native == std::endian::little, "recordings are little-endian float32");

std::unique_ptr<RecordingWriter> RecordingWriter::create(const std::string& dir, const std::string& source_description,
                                                         std::string* error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    if (error) *error = dir + ": cannot create recording folder" + (ec ? " (" + ec.message() + ")" : "");
    return nullptr;
  }
  if (fs::exists(fs::path(dir) / kRecordingManifest)) {
    if (error) *error = dir + ": already holds a recording (manifest.txt); choose an empty folder";
    return nullptr;
  }
  std::unique_ptr<RecordingWriter> w(new RecordingWriter);
  w->dir_ = dir;
  w->description_ = source_description;
  for (char& c : w->description_)
    if (c == '\n' || c == '\r') c = ' ';
  w->manifest_.open(fs::path(dir) / kRecordingManifest);
  if (!w->manifest_) {
    if (error) *error = dir + "/" + kRecordingManifest + ": cannot create";
    return nullptr;
  }
  w->manifest_.precision(17);
  return w;
}

RecordingWriter::~RecordingWriter() {
  if (!finished_) finish(0, nullptr);
}

bool RecordingWriter::write(const DepthFrame& frame, std::string* error) {
  if (frame.depth_m.size() != static_cast<std::size_t>(frame.width()) * frame.height() || frame.width() <= 0) {
    if (error) *error = dir_ + ": frame " + std::to_string(frame.sequence) + " has no image";
    return false;
  }
  if (!header_written_) {
    intrinsics_ = frame.intrinsics;
    first_stamp_ = frame.stamp;
    manifest_ << kRecordingMagic << " 1\n"
              << "source " << description_ << "\n"
              << "width " << intrinsics_.width << "\nheight " << intrinsics_.height << "\n"
              << "fx " << intrinsics_.fx << "\nfy " << intrinsics_.fy << "\ncx " << intrinsics_.cx << "\ncy "
              << intrinsics_.cy << "\n"
              << "encoding float32-le\n";
    header_written_ = true;
  } else {
    const Intrinsics& k = frame.intrinsics;
    if (k.width != intrinsics_.width || k.height != intrinsics_.height || k.fx != intrinsics_.fx ||
        k.fy != intrinsics_.fy || k.cx != intrinsics_.cx || k.cy != intrinsics_.cy) {
      if (error) *error = dir_ + ": frame " + std::to_string(frame.sequence) + " changes the intrinsics mid-recording";
      return false;
    }
  }
  char name[32];
  std::snprintf(name, sizeof name, "depth_%06zu.f32", frames_written_);
  const fs::path file = fs::path(dir_) / name;
  std::FILE* f = std::fopen(file.c_str(), "wb");
  const std::size_t n = frame.depth_m.size();
  const bool ok = f && std::fwrite(frame.depth_m.data(), sizeof(float), n, f) == n;
  if (f) std::fclose(f);
  if (!ok) {
    if (error) *error = file.string() + ": cannot write frame";
    return false;
  }
  const auto t_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(frame.stamp - first_stamp_).count();
  manifest_ << "frame " << frames_written_ << ' ' << frame.sequence << ' ' << t_ns << ' ' << name;
  if (frame.truth && frame.truth->object_pose) {
    const Eigen::Quaterniond q(frame.truth->object_pose->linear());
    const Eigen::Vector3d t = frame.truth->object_pose->translation();
    manifest_ << " pose " << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << t.x() << ' ' << t.y()
              << ' ' << t.z();
  }
  manifest_ << '\n';
  manifest_.flush();  // a recording cut short still lists every frame on disk
  ++frames_written_;
  return true;
}

bool RecordingWriter::finish(std::uint64_t dropped_frames, std::string* error) {
  if (finished_) return true;
  finished_ = true;
  if (!header_written_) {
    manifest_ << kRecordingMagic << " 1\nsource " << description_ << "\n";
  }
  manifest_ << "dropped " << dropped_frames << "\nend\n";
  manifest_.close();
  if (!manifest_) {
    if (error) *error = dir_ + "/" + kRecordingManifest + ": write failed";
    return false;
  }
  return true;
}

}  // namespace bath
