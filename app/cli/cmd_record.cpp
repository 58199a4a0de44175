// bathassist-cli record: records any camera to the own recording format (docs/recording-format.md).
#include "cli/command.h"

#include "devices/camera.h"
#include "devices/recorder.h"

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

namespace {

bath::cli::CommandSpec recordSpec() {
  using bath::cli::Range;
  return bath::cli::CommandSpec("record", "record any camera to a recording folder")
      .describe(
          "Records N frames of the camera SPEC (see docs/devices.md: sim:box-static, sim:box-moving,\n"
          "sim:back, seq:DIR, pcd:FILE, openni2[:URI]) into the new folder DIR.")
      .text("camera", "SPEC", "depth source")
      .required()
      .words(bath::cli::cameraWords())
      .integer("frames", "N", Range::closed(1, 10000000), "frames to record")
      .required()
      .text("out", "DIR", "the new recording folder")
      .required()
      .directories()
      .flag("fast", "replay a recorded source as fast as possible instead of at its recorded rate")
      .flag("loop", "loop a recorded source until N frames are recorded")
      .flag("clean", "simulated sources: no sensor noise (the exact rendered geometry)")
      .real("timeout", "SECONDS", Range::openClosed(0.0, 604800.0), "give up after this many seconds (default 60 + N/5)")
      .unit("s");
}

int runRecord(const bath::cli::ParsedArgs& args) {
  using namespace bath;
  const std::string spec = args.text("camera"), out = args.text("out");
  const long frames = static_cast<long>(args.integer("frames", 1));
  const double timeout_s = args.real("timeout", 60.0 + static_cast<double>(frames) / 5.0);

  CameraOptions options;
  options.pace = args.flag("fast") ? PlaybackPace::AsFastAsPossible : PlaybackPace::RecordedRate;
  options.loop = args.flag("loop") ? LoopMode::Loop : LoopMode::Once;
  options.noise = args.flag("clean") ? NoiseMode::Off : NoiseMode::KinectV2;
  std::string error;
  std::unique_ptr<Camera> camera = makeCamera(spec, options, &error);
  if (!camera) return cli::fail("record", error);
  std::unique_ptr<RecordingWriter> writer = RecordingWriter::create(out, camera->description(), &error);
  if (!writer) return cli::fail("record", error);

  Recorder recorder(std::move(writer));
  // Hand over exactly N frames; later ones (before the camera stops) are not part of the request.
  std::atomic<long> handed{0};
  camera->setFrameListener([&recorder, &handed, frames](const DepthFramePtr& frame) {
    if (handed.fetch_add(1) < frames) recorder.offer(frame);
  });
  camera->start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  SourceStatus status;
  bool timed_out = false;
  for (;;) {
    status = camera->status();
    if (handed.load() >= frames) break;
    if (status.state == SourceState::Ended || status.state == SourceState::Error) break;
    if (std::chrono::steady_clock::now() > deadline) {
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  camera->stop();
  camera->setFrameListener(nullptr);
  const bool written_ok = recorder.finish(&error);
  std::cout << "recorded " << recorder.written() << " of " << frames << " frames from " << spec << " to " << out
            << " (" << recorder.dropped() << " dropped)\n";
  if (!written_ok) return cli::fail("record", error);
  if (status.state == SourceState::Error) return cli::fail("record", status.message);
  if (timed_out) return cli::fail("record", "timed out after " + std::to_string(timeout_s) + " s");
  if (recorder.written() == 0) return cli::fail("record", "no frame recorded: " + status.message);
  if (recorder.dropped() > 0) {
    std::cerr << "bathassist-cli record: warning: " << recorder.dropped()
              << " frames dropped (the disk did not keep up)\n";
  }
  return 0;
}

const bath::cli::Registrar kReg{"record", &recordSpec, &runRecord};

}  // namespace
