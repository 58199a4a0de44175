#include "devices/session_reader.h"

#include "devices/session_schema.h"
#include "engine/engine_state.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace bath {
namespace {

// The length of a UTF-8 sequence starting at s[i] (1 to 4), or 0 when it is not valid UTF-8
// (overlong forms, surrogates and code points above U+10FFFF included).
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto b = [&s](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > s.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

// A text column as valid UTF-8: a file from elsewhere may hold any bytes (or a BLOB) where the
// store writes text; bytes that are not UTF-8 become U+FFFD, NUL bytes are dropped.
std::string text(sqlite3_stmt* st, int col) {
  const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(st, col));
  if (!t) return "";
  const std::string raw(t, static_cast<std::size_t>(sqlite3_column_bytes(st, col)));
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size();) {
    const std::size_t n = utf8Length(raw, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      if (raw[i] != '\0') out.append(raw, i, n);
      i += n;
    }
  }
  return out;
}

// A finite number, or nothing: NULL, text, a BLOB and infinities (which SQLite can store) count as
// not recorded rather than being converted.
std::optional<double> number(sqlite3_stmt* st, int col) {
  const int type = sqlite3_column_type(st, col);
  if (type != SQLITE_INTEGER && type != SQLITE_FLOAT) return std::nullopt;
  const double v = sqlite3_column_double(st, col);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

double real(sqlite3_stmt* st, int col) { return number(st, col).value_or(std::nan("")); }

std::optional<std::int64_t> integer(sqlite3_stmt* st, int col) {
  if (sqlite3_column_type(st, col) != SQLITE_INTEGER) return std::nullopt;
  return sqlite3_column_int64(st, col);
}

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> numbers(sqlite3_stmt* st, int first) {
  Eigen::Matrix<double, N, 1> v;
  for (int k = 0; k < N; ++k) {
    const auto x = number(st, first + k);
    if (!x) return std::nullopt;
    v[k] = *x;
  }
  return v;
}

std::optional<Pose> pose(sqlite3_stmt* st, int first) {
  const auto v = numbers<7>(st, first);
  if (!v) return std::nullopt;
  const Eigen::Quaterniond q((*v)[6], (*v)[3], (*v)[4], (*v)[5]);
  // A quaternion of (near) zero length is no orientation.
  if (!(q.norm() > 1e-6) || !std::isfinite(q.norm())) return std::nullopt;
  Pose p;
  p.position = v->head<3>();
  p.orientation = q;
  return p;
}

std::optional<Eigen::Vector3d> vector3(sqlite3_stmt* st, int first) { return numbers<3>(st, first); }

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

// A sessions file may come from elsewhere (a copy, an import): the connection is read-only and
// also set up as SQLite's "Defense Against the Dark Arts" page advises for untrusted files.
void harden(sqlite3* db) {
  sqlite3_db_config(db, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
  // Views, triggers and defaults in a foreign schema may call only harmless SQL functions.
  sqlite3_db_config(db, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
  sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_TRIGGER, 0, nullptr);
  sqlite3_db_config(db, SQLITE_DBCONFIG_ENABLE_VIEW, 0, nullptr);
  // Settings and routine texts are kilobytes; 16 MiB bounds what one value may make us allocate.
  sqlite3_limit(db, SQLITE_LIMIT_LENGTH, 16 << 20);
  sqlite3_limit(db, SQLITE_LIMIT_SQL_LENGTH, 100000);
  sqlite3_limit(db, SQLITE_LIMIT_COLUMN, 100);
  sqlite3_limit(db, SQLITE_LIMIT_EXPR_DEPTH, 100);
  sqlite3_limit(db, SQLITE_LIMIT_ATTACHED, 0);
  // Corrupt b-tree pages are then reported as SQLITE_CORRUPT instead of being read as they are.
  sqlite3_exec(db, "PRAGMA cell_size_check=ON; PRAGMA mmap_size=0;", nullptr, nullptr, nullptr);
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
  harden(db);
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
    s.id = integer(st, 0).value_or(0);
    s.started_utc = text(st, 1);
    s.ended_utc = text(st, 2);
    s.end_reason = text(st, 3);
    s.experiment = text(st, 4);
    s.camera_spec = text(st, 5);
    s.arm_spec = text(st, 6);
    s.settings_json = text(st, 7);
    s.routine_json = text(st, 8);
    s.sample_count = integer(st, 9).value_or(0);
    s.event_count = integer(st, 10).value_or(0);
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
  // A database of an older schema (opened read-only, so not migrated) lacks the newer columns: they
  // read as NULL (schema 2 has no truth tangent, schema 1 no timing either).
  const std::string columns =
      "SELECT seq, t_s, frame, path_fraction, state,"
      " ref_x, ref_y, ref_z, ref_qx, ref_qy, ref_qz, ref_qw,"
      " exe_x, exe_y, exe_z, exe_qx, exe_qy, exe_qz, exe_qw,"
      " truth_nx, truth_ny, truth_nz, truth_px, truth_py, truth_pz, distance_m, ";
  const std::string rest = " FROM samples WHERE session_id = ? ORDER BY seq";
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, (columns + "cycle_ms, latency_ms, truth_tx, truth_ty, truth_tz" + rest).c_str(), -1, &st,
                         nullptr) != SQLITE_OK &&
      sqlite3_prepare_v2(db_, (columns + "cycle_ms, latency_ms, NULL, NULL, NULL" + rest).c_str(), -1, &st, nullptr) !=
          SQLITE_OK &&
      sqlite3_prepare_v2(db_, (columns + "NULL, NULL, NULL, NULL, NULL" + rest).c_str(), -1, &st, nullptr) != SQLITE_OK) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return out;
  }
  sqlite3_bind_int64(st, 1, session_id);
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    SessionSample s;
    s.session_id = session_id;
    s.seq = integer(st, 0).value_or(0);
    s.t_s = real(st, 1);
    s.frame = std::max<std::int64_t>(-1, integer(st, 2).value_or(-1));
    s.path_fraction = real(st, 3);
    s.state = internState(text(st, 4));
    s.reference = pose(st, 5);
    s.executed = pose(st, 12);
    s.truth_normal = vector3(st, 19);
    s.truth_point = vector3(st, 22);
    s.distance_m = real(st, 25);
    s.cycle_ms = real(st, 26);
    s.latency_ms = real(st, 27);
    s.truth_tangent = vector3(st, 28);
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
    e.t_s = real(st, 0);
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
