// Fuzzes the recording manifest (docs/recording-format.md). Frames named by the manifest are then
// looked up in a folder that does not exist, which must fail by name too.
#include "devices/recording_sequence.h"
#include "fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto seq = bath::RecordingSequence::parseManifest(bath::fuzz::asString(data, size),
                                                          "/nonexistent-bath-fuzz-recording", &error);
  if (!seq) {
    if (error.empty()) std::abort();
    return 0;
  }
  if (seq->size() == 0 || !seq->intrinsics().plausible()) std::abort();
  (void)seq->description();
  for (std::size_t i = 0; i < seq->size(); ++i) (void)seq->recordedTime_s(i);
  error.clear();
  if (seq->read(0, &error) || error.empty()) std::abort();
  return 0;
}
