// Records sessions into an SQLite database without slowing the caller: samples and events go into a
// bounded queue, and a writer thread commits them in one transaction at least every
// `commit_interval_ms` (250 ms by default). The database is in WAL mode with synchronous=NORMAL: a
// committed transaction survives the process being killed (kill -9), so a crash loses at most the
// records queued since the last commit (< 1 s). Schema: docs/researcher-guide.md.
#pragma once

#include "devices/session_records.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

struct sqlite3;

namespace bath {

struct SessionStoreConfig {
  int commit_interval_ms = 250;
  // Records waiting for the writer; beyond this new ones are dropped (and counted), never waited for.
  std::size_t queue_capacity = 65536;
};

class SessionStore {
 public:
  // Opens (creating when needed) the database and starts the writer thread. Null and a one-line
  // *error naming the file when it cannot be opened or is not a sessions database.
  static std::unique_ptr<SessionStore> open(const std::string& path, std::string* error,
                                            SessionStoreConfig config = {});
  ~SessionStore();  // commits what is queued, then closes
  SessionStore(const SessionStore&) = delete;
  SessionStore& operator=(const SessionStore&) = delete;

  // Inserts the session row now (before a run: it waits for the writer's current commit) and
  // returns its id, or 0 with *error.
  std::int64_t beginSession(const SessionInfo& info, std::string* error);
  // Queue a record for the writer; false when the queue is full (the record is dropped). Never
  // waits for SQLite; holds a mutex only to append.
  bool pushSample(const SessionSample& sample);
  bool pushEvent(const SessionEvent& event);
  // Queue the end of a session (end time now, and the reason).
  bool endSession(std::int64_t session_id, const std::string& reason);
  // Waits until everything queued so far is committed; false (with *error) if a commit failed.
  bool flush(std::string* error);

  std::uint64_t droppedRecords() const { return dropped_.load(std::memory_order_relaxed); }
  const std::string& path() const { return path_; }

 private:
  struct EndRecord {
    std::int64_t session_id;
    std::string ended_utc;
    std::string reason;
  };
  struct Batch {
    std::vector<SessionSample> samples;
    std::vector<SessionEvent> events;
    std::vector<EndRecord> ends;
    bool empty() const { return samples.empty() && events.empty() && ends.empty(); }
    std::size_t size() const { return samples.size() + events.size() + ends.size(); }
  };

  SessionStore(std::string path, sqlite3* db, SessionStoreConfig config);
  void writerLoop();
  // Writes one batch in one transaction; returns false and sets last_error_ on failure.
  bool commit(const Batch& batch);

  std::string path_;
  sqlite3* db_;
  SessionStoreConfig config_;
  std::mutex db_mutex_;  // the connection: writer commits and beginSession
  std::mutex queue_mutex_;
  std::condition_variable wake_;
  std::condition_variable committed_;
  Batch pending_;
  std::uint64_t queued_total_ = 0;     // records ever queued (queue_mutex_)
  std::uint64_t committed_total_ = 0;  // of which committed or failed (queue_mutex_)
  bool stop_ = false;
  bool flush_requested_ = false;  // wakes the writer before its interval is up
  std::string last_error_;  // queue_mutex_
  std::atomic<std::uint64_t> dropped_{0};
  std::thread writer_;
};

// Where the CLI and GUI keep sessions unless told otherwise: $BATH_SESSIONS_DB, else
// $XDG_DATA_HOME/bathassist/sessions.db, else ~/.local/share/bathassist/sessions.db.
std::string defaultSessionDbPath();

// Current UTC time as ISO 8601 with milliseconds, e.g. "2026-12-14T03:40:00.123Z".
std::string utcNowIso8601();

}  // namespace bath
