// Fuzzes the routine file reader (engine/routine.h, `bathassist-cli run --routine FILE`).
#include "engine/routine.h"
#include "fuzz_input.h"

#include <cmath>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto routine = bath::parseRoutineJson(bath::fuzz::asString(data, size), "fuzz.json", &error);
  if (!routine) {
    if (error.empty()) std::abort();
    return 0;
  }
  // Whatever a routine file says, the values that reach the engine must be usable numbers.
  if (!std::isfinite(routine->speed_m_s) || !std::isfinite(routine->duration_s) ||
      !std::isfinite(routine->standoff_m) || routine->repetitions < 1)
    std::abort();
  return 0;
}
