// Fuzzes the DMP parameters JSON reader (engine/dmp_json.h); what it accepts must round-trip.
#include "engine/dmp_json.h"
#include "fuzz_input.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string error;
  const auto params = bath::dmpFromJson(bath::fuzz::asString(data, size), &error);
  if (!params) {
    if (error.empty()) std::abort();
    return 0;
  }
  std::string again_error;
  const auto again = bath::dmpFromJson(bath::dmpToJson(*params), &again_error);
  if (!again || again->kind != params->kind || again->weights[0] != params->weights[0] ||
      again->centres != params->centres)
    std::abort();
  return 0;
}
