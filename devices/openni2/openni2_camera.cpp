#include "devices/openni2/openni2_camera.h"

#include <OpenNI.h>

#include <cmath>
#include <mutex>

namespace bath {
namespace {

// OpenNI::initialize is process-wide and reference-counted by the library; call it once.
bool initializeOpenNi(std::string* error) {
  static std::once_flag once;
  static openni::Status status = openni::STATUS_ERROR;
  std::call_once(once, [] { status = openni::OpenNI::initialize(); });
  if (status != openni::STATUS_OK) {
    if (error) *error = std::string("OpenNI2 failed to initialise: ") + openni::OpenNI::getExtendedError();
    return false;
  }
  return true;
}

}  // namespace

struct OpenNi2Camera::Device {
  openni::Device device;
  openni::VideoStream depth;
  ~Device() {
    depth.stop();
    depth.destroy();
    device.close();
  }
};

std::unique_ptr<OpenNi2Camera> OpenNi2Camera::open(const std::string& uri, std::string* error) {
  if (!initializeOpenNi(error)) return nullptr;
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  if (list.getSize() == 0) {
    if (error) *error = "no OpenNI2 device found";
    return nullptr;
  }
  auto dev = std::make_unique<Device>();
  if (dev->device.open(uri.empty() ? openni::ANY_DEVICE : uri.c_str()) != openni::STATUS_OK) {
    if (error) *error = "OpenNI2 device \"" + (uri.empty() ? std::string("any") : uri) +
                        "\" could not be opened: " + openni::OpenNI::getExtendedError();
    return nullptr;
  }
  if (dev->depth.create(dev->device, openni::SENSOR_DEPTH) != openni::STATUS_OK) {
    if (error) *error = std::string("OpenNI2 device has no depth stream: ") + openni::OpenNI::getExtendedError();
    return nullptr;
  }
  openni::VideoMode mode = dev->depth.getVideoMode();
  mode.setPixelFormat(openni::PIXEL_FORMAT_DEPTH_1_MM);
  dev->depth.setVideoMode(mode);  // keeps the driver's mode when it refuses; the frame says which
  dev->depth.setMirroringEnabled(false);
  if (dev->depth.start() != openni::STATUS_OK) {
    if (error) *error = std::string("OpenNI2 depth stream did not start: ") + openni::OpenNI::getExtendedError();
    return nullptr;
  }
  mode = dev->depth.getVideoMode();
  const double rate = mode.getFps() > 0 ? mode.getFps() : 30.0;
  const int w = mode.getResolutionX(), h = mode.getResolutionY();
  const double hfov = dev->depth.getHorizontalFieldOfView(), vfov = dev->depth.getVerticalFieldOfView();
  std::unique_ptr<OpenNi2Camera> cam(new OpenNi2Camera(std::move(dev), rate));
  // A pinhole camera of the stream's fields of view, centred.
  cam->intrinsics_ = {w, h, w / (2.0 * std::tan(hfov / 2.0)), h / (2.0 * std::tan(vfov / 2.0)), (w - 1) / 2.0,
                      (h - 1) / 2.0};
  if (!cam->intrinsics_.plausible()) cam->intrinsics_ = Intrinsics::kinectV1();
  const openni::DeviceInfo& info = cam->device_->device.getDeviceInfo();
  cam->description_ = std::string("OpenNI2 ") + info.getVendor() + " " + info.getName();
  return cam;
}

OpenNi2Camera::OpenNi2Camera(std::unique_ptr<Device> device, double rate_hz)
    : ThreadedCamera(rate_hz), device_(std::move(device)) {}

OpenNi2Camera::~OpenNi2Camera() { stop(); }

DepthFramePtr OpenNi2Camera::produce(std::uint64_t sequence) {
  openni::VideoStream* streams[] = {&device_->depth};
  int ready = -1;
  // Wake now and then so that stop() is honoured even when the device stalls.
  for (int attempt = 0; !stopRequested(); ++attempt) {
    const openni::Status s = openni::OpenNI::waitForAnyStream(streams, 1, &ready, 200);
    if (s == openni::STATUS_OK) break;
    if (attempt == 10) {
      setError("OpenNI2 device sent no frame for 2 s (unplugged?)");
      return nullptr;
    }
  }
  if (stopRequested()) return nullptr;
  openni::VideoFrameRef ref;
  if (device_->depth.readFrame(&ref) != openni::STATUS_OK || !ref.isValid()) {
    setError(std::string("OpenNI2 frame read failed: ") + openni::OpenNI::getExtendedError());
    return nullptr;
  }
  const int w = ref.getWidth(), h = ref.getHeight();
  const double unit_m = ref.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_DEPTH_100_UM ? 1e-4 : 1e-3;
  auto frame = std::make_shared<DepthFrame>();
  frame->intrinsics = intrinsics_;
  frame->depth_step_per_m2 = kStructuredLightDepthStepPerM2;  // OpenNI 2 devices are structured light
  frame->intrinsics.width = w;
  frame->intrinsics.height = h;
  frame->sequence = sequence;
  frame->stamp = Clock::now();
  frame->depth_m.resize(static_cast<std::size_t>(w) * h);
  const auto* base = static_cast<const std::uint8_t*>(ref.getData());
  for (int v = 0; v < h; ++v) {
    const auto* row = reinterpret_cast<const openni::DepthPixel*>(base + static_cast<std::size_t>(v) * ref.getStrideInBytes());
    for (int u = 0; u < w; ++u)
      frame->depth_m[static_cast<std::size_t>(v) * w + u] = row[u] ? static_cast<float>(row[u] * unit_m) : DepthFrame::kNoReturn;
  }
  return frame;
}

}  // namespace bath
