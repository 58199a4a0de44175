// Option values shared by several sub-commands: obstacles (`run`, `plan`), the words the bash
// completion offers for --camera and --path, and reading a few frames off a camera (`fit`, `eval`).
#include "cli/command.h"

#include "devices/camera.h"
#include "engine/path_library.h"

#include <chrono>
#include <numbers>
#include <sstream>
#include <thread>

namespace bath::cli {
namespace {

bool numbers(const std::string& option, const std::string& text, std::vector<double>* values, std::string* error) {
  values->clear();
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    double v = 0.0;
    if (!parseRealText(item, &v)) {
      *error = option + " " + text + ": \"" + item + "\" is not a number";
      return false;
    }
    values->push_back(v);
  }
  return true;
}

bool inSquare(double x, double y) { return x >= 0.0 && x <= 1.0 && y >= 0.0 && y <= 1.0; }

}  // namespace

bool parseDiskOption(const std::string& option, const std::string& text, Obstacle* out, std::string* error) {
  std::vector<double> v;
  if (!numbers(option, text, &v, error)) return false;
  if (v.size() != 3 && v.size() != 4) {
    *error = option + " expects CX,CY,R[,MARGIN], got \"" + text + "\"";
    return false;
  }
  if (!inSquare(v[0], v[1])) {
    *error = option + " " + text + ": centre lies outside the canonical square [0,1]^2";
    return false;
  }
  if (!(v[2] > 0.0) || v[2] >= 1.0) {
    *error = option + " " + text + ": radius must be in (0, 1)";
    return false;
  }
  const double margin = v.size() == 4 ? v[3] : 0.0;
  if (!(margin >= 0.0)) {
    *error = option + " " + text + ": margin must be zero or positive";
    return false;
  }
  *out = Obstacle::disk({v[0], v[1]}, v[2], margin);
  return true;
}

bool parseEllipseOption(const std::string& option, const std::string& text, Obstacle* out, std::string* error) {
  std::vector<double> v;
  if (!numbers(option, text, &v, error)) return false;
  if (v.size() != 5 && v.size() != 6) {
    *error = option + " expects CX,CY,A,B,ANGLE_DEG[,MARGIN], got \"" + text + "\"";
    return false;
  }
  if (!inSquare(v[0], v[1])) {
    *error = option + " " + text + ": centre lies outside the canonical square [0,1]^2";
    return false;
  }
  if (!(v[2] > 0.0) || !(v[3] > 0.0) || v[2] >= 1.0 || v[3] >= 1.0) {
    *error = option + " " + text + ": semi-axes must be in (0, 1)";
    return false;
  }
  const double margin = v.size() == 6 ? v[5] : 0.0;
  if (!(margin >= 0.0)) {
    *error = option + " " + text + ": margin must be zero or positive";
    return false;
  }
  *out = Obstacle::ellipse({v[0], v[1]}, v[2], v[3], v[4] * std::numbers::pi / 180.0, margin);
  return true;
}

std::vector<std::string> cameraWords() {
  std::vector<std::string> words;
  // "seq:DIR" -> "seq:", "openni2[:URI]" -> "openni2": the fixed part of each spec a user can type.
  for (const CameraSpecHelp& c : cameraSpecs()) {
    const std::size_t placeholder = c.spec.find_first_of("[ABCDEFGHIJKLMNOPQRSTUVWXYZ");
    words.push_back(c.spec.substr(0, placeholder));
  }
  return words;
}

std::vector<std::string> pathWords() {
  std::vector<std::string> words;
  for (const PathInfo& p : libraryPaths()) words.push_back(p.name);
  return words;
}

std::vector<DepthFramePtr> grabFrames(Camera& camera, long count, std::string* error) {
  std::vector<DepthFramePtr> frames;
  camera.start();
  std::uint64_t last_sequence = 0;
  bool have_last = false;
  auto last_new = std::chrono::steady_clock::now();
  while (static_cast<long>(frames.size()) < count) {
    DepthFramePtr frame = camera.latest();
    if (frame && (!have_last || frame->sequence != last_sequence)) {
      frames.push_back(frame);
      last_sequence = frame->sequence;
      have_last = true;
      last_new = std::chrono::steady_clock::now();
      continue;
    }
    const SourceStatus status = camera.status();
    if (status.state == SourceState::Error) {
      *error = "camera: " + status.message;
      break;
    }
    if (status.state == SourceState::Ended) break;
    if (std::chrono::steady_clock::now() - last_new > std::chrono::seconds(10)) {
      *error = "camera: no new frame for 10 s";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  camera.stop();
  return frames;
}

}  // namespace bath::cli
