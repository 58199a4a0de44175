#include "devices/session_schema.h"

#include <sqlite3.h>

namespace bath {

// Poses are in the robot base frame (x y z metres, quaternion qx qy qz qw); truth vectors in the
// frame the reference pose is in. NULL = not known for that cycle.
const char* const kSessionSchemaSql = R"sql(
CREATE TABLE IF NOT EXISTS sessions(
  id            INTEGER PRIMARY KEY AUTOINCREMENT,
  started_utc   TEXT NOT NULL,
  ended_utc     TEXT,
  end_reason    TEXT,
  experiment    TEXT NOT NULL DEFAULT '',
  camera_spec   TEXT NOT NULL DEFAULT '',
  arm_spec      TEXT NOT NULL DEFAULT '',
  settings_json TEXT NOT NULL DEFAULT '{}',
  routine_json  TEXT NOT NULL DEFAULT '{}'
);
CREATE TABLE IF NOT EXISTS samples(
  session_id    INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  seq           INTEGER NOT NULL,
  t_s           REAL NOT NULL,
  frame         INTEGER,
  path_fraction REAL,
  state         TEXT NOT NULL,
  ref_x REAL, ref_y REAL, ref_z REAL, ref_qx REAL, ref_qy REAL, ref_qz REAL, ref_qw REAL,
  exe_x REAL, exe_y REAL, exe_z REAL, exe_qx REAL, exe_qy REAL, exe_qz REAL, exe_qw REAL,
  truth_nx REAL, truth_ny REAL, truth_nz REAL,
  truth_px REAL, truth_py REAL, truth_pz REAL,
  distance_m    REAL,
  cycle_ms      REAL,
  latency_ms    REAL,
  truth_tx REAL, truth_ty REAL, truth_tz REAL,
  PRIMARY KEY(session_id, seq)
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS events(
  id            INTEGER PRIMARY KEY AUTOINCREMENT,
  session_id    INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  t_s           REAL NOT NULL,
  kind          TEXT NOT NULL CHECK(kind IN ('start','stop','halt','fault','note')),
  reason        TEXT NOT NULL DEFAULT ''
);
CREATE INDEX IF NOT EXISTS events_by_session ON events(session_id, t_s);
)sql";

bool checkSessionSchemaVersion(sqlite3* db, std::string* error) {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA user_version;", -1, &st, nullptr) != SQLITE_OK) {
    *error = sqlite3_errmsg(db);
    return false;
  }
  int version = 0;
  if (sqlite3_step(st) == SQLITE_ROW) version = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  if (version == kSessionSchemaVersion) return true;
  const std::string stamp = "PRAGMA user_version = " + std::to_string(kSessionSchemaVersion) + ";";
  std::string sql;
  if (version == 0) {
    sql = stamp;  // a new database: kSessionSchemaSql has just created the current tables
  } else if (version == 1 || version == 2) {
    const std::string timing = version == 1 ? "ALTER TABLE samples ADD COLUMN cycle_ms REAL;"
                                              "ALTER TABLE samples ADD COLUMN latency_ms REAL;"
                                            : "";
    sql = "BEGIN IMMEDIATE;" + timing +
          "ALTER TABLE samples ADD COLUMN truth_tx REAL;"
          "ALTER TABLE samples ADD COLUMN truth_ty REAL;"
          "ALTER TABLE samples ADD COLUMN truth_tz REAL;" +
          stamp + "COMMIT;";
  } else {
    *error = "sessions database of schema version " + std::to_string(version) +
             ", written by a newer bathassist (this one reads and writes up to version " +
             std::to_string(kSessionSchemaVersion) + ")";
    return false;
  }
  char* message = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) == SQLITE_OK) return true;
  *error = message ? message : sqlite3_errmsg(db);
  sqlite3_free(message);
  sqlite3_exec(db, "ROLLBACK;", nullptr, nullptr, nullptr);  // harmless when no transaction is open
  return false;
}

}  // namespace bath
