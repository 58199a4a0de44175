// A live OpenNI2 depth camera (Kinect v1, Xtion, Orbbec class): depth in millimetres from the
// driver, converted to metres, intrinsics from the stream's fields of view.
#pragma once

#include "devices/camera.h"

#include <memory>
#include <string>

namespace bath {

class OpenNi2Camera final : public ThreadedCamera {
 public:
  // uri empty = the first device. Null and *error ("no OpenNI2 device found", or the driver's
  // reason) when no device can be opened; the application carries on without it.
  static std::unique_ptr<OpenNi2Camera> open(const std::string& uri, std::string* error);
  ~OpenNi2Camera() override;
  std::string description() const override { return description_; }
  Intrinsics intrinsics() const override { return intrinsics_; }

 protected:
  DepthFramePtr produce(std::uint64_t sequence) override;
  // The driver's blocking read paces the loop.
  double secondsAfter(std::uint64_t) const override { return 0.0; }

 private:
  struct Device;
  OpenNi2Camera(std::unique_ptr<Device> device, double rate_hz);
  std::unique_ptr<Device> device_;
  Intrinsics intrinsics_;
  std::string description_;
};

}  // namespace bath
