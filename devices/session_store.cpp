#include "devices/session_store.h"

#include "devices/session_schema.h"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <ctime>

namespace bath {
namespace {

// Binds an optional double: NULL for NaN, so "unknown" is SQL NULL rather than a number.
void bindReal(sqlite3_stmt* st, int index, double v) {
  if (std::isfinite(v)) sqlite3_bind_double(st, index, v);
  else sqlite3_bind_null(st, index);
}

// Binds 7 columns (x, y, z, qx, qy, qz, qw) from `first`.
void bindPose(sqlite3_stmt* st, int first, const std::optional<Pose>& pose) {
  for (int k = 0; k < 7; ++k) {
    if (!pose) {
      sqlite3_bind_null(st, first + k);
      continue;
    }
    const double v = k < 3 ? pose->position[k] : pose->orientation.coeffs()[k - 3];  // coeffs = x y z w
    bindReal(st, first + k, v);
  }
}

void bindVector(sqlite3_stmt* st, int first, const std::optional<Eigen::Vector3d>& v) {
  for (int k = 0; k < 3; ++k) {
    if (v) bindReal(st, first + k, (*v)[k]);
    else sqlite3_bind_null(st, first + k);
  }
}

bool exec(sqlite3* db, const char* sql, std::string* error) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) == SQLITE_OK) return true;
  *error = message ? message : sqlite3_errmsg(db);
  sqlite3_free(message);
  return false;
}

}  // namespace

std::string utcNowIso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[96];  // room for any int the format could print: -Wformat-truncation
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return text;
}

std::string defaultSessionDbPath() {
  if (const char* explicit_path = std::getenv("BATH_SESSIONS_DB"); explicit_path && *explicit_path) return explicit_path;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return std::string(xdg) + "/bathassist/sessions.db";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/share/bathassist/sessions.db";
}

const char* sessionEventKindName(SessionEventKind kind) {
  switch (kind) {
    case SessionEventKind::None: return "none";
    case SessionEventKind::Start: return "start";
    case SessionEventKind::Stop: return "stop";
    case SessionEventKind::Halt: return "halt";
    case SessionEventKind::Fault: return "fault";
    case SessionEventKind::Note: return "note";
  }
  return "none";
}

std::unique_ptr<SessionStore> SessionStore::open(const std::string& path, std::string* error,
                                                 SessionStoreConfig config) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                      nullptr) != SQLITE_OK) {
    *error = "session database " + path + ": " + (db ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_close(db);
    return nullptr;
  }
  sqlite3_busy_timeout(db, 2000);
  std::string why;
  // WAL: readers (report, the GUI) never block the writer; NORMAL: a commit is durable against a
  // process crash (the WAL is written before COMMIT returns), only an OS crash can lose the last ones.
  if (!exec(db, "PRAGMA journal_mode=WAL;", &why) || !exec(db, "PRAGMA synchronous=NORMAL;", &why) ||
      !exec(db, "PRAGMA foreign_keys=ON;", &why) || !exec(db, kSessionSchemaSql, &why) ||
      !checkSessionSchemaVersion(db, &why)) {
    *error = "session database " + path + ": " + why;
    sqlite3_close(db);
    return nullptr;
  }
  return std::unique_ptr<SessionStore>(new SessionStore(path, db, config));
}

SessionStore::SessionStore(std::string path, sqlite3* db, SessionStoreConfig config)
    : path_(std::move(path)), db_(db), config_(config) {
  writer_ = std::thread([this] { writerLoop(); });
}

