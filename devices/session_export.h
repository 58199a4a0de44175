// What `bathassist-cli report` and the GUI's session browser show of a recorded session: the
// per-sample CSV (Euler angles and errors by engine/table_one.h's conventions), and the report
// text (summary, halts and faults, Table I when the samples carry ground truth).
#pragma once

#include "devices/session_records.h"
#include "engine/table_one.h"

#include <optional>
#include <string>
#include <vector>

namespace bath {

// Roll, pitch and yaw of one sample: the reference's, the truth frame's (the true normal with the
// reference's tangent) and the executed pose's; absent where the sample lacks what they need.
struct SampleAngles {
  std::optional<RollPitchYaw> reference;
  std::optional<RollPitchYaw> truth;
  std::optional<RollPitchYaw> executed;
};
SampleAngles sampleAngles(const SessionSample& sample);

// The header line of the CSV (no newline).
extern const char* const kSessionCsvHeader;

// Writes every sample as CSV; false with *error naming the file.
bool writeSessionCsv(const std::string& path, const std::vector<SessionSample>& samples, std::string* error);

// The report of a session as `bathassist-cli report` prints it. `csv_line` (e.g. "wrote N samples
// to FILE") goes after the events, before the table; empty for none. *has_table says whether Table I
// could be computed.
std::string sessionReportText(const SessionInfo& info, const std::vector<SessionSample>& samples,
                              const std::vector<SessionEvent>& events, const std::string& csv_line,
                              bool* has_table = nullptr);

}  // namespace bath
