// The SQL schema of the sessions database (documented in docs/researcher-guide.md), shared by the
// writer (SessionStore) and the reader (SessionReader).
#pragma once

#include <string>

struct sqlite3;

namespace bath {

// Version stored in PRAGMA user_version; bumped when a column is added or changes meaning.
// 1: the first; 2: samples.cycle_ms and samples.latency_ms (engine timing) added; 3: samples.truth_tx,
// truth_ty, truth_tz (the object's own in-plane direction of the path, for the yaw of Table I) added.
constexpr int kSessionSchemaVersion = 3;

// Idempotent: creates what is missing (a new database gets the current columns).
extern const char* const kSessionSchemaSql;

// Stamps a new database with kSessionSchemaVersion and brings an older one up to it (adding the
// columns in one transaction; its sessions read as before, with unknown values for the new
// columns); false with *error for a newer version, which this program does not write into.
bool checkSessionSchemaVersion(sqlite3* db, std::string* error);

}  // namespace bath
