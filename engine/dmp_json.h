// Text (JSON) round-trip of DmpParameters for routine files, without Qt. Numbers are written with 17
// significant digits so that a saved primitive replays bit-identically.
#pragma once

#include "engine/dmp_parameters.h"

#include <optional>
#include <string>

namespace bath {

std::string dmpToJson(const DmpParameters& params);
// nullopt and a one-line *error ("dmp json: ...") naming the offset or the field at fault.
std::optional<DmpParameters> dmpFromJson(const std::string& text, std::string* error);

}  // namespace bath