SessionStore::~SessionStore() {
  {
    std::lock_guard<std::mutex> lock(queue_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
  sqlite3_close(db_);
}

std::int64_t SessionStore::beginSession(const SessionInfo& info, std::string* error) {
  std::lock_guard<std::mutex> lock(db_mutex_);
  sqlite3_stmt* st = nullptr;
  const char* sql =
      "INSERT INTO sessions(started_utc, experiment, camera_spec, arm_spec, settings_json, routine_json)"
      " VALUES(?,?,?,?,?,?)";
  if (sqlite3_prepare_v2(db_, sql, -1, &st, nullptr) != SQLITE_OK) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return 0;
  }
  const std::string started = info.started_utc.empty() ? utcNowIso8601() : info.started_utc;
  const std::string* texts[] = {&started, &info.experiment, &info.camera_spec, &info.arm_spec, &info.settings_json,
                                &info.routine_json};
  for (int i = 0; i < 6; ++i) sqlite3_bind_text(st, i + 1, texts[i]->c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) {
    *error = "session database " + path_ + ": " + sqlite3_errmsg(db_);
    return 0;
  }
  return sqlite3_last_insert_rowid(db_);
}

bool SessionStore::pushSample(const SessionSample& sample) {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  if (pending_.size() >= config_.queue_capacity) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  pending_.samples.push_back(sample);
  ++queued_total_;
  return true;
}

bool SessionStore::pushEvent(const SessionEvent& event) {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  if (pending_.size() >= config_.queue_capacity) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  pending_.events.push_back(event);
  ++queued_total_;
  return true;
}

bool SessionStore::endSession(std::int64_t session_id, const std::string& reason) {
  std::lock_guard<std::mutex> lock(queue_mutex_);
  // The end is never dropped for a full queue: it is one small record and says the run is over.
  pending_.ends.push_back({session_id, utcNowIso8601(), reason});
  ++queued_total_;
  return true;
}

bool SessionStore::flush(std::string* error) {
  std::unique_lock<std::mutex> lock(queue_mutex_);
  const std::uint64_t target = queued_total_;
  flush_requested_ = true;
  wake_.notify_all();
  committed_.wait(lock, [&] { return committed_total_ >= target; });
  if (!last_error_.empty()) {
    if (error) *error = last_error_;
    return false;
  }
  return true;
}

void SessionStore::writerLoop() {
  Batch batch;
  for (;;) {
    bool stopping = false;
    {
      std::unique_lock<std::mutex> lock(queue_mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(config_.commit_interval_ms),
                     [this] { return stop_ || flush_requested_; });
      stopping = stop_;
      flush_requested_ = false;
      // The two batches trade places: their vectors keep their capacity, so once warm a push
      // appends without allocating.
      std::swap(batch, pending_);
    }
    const std::size_t n = batch.size();
    if (n > 0) {
      const bool ok = commit(batch);
      std::lock_guard<std::mutex> lock(queue_mutex_);
      committed_total_ += n;
      if (!ok && last_error_.empty()) last_error_ = "session database " + path_ + ": commit failed";
    }
    batch.samples.clear();
    batch.events.clear();
    batch.ends.clear();
    committed_.notify_all();
    if (stopping) {
      std::lock_guard<std::mutex> lock(queue_mutex_);
      if (pending_.empty()) return;
    }
  }
}

bool SessionStore::commit(const Batch& batch) {
  std::lock_guard<std::mutex> lock(db_mutex_);
  std::string why;
  if (!exec(db_, "BEGIN IMMEDIATE;", &why)) {
    std::lock_guard<std::mutex> q(queue_mutex_);
    last_error_ = "session database " + path_ + ": " + why;
    return false;
  }
  bool ok = true;
  sqlite3_stmt* st = nullptr;
  if (!batch.samples.empty()) {
    const char* sql =
        "INSERT OR REPLACE INTO samples(session_id, seq, t_s, frame, path_fraction, state,"
        " ref_x, ref_y, ref_z, ref_qx, ref_qy, ref_qz, ref_qw,"
        " exe_x, exe_y, exe_z, exe_qx, exe_qy, exe_qz, exe_qw,"
        " truth_nx, truth_ny, truth_nz, truth_px, truth_py, truth_pz, distance_m, cycle_ms, latency_ms,"
        " truth_tx, truth_ty, truth_tz)"
        " VALUES(?,?,?,?,?,?, ?,?,?,?,?,?,?, ?,?,?,?,?,?,?, ?,?,?,?,?,?, ?,?,?, ?,?,?)";
    ok = sqlite3_prepare_v2(db_, sql, -1, &st, nullptr) == SQLITE_OK;
    for (std::size_t i = 0; ok && i < batch.samples.size(); ++i) {
      const SessionSample& s = batch.samples[i];
      sqlite3_bind_int64(st, 1, s.session_id);
      sqlite3_bind_int64(st, 2, s.seq);
      sqlite3_bind_double(st, 3, s.t_s);
      if (s.frame >= 0) sqlite3_bind_int64(st, 4, s.frame);
      else sqlite3_bind_null(st, 4);
      bindReal(st, 5, s.path_fraction);
      sqlite3_bind_text(st, 6, s.state ? s.state : "", -1, SQLITE_STATIC);
      bindPose(st, 7, s.reference);
      bindPose(st, 14, s.executed);
      bindVector(st, 21, s.truth_normal);
      bindVector(st, 24, s.truth_point);
      bindReal(st, 27, s.distance_m);
      bindReal(st, 28, s.cycle_ms);
      bindReal(st, 29, s.latency_ms);
      bindVector(st, 30, s.truth_tangent);
      ok = sqlite3_step(st) == SQLITE_DONE;
      sqlite3_reset(st);
    }
    sqlite3_finalize(st);
  }
  if (ok && !batch.events.empty()) {
    ok = sqlite3_prepare_v2(db_, "INSERT INTO events(session_id, t_s, kind, reason) VALUES(?,?,?,?)", -1, &st,
                            nullptr) == SQLITE_OK;
    for (std::size_t i = 0; ok && i < batch.events.size(); ++i) {
      const SessionEvent& e = batch.events[i];
      sqlite3_bind_int64(st, 1, e.session_id);
      sqlite3_bind_double(st, 2, e.t_s);
      sqlite3_bind_text(st, 3, sessionEventKindName(e.kind), -1, SQLITE_STATIC);
      sqlite3_bind_text(st, 4, e.reason.c_str(), -1, SQLITE_TRANSIENT);
      ok = sqlite3_step(st) == SQLITE_DONE;
      sqlite3_reset(st);
    }
    sqlite3_finalize(st);
  }
  if (ok && !batch.ends.empty()) {
    ok = sqlite3_prepare_v2(db_, "UPDATE sessions SET ended_utc = ?, end_reason = ? WHERE id = ?", -1, &st,
                            nullptr) == SQLITE_OK;
    for (std::size_t i = 0; ok && i < batch.ends.size(); ++i) {
      sqlite3_bind_text(st, 1, batch.ends[i].ended_utc.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(st, 2, batch.ends[i].reason.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_int64(st, 3, batch.ends[i].session_id);
      ok = sqlite3_step(st) == SQLITE_DONE;
      sqlite3_reset(st);
    }
    sqlite3_finalize(st);
  }
  if (!ok) {
    const std::string message = sqlite3_errmsg(db_);
    exec(db_, "ROLLBACK;", &why);
    std::lock_guard<std::mutex> q(queue_mutex_);
    last_error_ = "session database " + path_ + ": " + message;
    return false;
  }
  if (!exec(db_, "COMMIT;", &why)) {
    exec(db_, "ROLLBACK;", &why);
    std::lock_guard<std::mutex> q(queue_mutex_);
    last_error_ = "session database " + path_ + ": " + why;
    return false;
  }
  return true;
}

}  // namespace bath
