#include "devices/image_grabber_sequence.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace bath {
namespace {

const std::string kDepthSuffix = "_depth.tiff";

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "frame_20121214T142255.814212" -> seconds since midnight (enough for gaps inside a recording).
std::optional<double> stampOf(const std::string& base) {
  const auto t = base.find('T');
  if (t == std::string::npos || t + 7 > base.size()) return std::nullopt;
  int hh = 0, mm = 0;
  double ss = 0.0;
  if (std::sscanf(base.c_str() + t + 1, "%2d%2d%lf", &hh, &mm, &ss) != 3) return std::nullopt;
  int day = 0;
  if (t >= 2) day = std::atoi(base.substr(t - 2, 2).c_str());
  return day * 86400.0 + hh * 3600.0 + mm * 60.0 + ss;
}

bool tagValue(const std::string& text, const std::string& tag, double* value) {
  const std::string open = "<" + tag + ">";
  const auto a = text.find(open);
  if (a == std::string::npos) return false;
  const auto b = text.find("</" + tag + ">", a);
  if (b == std::string::npos) return false;
  const std::string body = text.substr(a + open.size(), b - a - open.size());
  char* end = nullptr;
  *value = std::strtod(body.c_str(), &end);
  return end != body.c_str();
}

bool readFileText(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace

bool readGrabberXml(const std::string& path, int width, int height, Intrinsics* k, double* z_factor, std::string* error) {
  std::string text;
  if (!readFileText(path, &text)) {
    if (error) *error = path + ": cannot open intrinsics file";
    return false;
  }
  return parseGrabberXml(text, path, width, height, k, z_factor, error);
}

bool parseGrabberXml(const std::string& xml_text, const std::string& path, int width, int height, Intrinsics* k,
                     double* z_factor, std::string* error) {
  std::string text = xml_text;
  const auto d = text.find("<depth>");
  if (d != std::string::npos) text = text.substr(d);  // the depth camera's block, not the rgb one
  double fx = 0, fy = 0, cx = 0, cy = 0;
  if (!tagValue(text, "focal_length_x", &fx) || !tagValue(text, "focal_length_y", &fy) ||
      !tagValue(text, "principal_point_x", &cx) || !tagValue(text, "principal_point_y", &cy)) {
    if (error) *error = path + ": no depth intrinsics (focal_length_x/y, principal_point_x/y)";
    return false;
  }
  *z_factor = 0.001;
  tagValue(text, "z_multiplication_factor", z_factor);
  *k = {width, height, fx, fy, cx, cy};
  if (!k->plausible() || !(*z_factor > 0.0)) {
    if (error) *error = path + ": implausible intrinsics";
    return false;
  }
  return true;
}

bool ImageGrabberSequence::looksLike(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (endsWith(e.path().filename().string(), kDepthSuffix)) return true;
  return false;
}

std::unique_ptr<ImageGrabberSequence> ImageGrabberSequence::open(const std::string& dir, std::string* error) {
  std::error_code ec;
  std::vector<std::string> depth_files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (endsWith(e.path().filename().string(), kDepthSuffix)) depth_files.push_back(e.path().string());
  if (ec) {
    if (error) *error = dir + ": cannot read folder (" + ec.message() + ")";
    return nullptr;
  }
  if (depth_files.empty()) {
    if (error) *error = dir + ": no *_depth.tiff files";
    return nullptr;
  }
  std::sort(depth_files.begin(), depth_files.end());
  auto seq = std::unique_ptr<ImageGrabberSequence>(new ImageGrabberSequence);
  seq->dir_ = dir;
  std::string last_xml;
  for (const auto& f : depth_files) {
    const std::string base = f.substr(0, f.size() - kDepthSuffix.size());
    if (fs::exists(base + ".xml", ec)) last_xml = base + ".xml";
    seq->frames_.push_back({f, last_xml, stampOf(fs::path(base).filename().string())});
  }
  // Frames before the first XML use it too.
  std::string first_xml;
  for (const auto& e : seq->frames_)
    if (!e.xml_file.empty()) { first_xml = e.xml_file; break; }
  if (first_xml.empty()) {
    if (error) *error = dir + ": no frame_*.xml intrinsics file beside the depth images";
    return nullptr;
  }
  for (auto& e : seq->frames_)
    if (e.xml_file.empty()) e.xml_file = first_xml;
  auto first = seq->read(0, error);
  if (!first) return nullptr;
  seq->first_intrinsics_ = first->intrinsics;
  return seq;
}

std::shared_ptr<DepthFrame> ImageGrabberSequence::read(std::size_t index, std::string* error) const {
  const Entry& e = frames_.at(index);
  std::string image, xml;
  if (!readFileText(e.depth_file, &image)) {
    if (error) *error = e.depth_file + ": cannot open depth image";
    return nullptr;
  }
  if (!readFileText(e.xml_file, &xml)) {
    if (error) *error = e.xml_file + ": cannot open intrinsics file";
    return nullptr;
  }
  auto frame = decodeGrabberFrame(image, e.depth_file, xml, e.xml_file, error);
  if (frame) frame->sequence = index;
  return frame;
}

std::shared_ptr<DepthFrame> decodeGrabberFrame(const std::string& image_bytes, const std::string& image_name,
                                               const std::string& xml_text, const std::string& xml_name,
                                               std::string* error) {
  cv::Mat raw;
  try {
    const cv::Mat buffer(1, static_cast<int>(image_bytes.size()), CV_8UC1,
                         const_cast<char*>(image_bytes.data()));  // imdecode only reads it
    if (!image_bytes.empty()) raw = cv::imdecode(buffer, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& ex) {
    if (error) *error = image_name + ": unreadable image (" + ex.what() + ")";
    return nullptr;
  }
  if (raw.empty()) {
    if (error) *error = image_name + ": unreadable or truncated depth image";
    return nullptr;
  }
  if (raw.depth() != CV_16U || raw.channels() != 1) {
    if (error) *error = image_name + ": expected a 16-bit single-channel depth image";
    return nullptr;
  }
  auto frame = std::make_shared<DepthFrame>();
  double z_factor = 0.001;
  if (!parseGrabberXml(xml_text, xml_name, raw.cols, raw.rows, &frame->intrinsics, &z_factor, error)) return nullptr;
  // PCL's ImageGrabber records OpenNI devices: Kinect v1 / PrimeSense depth steps.
  frame->depth_step_per_m2 = kStructuredLightDepthStepPerM2;
  frame->depth_m.resize(static_cast<std::size_t>(raw.cols) * raw.rows);
  for (int v = 0; v < raw.rows; ++v) {
    const auto* row = raw.ptr<std::uint16_t>(v);
    for (int u = 0; u < raw.cols; ++u)
      frame->depth_m[static_cast<std::size_t>(v) * raw.cols + u] =
          row[u] ? static_cast<float>(row[u] * z_factor) : DepthFrame::kNoReturn;
  }
  if (!checkHasDepth(*frame, image_name, error)) return nullptr;
  return frame;
}

std::optional<double> ImageGrabberSequence::recordedTime_s(std::size_t index) const {
  const auto& t0 = frames_.front().stamp_s;
  const auto& t = frames_.at(index).stamp_s;
  if (!t0 || !t) return std::nullopt;
  return *t - *t0;
}

bool ImageGrabberSequence::writeFrame(const std::string& dir, const DepthFrame& frame, double t_s, std::string* error) {
  // A fixed, arbitrary day keeps names sortable and carries the relative time.
  const double clamped = std::max(0.0, t_s);
  const int hh = static_cast<int>(clamped / 3600.0) % 24;
  const int mm = static_cast<int>(clamped / 60.0) % 60;
  const double ss = std::fmod(clamped, 60.0);
  char base[64];
  std::snprintf(base, sizeof base, "frame_20000101T%02d%02d%09.6f", hh, mm, ss);
  const std::string stem = (fs::path(dir) / base).string();
  cv::Mat raw(frame.height(), frame.width(), CV_16UC1);
  for (int v = 0; v < frame.height(); ++v)
    for (int u = 0; u < frame.width(); ++u) {
      const float z = frame.at(u, v);
      raw.at<std::uint16_t>(v, u) =
          std::isfinite(z) && z > 0.0f ? static_cast<std::uint16_t>(std::clamp(std::lround(z * 1000.0), 0L, 65535L)) : 0;
    }
  bool ok = false;
  try {
    ok = cv::imwrite(stem + kDepthSuffix, raw);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) {
    if (error) *error = stem + kDepthSuffix + ": cannot write depth image";
    return false;
  }
  std::ofstream xml(stem + ".xml");
  const Intrinsics& k = frame.intrinsics;
  xml.precision(17);
  // The same layout as PCL's own files: an <rgb> and a <depth> block (this product has no colour
  // camera, so both carry the depth intrinsics).
  xml << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  for (const char* block : {"rgb", "depth"}) {
    xml << "<" << block << ">\n\t<focal_length_x>" << k.fx << "</focal_length_x>\n\t<focal_length_y>" << k.fy
        << "</focal_length_y>\n\t<principal_point_x>" << k.cx << "</principal_point_x>\n\t<principal_point_y>" << k.cy
        << "</principal_point_y>\n";
    if (std::string(block) == "depth") xml << "\t<z_multiplication_factor>0.001</z_multiplication_factor>\n";
    xml << "</" << block << ">\n";
  }
  if (!xml) {
    if (error) *error = stem + ".xml: cannot write intrinsics";
    return false;
  }
  return true;
}

}  // namespace bath
