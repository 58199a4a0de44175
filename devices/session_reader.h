// Reads a sessions database written by SessionStore (for `bathassist-cli sessions` / `report` and
// tests). Opens read-only, so it can read while a run is still recording (WAL mode).
#pragma once

#include "devices/session_records.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace bath {

class SessionReader {
 public:
  // Null and a one-line *error naming the file when it is missing or not a sessions database.
  static std::unique_ptr<SessionReader> open(const std::string& path, std::string* error);
  ~SessionReader();
  SessionReader(const SessionReader&) = delete;
  SessionReader& operator=(const SessionReader&) = delete;

  // Every session, oldest first, with sample and event counts. Empty with *error on failure.
  std::vector<SessionInfo> sessions(std::string* error);
  std::optional<SessionInfo> session(std::int64_t id, std::string* error);
  // Samples in seq order. Truth and poses are nullopt where the database holds NULL.
  std::vector<SessionSample> samples(std::int64_t session_id, std::string* error);
  std::vector<SessionEvent> events(std::int64_t session_id, std::string* error);
  // The text of PRAGMA integrity_check ("ok" for a sound file).
  std::string integrityCheck();

 private:
  SessionReader(std::string path, sqlite3* db) : path_(std::move(path)), db_(db) {}
  std::vector<SessionInfo> query(const char* where, std::int64_t id, std::string* error);

  std::string path_;
  sqlite3* db_;
};

}  // namespace bath
