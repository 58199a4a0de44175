// The one interface every depth source implements (simulated, recorded, live).
// Frames are produced on the source's own thread; consumers read the newest one without blocking it.
#pragma once

#include "engine/depth_frame.h"
#include "engine/latest_slot.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bath {

enum class SourceState { Stopped = 0, Running, Paused, Ended, Error };

struct SourceStatus {
  SourceState state = SourceState::Stopped;
  std::string message;  // human-readable; the reason when state is Error
};

// How a source paces itself. Live and simulated sources always run at their own rate;
// recorded sequences can be replayed at the recorded rate or as fast as the consumer allows.
enum class PlaybackPace { RecordedRate = 0, AsFastAsPossible };

// Called on the producer's thread for every new frame. It must not block (hand the frame to a
// queue and return): the camera waits for it.
using FrameListener = std::function<void(const DepthFramePtr&)>;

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

  // While paused, produces exactly one more frame (single-step). Ignored by sources that cannot.
  virtual void stepOnce() {}
  // Pace and speed factor (2 = twice the recorded rate) of a recorded source; live sources ignore it.
  virtual void setPace(PlaybackPace /*pace*/, double /*speed_factor*/ = 1.0) {}
  // Every frame produced from now on is also handed to the listener (null removes it).
  virtual void setFrameListener(FrameListener /*listener*/) {}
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
  void stepOnce() override;
  void setPace(PlaybackPace pace, double speed_factor = 1.0) override;
  void setFrameListener(FrameListener listener) override;
  // Frames published since start().
  std::uint64_t framesProduced() const { return frames_produced_.load(std::memory_order_relaxed); }

 protected:
  explicit ThreadedCamera(double rate_hz, PlaybackPace pace = PlaybackPace::RecordedRate)
      : rate_hz_(rate_hz), pace_(pace) {}
  // Produces the frame with the given sequence number; returns null at the end of a finite
  // source (after calling setEnded) or on error (after calling setError).
  virtual DepthFramePtr produce(std::uint64_t sequence) = 0;
  // Time to wait after publishing frame `sequence`, at speed 1. Recorded sources override this
  // with their recorded gaps; the default is one nominal period.
  virtual double secondsAfter(std::uint64_t sequence) const;
  void setError(const std::string& message);
  void setEnded(const std::string& message);
  void setRunningMessage(const std::string& message);
  bool stopRequested() const { return stop_requested_.load(std::memory_order_relaxed); }

 private:
  void run();

  double rate_hz_;
  LatestSlot<DepthFrame> slot_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> paused_{false};
  std::atomic<int> pending_steps_{0};
  std::atomic<PlaybackPace> pace_;
  std::atomic<double> speed_factor_{1.0};
  std::atomic<std::uint64_t> frames_produced_{0};
  // Wakes the producer early from its pacing sleep (stop, step, unpause).
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::mutex listener_mutex_;
  FrameListener listener_;
  mutable std::mutex status_mutex_;
  SourceStatus status_;
};

// Sensor noise of a simulated source; Off = the exact rendered geometry.
enum class NoiseMode { Off = 0, KinectV2 };

// Options a user can give with a camera spec (the CLI's --fast and --loop, the GUI's menu).
enum class LoopMode { Once = 0, Loop };
struct CameraOptions {
  PlaybackPace pace = PlaybackPace::RecordedRate;
  LoopMode loop = LoopMode::Once;
  double rate_hz = 30.0;  // simulated sources; recorded ones without timestamps
  unsigned seed = 1;      // simulated noise
  // Simulated sources: Off renders the clean geometry (evaluation against the ground truth).
  NoiseMode noise = NoiseMode::KinectV2;
  // Simulated sources: draw the arm into the frames once one is attached (SimulatedCamera::setRobot).
  bool arm_visible = true;
};

// Creates a camera from a spec string such as "sim:box-static" or "seq:DIR".
// Returns null and fills *error with a sentence for a person when the spec cannot be opened.
std::unique_ptr<Camera> makeCamera(const std::string& spec, std::string* error);
std::unique_ptr<Camera> makeCamera(const std::string& spec, const CameraOptions& options, std::string* error);

// The spec strings a user can choose from, with a one-line description each.
struct CameraSpecHelp {
  std::string spec;
  std::string summary;
};
std::vector<CameraSpecHelp> cameraSpecs();

}  // namespace bath
