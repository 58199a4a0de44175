#include "devices/png_depth_sequence.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace bath {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool isCalibrationName(const std::string& name) {
  return endsWith(name, ".xml") || endsWith(name, ".yml") || endsWith(name, ".yaml");
}

bool readFileText(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

std::uint32_t bigEndian32(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// Checks the PNG's chunk layout before libpng sees it: a 16-bit greyscale image of at most
// 8192 x 8192 pixels whose chunks all lie inside the data, up to IEND, with enough compressed
// data for its size. libpng otherwise spends seconds on a few hundred bytes that claim a huge
// chunk or image (found by tests/fuzz/png_fuzz). Empty when it may be decoded, else the reason.
std::string pngLayoutProblem(const std::string& png) {
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (png.size() < 8 || png.compare(0, 8, kSignature, 8) != 0) return "not a PNG image";
  std::size_t at = 8;
  std::uint64_t idat_bytes = 0, raw_bytes = 0;
  bool first = true;
  for (;;) {
    if (png.size() - at < 12) return "truncated PNG image (no IEND chunk)";
    const std::uint32_t length = bigEndian32(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (length > png.size() - at - 12) return "truncated or corrupt PNG image (a chunk runs past the end)";
    if (first) {
      if (type != "IHDR" || length != 13) return "corrupt PNG image (no IHDR chunk first)";
      const std::uint32_t width = bigEndian32(png, at + 8), height = bigEndian32(png, at + 12);
      const int bit_depth = static_cast<unsigned char>(png[at + 16]);
      const int colour_type = static_cast<unsigned char>(png[at + 17]);
      if (width == 0 || height == 0 || width > 8192 || height > 8192)
        return "implausible PNG size " + std::to_string(width) + "x" + std::to_string(height);
      if (bit_depth != 16 || colour_type != 0) return "expected a 16-bit single-channel depth image";
      raw_bytes = static_cast<std::uint64_t>(height) * (1 + 2 * static_cast<std::uint64_t>(width));
      first = false;
    } else if (type == "IDAT") {
      idat_bytes += length;
    } else if (type == "IEND") {
      break;
    }
    at += 12 + static_cast<std::size_t>(length);
  }
  // Deflate packs at most about 1032 bytes into one; less data than that cannot hold the image.
  if (idat_bytes * 1032 + 1024 < raw_bytes) return "truncated PNG image (too little image data for its size)";
  return {};
}

}  // namespace

bool PngDepthSequence::looksLike(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (endsWith(e.path().filename().string(), ".png")) return true;
  return false;
}

std::unique_ptr<PngDepthSequence> PngDepthSequence::open(const std::string& dir, std::string* error) {
  std::error_code ec;
  std::vector<std::string> pngs, calibrations;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (endsWith(name, ".png")) pngs.push_back(e.path().string());
    else if (isCalibrationName(name)) calibrations.push_back(e.path().string());
  }
  if (ec) {
    if (error) *error = dir + ": cannot read folder (" + ec.message() + ")";
    return nullptr;
  }
  if (pngs.empty()) {
    if (error) *error = dir + ": no .png depth images";
    return nullptr;
  }
  // Beside colour images (NAME_rgb.png), only the NAME_depth.png files are depth.
  if (std::any_of(pngs.begin(), pngs.end(), [](const std::string& p) { return endsWith(p, "_depth.png"); }))
    pngs.erase(std::remove_if(pngs.begin(), pngs.end(), [](const std::string& p) { return !endsWith(p, "_depth.png"); }),
               pngs.end());
  std::sort(pngs.begin(), pngs.end());
  std::sort(calibrations.begin(), calibrations.end());
  // A calibration named after no frame serves the whole folder.
  std::string shared;
  for (const auto& c : calibrations) {
    const std::string stem = fs::path(c).stem().string();
    if (!endsWith(stem, "_camera")) { shared = c; break; }
  }
  auto seq = std::unique_ptr<PngDepthSequence>(new PngDepthSequence);
  seq->dir_ = dir;
  for (const auto& p : pngs) {
    std::string stem = fs::path(p).stem().string();
    if (endsWith(stem, "_depth")) stem.resize(stem.size() - 6);
    std::string calibration = shared;
    for (const char* ext : {".xml", ".yml", ".yaml"}) {
      const fs::path own = fs::path(dir) / (stem + "_camera" + ext);
      if (fs::exists(own, ec)) { calibration = own.string(); break; }
    }
    if (calibration.empty()) {
      if (error) *error = p + ": no calibration (" + stem + "_camera.xml or one .xml/.yml for the folder)";
      return nullptr;
    }
    seq->frames_.push_back({p, calibration});
  }
  auto first = seq->read(0, error);
  if (!first) return nullptr;
  seq->first_intrinsics_ = first->intrinsics;
  return seq;
}

std::shared_ptr<DepthFrame> PngDepthSequence::read(std::size_t index, std::string* error) const {
  const Entry& e = frames_.at(index);
  std::string png, calibration;
  if (!readFileText(e.depth_file, &png)) {
    if (error) *error = e.depth_file + ": cannot open depth image";
    return nullptr;
  }
  if (!readFileText(e.calibration_file, &calibration)) {
    if (error) *error = e.calibration_file + ": cannot open calibration file";
    return nullptr;
  }
  auto frame = decodePngDepthFrame(png, e.depth_file, calibration, e.calibration_file, error);
  if (frame) frame->sequence = index;
  return frame;
}

std::shared_ptr<DepthFrame> decodePngDepthFrame(const std::string& png_bytes, const std::string& png_name,
                                                const std::string& calibration_text,
                                                const std::string& calibration_name, std::string* error) {
  if (const std::string problem = pngLayoutProblem(png_bytes); !problem.empty()) {
    if (error) *error = png_name + ": " + problem;
    return nullptr;
  }
  cv::Mat raw;
  try {
    const cv::Mat buffer(1, static_cast<int>(png_bytes.size()), CV_8UC1,
                         const_cast<char*>(png_bytes.data()));  // imdecode only reads it
    if (!png_bytes.empty()) raw = cv::imdecode(buffer, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
    raw.release();
  }
  if (raw.empty()) {
    if (error) *error = png_name + ": unreadable or truncated depth image";
    return nullptr;
  }
  if (raw.depth() != CV_16U || raw.channels() != 1) {
    if (error) *error = png_name + ": expected a 16-bit single-channel depth image";
    return nullptr;
  }
  auto frame = std::make_shared<DepthFrame>();
  double scale = 0.001;
  if (!parseFileStorageCalibration(calibration_text, calibration_name, raw.cols, raw.rows, &frame->intrinsics, &scale,
                                   error))
    return nullptr;
  frame->depth_m.resize(static_cast<std::size_t>(raw.cols) * raw.rows);
  for (int v = 0; v < raw.rows; ++v) {
    const auto* row = raw.ptr<std::uint16_t>(v);
    for (int u = 0; u < raw.cols; ++u)
      frame->depth_m[static_cast<std::size_t>(v) * raw.cols + u] =
          row[u] ? static_cast<float>(row[u] * scale) : DepthFrame::kNoReturn;
  }
  if (!checkHasDepth(*frame, png_name, error)) return nullptr;
  return frame;
}

bool PngDepthSequence::writeFrame(const std::string& dir, const std::string& name, const DepthFrame& frame,
                                  std::string* error) {
  const std::string png = (fs::path(dir) / (name + "_depth.png")).string();
  const std::string xml = (fs::path(dir) / (name + "_camera.xml")).string();
  cv::Mat raw(frame.height(), frame.width(), CV_16UC1);
  for (int v = 0; v < frame.height(); ++v)
    for (int u = 0; u < frame.width(); ++u) {
      const float z = frame.at(u, v);
      raw.at<std::uint16_t>(v, u) =
          std::isfinite(z) && z > 0.0f ? static_cast<std::uint16_t>(std::clamp(std::lround(z * 1000.0), 0L, 65535L)) : 0;
    }
  try {
    if (!cv::imwrite(png, raw)) throw cv::Exception();
    cv::FileStorage out(xml, cv::FileStorage::WRITE);
    const Intrinsics& k = frame.intrinsics;
    cv::Mat m = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    out << "camera_matrix" << m << "depth_scale" << 0.001;
  } catch (const cv::Exception&) {
    if (error) *error = png + ": cannot write depth image or calibration";
    return false;
  }
  return true;
}

}  // namespace bath
