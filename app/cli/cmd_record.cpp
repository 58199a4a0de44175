// bathassist-cli record: records any camera to the own recording format (docs/recording-format.md).
#include "cli/command.h"

#include "devices/camera.h"
#include "devices/recorder.h"

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

namespace {

constexpr const char* kUsage =
    "usage: bathassist-cli record --camera SPEC --frames N --out DIR [--fast] [--loop] [--clean] [--timeout SECONDS]\n"
    "  Records N frames of the camera SPEC (see docs/devices.md: sim:box-static, sim:box-moving,\n"
    "  sim:back, seq:DIR, pcd:FILE, openni2[:URI]) into the new folder DIR.\n"
    "  --fast     replay a recorded source as fast as possible instead of at its recorded rate\n"
    "  --loop     loop a recorded source until N frames are recorded\n"
    "  --clean    simulated sources: no sensor noise (the exact rendered geometry)\n"
    "  --timeout  give up after this many seconds (default 60 + N/5)\n";

int runRecord(const bath::cli::Args& args) {
  using namespace bath;
  if (cli::hasFlag(args, "help")) {
    std::cout << kUsage;
    return 0;
  }
  std::string spec, frames_text, out;
  if (!cli::optionValue(args, "camera", &spec)) return cli::fail("record", "--camera SPEC is required");
  if (!cli::optionValue(args, "frames", &frames_text)) return cli::fail("record", "--frames N is required");
  if (!cli::optionValue(args, "out", &out) || out.empty()) return cli::fail("record", "--out DIR is required");
  long frames = 0;
  if (!cli::parseInt(frames_text, "--frames", &frames)) return 2;
  if (frames <= 0) return cli::fail("record", "--frames must be at least 1");
  double timeout_s = 60.0 + static_cast<double>(frames) / 5.0;
  std::string timeout_text;
  if (cli::optionValue(args, "timeout", &timeout_text) && !cli::parseDouble(timeout_text, "--timeout", &timeout_s))
    return 2;

  CameraOptions options;
  options.pace = cli::hasFlag(args, "fast") ? PlaybackPace::AsFastAsPossible : PlaybackPace::RecordedRate;
  options.loop = cli::hasFlag(args, "loop") ? LoopMode::Loop : LoopMode::Once;
  options.noise = cli::hasFlag(args, "clean") ? NoiseMode::Off : NoiseMode::KinectV2;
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

const bath::cli::Registrar kReg{"record", "record any camera to a recording folder", &runRecord};

}  // namespace
