// The SQL schema of the sessions database (documented in docs/researcher-guide.md), shared by the
// writer (SessionStore) and the reader (SessionReader).
#pragma once

#include <string>

struct sqlite3;

namespace bath {

// Version stored in PRAGMA user_version; bumped when a column changes meaning.
constexpr int kSessionSchemaVersion = 1;

// Idempotent: creates what is missing.
extern const char* const kSessionSchemaSql;

// Stamps a new database with kSessionSchemaVersion; false with *error for another version.
bool checkSessionSchemaVersion(sqlite3* db, std::string* error);

}  // namespace bath
