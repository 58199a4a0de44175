// The one interface every depth source implements (simulated, recorded, live).
// Frames are produced on the source's own thread; consumers read the newest one without blocking it.
#pragma once

#include "engine/depth_frame.h"
#include "engine/latest_slot.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace bath {

enum class SourceState { Stopped = 0, Running, Paused, Ended, Error };

struct SourceStatus {
  SourceState state = SourceState::Stopped;
  std::string message;  // human-readable; the reason when state is Error
};

class Camera {
 public:
  virtual ~Camera() = default;
  // A short description for the status bar, e.g. "simulated box".
  virtual std::string description() const = 0;
  virtual Intrinsics intrinsics() const = 0;
  // Starts producing frames on the source's own thread. Idempotent.
  virtual void start() = 0;
  // Stops the thread and joins it. Idempotent; called by the destructor of implementations.
  virtual void stop() = 0;
  virtual void setPaused(bool paused) = 0;
  virtual SourceStatus status() const = 0;
  // The newest frame, or null before the first one. Never blocks the producer.
  virtual DepthFramePtr latest() const = 0;
  // Nominal frame rate, frames per second.
  virtual double nominalRateHz() const = 0;
};

// Base for sources that produce frames in a paced loop on their own thread.
class ThreadedCamera : public Camera {
 public:
  ~ThreadedCamera() override;
  void start() override;
  void stop() override;
  void setPaused(bool paused) override;
  SourceStatus status() const override;
  DepthFramePtr latest() const override { return slot_.latest(); }
  double nominalRateHz() const override { return rate_hz_; }

 protected:
  explicit ThreadedCamera(double rate_hz) : rate_hz_(rate_hz) {}
  // Produces the frame with the given sequence number; returns null at the end of a finite
  // source (after calling setEnded) or on error (after calling setError).
  virtual DepthFramePtr produce(std::uint64_t sequence) = 0;
  void setError(const std::string& message);
  void setEnded(const std::string& message);
  void setRunningMessage(const std::string& message);

 private:
  void run();

  double rate_hz_;
  LatestSlot<DepthFrame> slot_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> paused_{false};
  mutable std::mutex status_mutex_;
  SourceStatus status_;
};

// Creates a camera from a spec string such as "sim:box-static" or "seq:DIR".
// Returns null and fills *error with a sentence for a person when the spec cannot be opened.
std::unique_ptr<Camera> makeCamera(const std::string& spec, std::string* error);

// The spec strings a user can choose from, with a one-line description each.
struct CameraSpecHelp {
  std::string spec;
  std::string summary;
};
std::vector<CameraSpecHelp> cameraSpecs();

}  // namespace bath
