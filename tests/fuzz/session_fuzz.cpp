// Fuzzes sessions database import (devices/session_reader.h): the input is written to a file and
// opened as a sessions database; every session is listed and, for the first few, the samples and
// events are read and the samples compared as `bathassist-cli report` does (engine/table_one.h).
// Seeds (corpus/session/, page size 512 to keep them small): a file written by SessionStore, as the
// store left it (WAL) and vacuumed; the same with non-UTF-8 text, BLOBs, text and infinity where
// numbers belong, a zero quaternion and a negative frame; cut in half; a cell pointer overwritten;
// an impossible page size; a schema-2 file with timing columns (one of them text).
#include "devices/session_reader.h"
#include "engine/table_one.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

// Text the reader hands back must be valid UTF-8 without NUL bytes.
bool validUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == 0) return false;
    const std::size_t n = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const std::string path =
      (fs::temp_directory_path() / ("bath-session-fuzz-" + std::to_string(getpid()) + ".db")).string();
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, ec);
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) std::abort();
  }
  std::string error;
  auto reader = bath::SessionReader::open(path, &error);
  if (!reader) {
    if (error.empty()) std::abort();
    return 0;
  }
  const auto sessions = reader->sessions(&error);
  int read = 0;
  for (const auto& s : sessions) {
    for (const std::string* t : {&s.started_utc, &s.ended_utc, &s.end_reason, &s.experiment, &s.camera_spec,
                                 &s.arm_spec, &s.settings_json, &s.routine_json})
      if (!validUtf8(*t)) std::abort();
    if (s.sample_count < 0 || s.event_count < 0) std::abort();
    // The first few sessions are read in full; the rest only listed (bounded work per input).
    if (++read > 4) continue;
    std::string why;
    const auto one = reader->session(s.id, &why);
    if (!one && why.empty()) std::abort();
    bath::TableOne table;
    for (const auto& sample : reader->samples(s.id, &why)) {
      if (sample.frame < -1) std::abort();
      if (!sample.reference || !sample.truth_normal) continue;
      const Eigen::Matrix3d ref = sample.reference->orientation.normalized().toRotationMatrix();
      if (!ref.allFinite()) std::abort();
      table.add(ref, bath::TableOne::normalOnlyTruthFrame(*sample.truth_normal, ref), sample.distance_m, false);
    }
    for (const auto& e : reader->events(s.id, &why))
      if (!validUtf8(e.reason)) std::abort();
  }
  (void)reader->integrityCheck();
  return 0;
}
