#include "devices/session_reader.h"

#include "devices/session_schema.h"
#include "engine/engine_state.h"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>

namespace bath {
namespace {

std::string text(sqlite3_stmt* st, int col) {
  const unsigned char* t = sqlite3_column_text(st, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

double real(sqlite3_stmt* st, int col) {
  return sqlite3_column_type(st, col) == SQLITE_NULL ? std::nan("") : sqlite3_column_double(st, col);
}

bool allPresent(sqlite3_stmt* st, int first, int n) {
  for (int k = 0; k < n; ++k)
    if (sqlite3_column_type(st, first + k) == SQLITE_NULL) return false;
  return true;
}

std::optional<Pose> pose(sqlite3_stmt* st, int first) {
  if (!allPresent(st, first, 7)) return std::nullopt;
  Pose p;
  p.position = {real(st, first), real(st, first + 1), real(st, first + 2)};
  p.orientation = Eigen::Quaterniond(real(st, first + 6), real(st, first + 3), real(st, first + 4), real(st, first + 5));
  return p;
}

std::optional<Eigen::Vector3d> vector3(sqlite3_stmt* st, int first) {
  if (!allPresent(st, first, 3)) return std::nullopt;
  return Eigen::Vector3d(real(st, first), real(st, first + 1), real(st, first + 2));
}

// SessionSample::state is a static string; the reader hands back static texts too: the engine's
// state names (engineStateName) and the evaluation's own.
const char* internState(const std::string& s) {
  for (int i = static_cast<int>(EngineState::Stopped); i <= static_cast<int>(EngineState::Finished); ++i) {
    const char* name = engineStateName(static_cast<EngineState>(i));
    if (s == name) return name;
  }
  if (s == kEvaluationState) return kEvaluationState;
  return "other";
}

SessionEventKind kindFromName(const std::string& s) {
  for (SessionEventKind k : {SessionEventKind::Start, SessionEventKind::Stop, SessionEventKind::Halt,
                             SessionEventKind::Fault, SessionEventKind::Note})
    if (s == sessionEventKindName(k)) return k;
  return SessionEventKind::None;
}

}  // namespace

std::unique_ptr<SessionReader> SessionReader::open(const std::string& path, std::string* error) {
  if (!std::filesystem::is_regular_file(path)) {
    *error = "session database " + path + ": no such file";
    return nullptr;
  }
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    *error = "session database " + path + ": " + (db ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_close(db);
    return nullptr;
  }
  sqlite3_busy_timeout(db, 2000);
  sqlite3_stmt* st = nullptr;
  const bool has_table =
      sqlite3_prepare_v2(db, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name IN ('sessions','samples','events')",
                         -1, &st, nullptr) == SQLITE_OK &&
      sqlite3_step(st) == SQLITE_ROW && sqlite3_column_int(st, 0) == 3;
  const std::string why = sqlite3_errmsg(db);
  sqlite3_finalize(st);
  if (!has_table) {
    *error = "session database " + path + ": not a bathassist sessions database" +
             (why == "not an error" ? std::string() : " (" + why + ")");
    sqlite3_close(db);
    return nullptr;
  }
  return std::unique_ptr<SessionReader>(new SessionReader(path, db));
}

SessionReader::~SessionReader() { sqlite3_close(db_); }

std::vector<SessionInfo> SessionReader::query(const char* where, std::int64_t id, std::string* error) {
  std::vector<SessionInfo> out;
  const std::string sql =
      std::string("SELECT s.id, s.started_utc, s.ended_utc, s.end_reason, s.experiment, s.camera_spec, s.arm_spec,"
                  " s.settings_json, s.routine_json,"
                  " (SELECT count(*) FROM samples WHERE session_id = s.id),"
                  " (SELECT count(*) FROM events WHERE session_id = s.id) FROM sessions s ") +
      where + " ORDER BY s.id";
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return out;
  }
  if (id != 0) sqlite3_bind_int64(st, 1, id);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    SessionInfo s;
    s.id = sqlite3_column_int64(st, 0);
    s.started_utc = text(st, 1);
    s.ended_utc = text(st, 2);
    s.end_reason = text(st, 3);
    s.experiment = text(st, 4);
    s.camera_spec = text(st, 5);
    s.arm_spec = text(st, 6);
    s.settings_json = text(st, 7);
    s.routine_json = text(st, 8);
    s.sample_count = sqlite3_column_int64(st, 9);
    s.event_count = sqlite3_column_int64(st, 10);
    out.push_back(std::move(s));
  }
  if (rc != SQLITE_DONE) *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  return out;
}

std::vector<SessionInfo> SessionReader::sessions(std::string* error) { return query("", 0, error); }

std::optional<SessionInfo> SessionReader::session(std::int64_t id, std::string* error) {
  std::string why;
  auto rows = query("WHERE s.id = ?1", id, &why);
  if (!why.empty()) {
    *error = why;
    return std::nullopt;
  }
  if (rows.empty()) {
    *error = "session database " + path_ + ": no session " + std::to_string(id);
    return std::nullopt;
  }
  return rows.front();
}

std::vector<SessionSample> SessionReader::samples(std::int64_t session_id, std::string* error) {
  std::vector<SessionSample> out;
  const char* sql =
      "SELECT seq, t_s, frame, path_fraction, state,"
      " ref_x, ref_y, ref_z, ref_qx, ref_qy, ref_qz, ref_qw,"
      " exe_x, exe_y, exe_z, exe_qx, exe_qy, exe_qz, exe_qw,"
      " truth_nx, truth_ny, truth_nz, truth_px, truth_py, truth_pz, distance_m"
      " FROM samples WHERE session_id = ? ORDER BY seq";
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &st, nullptr) != SQLITE_OK) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return out;
  }
  sqlite3_bind_int64(st, 1, session_id);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    SessionSample s;
    s.session_id = session_id;
    s.seq = sqlite3_column_int64(st, 0);
    s.t_s = sqlite3_column_double(st, 1);
    s.frame = sqlite3_column_type(st, 2) == SQLITE_NULL ? -1 : sqlite3_column_int64(st, 2);
    s.path_fraction = real(st, 3);
    s.state = internState(text(st, 4));
    s.reference = pose(st, 5);
    s.executed = pose(st, 12);
    s.truth_normal = vector3(st, 19);
    s.truth_point = vector3(st, 22);
    s.distance_m = real(st, 25);
    out.push_back(s);
  }
  if (rc != SQLITE_DONE) *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  return out;
}

std::vector<SessionEvent> SessionReader::events(std::int64_t session_id, std::string* error) {
  std::vector<SessionEvent> out;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT t_s, kind, reason FROM events WHERE session_id = ? ORDER BY id", -1, &st,
                         nullptr) != SQLITE_OK) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return out;
  }
  sqlite3_bind_int64(st, 1, session_id);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    SessionEvent e;
    e.session_id = session_id;
    e.t_s = sqlite3_column_double(st, 0);
    e.kind = kindFromName(text(st, 1));
    e.reason = text(st, 2);
    out.push_back(std::move(e));
  }
  if (rc != SQLITE_DONE) *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  return out;
}

std::string SessionReader::integrityCheck() {
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "PRAGMA integrity_check;", -1, &st, nullptr) != SQLITE_OK) return sqlite3_errmsg(db_);
  std::string result;
  while (sqlite3_step(st) == SQLITE_ROW) {
    if (!result.empty()) result += "; ";
    result += text(st, 0);
  }
  sqlite3_finalize(st);
  return result;
}

}  // namespace bath
