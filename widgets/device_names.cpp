#include "widgets/device_names.h"

namespace bath {
namespace {

bool startsWith(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

QString rest(const std::string& spec, std::size_t from) { return QString::fromStdString(spec.substr(from)); }

}  // namespace

QString DeviceNames::camera(const std::string& spec, const std::string& description) {
  if (spec == "sim:box-static" || spec == "sim") return tr("simulated box, standing still");
  if (spec == "sim:box-moving") return tr("simulated box, turning");
  if (spec == "sim:back") return tr("simulated seated person, back to the camera");
  if (startsWith(spec, "sim:back:")) return tr("simulated person from %1").arg(rest(spec, 9));
  if (startsWith(spec, "seq:")) return tr("recorded sequence %1").arg(rest(spec, 4));
  if (startsWith(spec, "pcd:")) return tr("point cloud file %1").arg(rest(spec, 4));
  // A live camera names itself (its model and serial number).
  return QString::fromStdString(description);
}

QString DeviceNames::cameraChoice(const std::string& spec, const std::string& summary) {
  if (spec == "sim:box-static") return tr("Simulated box, standing still (paper experiment 1)");
  if (spec == "sim:box-moving") return tr("Simulated box, turning ±15° (paper experiment 2)");
  if (spec == "sim:back") return tr("Simulated seated person, back to the camera (paper experiment 3)");
  if (startsWith(spec, "openni2")) return tr("Live camera (Kinect v1, Xtion, Orbbec)");
  return QString::fromStdString(summary);
}

QString DeviceNames::arm(const std::string& spec, const std::string& description) {
  if (spec == "sim") return tr("simulated arm");
  if (spec == "dds") return tr("ROS 2 robot (DDS)");
  return QString::fromStdString(description);
}

}  // namespace bath
