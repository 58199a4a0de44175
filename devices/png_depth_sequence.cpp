#include "devices/png_depth_sequence.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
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

}  // namespace

bool readFileStorageCalibration(const std::string& path, int width, int height, Intrinsics* k, double* depth_scale,
                                std::string* error) {
  std::string text;
  if (!readFileText(path, &text)) {
    if (error) *error = path + ": cannot open calibration file";
    return false;
  }
  return parseFileStorageCalibration(text, path, width, height, k, depth_scale, error);
}

bool parseFileStorageCalibration(const std::string& text, const std::string& path, int width, int height,
                                 Intrinsics* k, double* depth_scale, std::string* error) {
  try {
    cv::FileStorage fs_in(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!fs_in.isOpened()) {
      if (error) *error = path + ": cannot open calibration file";
      return false;
    }
    cv::Mat m;
    for (const char* key : {"camera_matrix", "K", "intrinsic", "intrinsics", "cameraMatrix", "depth_camera_matrix"}) {
      const cv::FileNode node = fs_in[key];
      if (node.empty()) continue;
      // The size is checked before OpenCV allocates the matrix: "rows: 2000000000" would otherwise
      // ask for gigabytes (found by tests/fuzz/png_fuzz).
      if (!node.isMap() || static_cast<int>(node["rows"]) != 3 || static_cast<int>(node["cols"]) != 3) {
        if (error) *error = path + ": the intrinsic matrix \"" + key + "\" is not a 3x3 opencv-matrix";
        return false;
      }
      node >> m;
      if (!m.empty()) break;
    }
    if (m.empty()) {
      if (error) *error = path + ": no intrinsic matrix (camera_matrix, K or intrinsic)";
      return false;
    }
    if (m.rows != 3 || m.cols != 3 || m.channels() != 1) {
      if (error) *error = path + ": the intrinsic matrix is not 3x3";
      return false;
    }
    m.convertTo(m, CV_64F);
    *k = {width, height, m.at<double>(0, 0), m.at<double>(1, 1), m.at<double>(0, 2), m.at<double>(1, 2)};
    *depth_scale = 0.001;
    const cv::FileNode scale = fs_in["depth_scale"];
    if (!scale.empty() && scale.isReal()) *depth_scale = static_cast<double>(scale);
  } catch (const cv::Exception&) {
    if (error) *error = path + ": malformed calibration file";
    return false;
  }
  if (!k->plausible() || !(*depth_scale > 0.0)) {
    if (error) *error = path + ": implausible intrinsic matrix";
    return false;
  }
  return true;
}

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
