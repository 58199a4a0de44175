// Sessions database round trip: what SessionStore writes, SessionReader reads back unchanged.
#include "devices/session_reader.h"
#include "devices/session_schema.h"
#include "devices/session_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

namespace bath {
namespace {

std::string freshDbPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bath_session_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  return path.string();
}

SessionSample sampleWithEverything(std::int64_t session, std::int64_t seq) {
  SessionSample s;
  s.session_id = session;
  s.seq = seq;
  s.t_s = 0.01 * static_cast<double>(seq);
  s.frame = seq / 3;
  s.path_fraction = 0.25;
  s.state = "running";
  Pose ref;
  ref.position = {0.1, -0.2, 0.8 + 0.001 * static_cast<double>(seq)};
  ref.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  s.reference = ref;
  Pose exe = ref;
  exe.position.x() += 0.002;
  s.executed = exe;
  s.truth_normal = Eigen::Vector3d(0.0, 0.0, -1.0);
  s.truth_point = Eigen::Vector3d(0.1, -0.2, 1.0);
  s.truth_tangent = Eigen::Vector3d(0.8, 0.6, 0.0);
  s.distance_m = 0.2;
  s.cycle_ms = 0.04 + 0.0001 * static_cast<double>(seq);
  if (seq % 3 == 0) s.latency_ms = 0.09;
  return s;
}

TEST(SessionStore, ASessionItsSamplesAndEventsReadBackAsWritten) {
  const std::string db = freshDbPath("round_trip.db");
  std::string error;
  std::int64_t id = 0;
  {
    auto store = SessionStore::open(db, &error);
    ASSERT_TRUE(store) << error;
    SessionInfo info;
    info.experiment = "static-box";
    info.camera_spec = "sim:box-static";
    info.arm_spec = "sim";
    info.settings_json = "{\"speed_m_s\":0.05}";
    info.routine_json = "{\"path\":\"sinusoid\"}";
    id = store->beginSession(info, &error);
    ASSERT_GT(id, 0) << error;
    store->pushEvent({id, 0.0, SessionEventKind::Start, "carer pressed start"});
    for (int i = 0; i < 500; ++i) ASSERT_TRUE(store->pushSample(sampleWithEverything(id, i)));
    SessionSample halted;  // a halted cycle: no reference, no arm, no truth
    halted.session_id = id;
    halted.seq = 500;
    halted.t_s = 5.0;
    halted.state = "halting";
    store->pushSample(halted);
    store->pushEvent({id, 5.0, SessionEventKind::Halt, "camera stale"});
    store->pushEvent({id, 5.5, SessionEventKind::Fault, "arm lost"});
    store->endSession(id, "stopped");
    ASSERT_TRUE(store->flush(&error)) << error;
    EXPECT_EQ(store->droppedRecords(), 0u);
  }
  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->integrityCheck(), "ok");
  const auto info = reader->session(id, &error);
  ASSERT_TRUE(info) << error;
  EXPECT_EQ(info->experiment, "static-box");
  EXPECT_EQ(info->camera_spec, "sim:box-static");
  EXPECT_EQ(info->settings_json, "{\"speed_m_s\":0.05}");
  EXPECT_EQ(info->routine_json, "{\"path\":\"sinusoid\"}");
  EXPECT_EQ(info->end_reason, "stopped");
  EXPECT_FALSE(info->started_utc.empty());
  EXPECT_FALSE(info->ended_utc.empty());
  EXPECT_EQ(info->sample_count, 501);
  EXPECT_EQ(info->event_count, 3);

  const auto samples = reader->samples(id, &error);
  ASSERT_EQ(samples.size(), 501u) << error;
  const SessionSample want = sampleWithEverything(id, 123);
  const SessionSample& got = samples[123];
  EXPECT_EQ(got.seq, 123);
  EXPECT_EQ(got.frame, 41);
  EXPECT_DOUBLE_EQ(got.t_s, want.t_s);
  EXPECT_STREQ(got.state, "running");
  ASSERT_TRUE(got.reference && got.executed && got.truth_normal && got.truth_point);
  EXPECT_TRUE(got.reference->position.isApprox(want.reference->position, 1e-15));
  EXPECT_TRUE(got.reference->orientation.isApprox(want.reference->orientation, 1e-15));
  EXPECT_TRUE(got.executed->position.isApprox(want.executed->position, 1e-15));
  EXPECT_TRUE(got.truth_normal->isApprox(*want.truth_normal));
  ASSERT_TRUE(got.truth_tangent);
  EXPECT_TRUE(got.truth_tangent->isApprox(*want.truth_tangent));
  EXPECT_DOUBLE_EQ(got.distance_m, 0.2);
  EXPECT_DOUBLE_EQ(got.cycle_ms, want.cycle_ms);
  EXPECT_DOUBLE_EQ(got.latency_ms, 0.09);
  EXPECT_TRUE(std::isnan(samples[124].latency_ms));  // no new frame on that cycle
  const SessionSample& last = samples.back();
  EXPECT_STREQ(last.state, "halting");
  EXPECT_FALSE(last.reference);
  EXPECT_FALSE(last.executed);
  EXPECT_FALSE(last.truth_normal);
  EXPECT_FALSE(last.truth_tangent);
  EXPECT_TRUE(std::isnan(last.distance_m));
  EXPECT_TRUE(std::isnan(last.cycle_ms));
  EXPECT_EQ(last.frame, -1);

  const auto events = reader->events(id, &error);
  ASSERT_EQ(events.size(), 3u) << error;
  EXPECT_EQ(events[0].kind, SessionEventKind::Start);
  EXPECT_EQ(events[1].kind, SessionEventKind::Halt);
  EXPECT_EQ(events[1].reason, "camera stale");
  EXPECT_EQ(events[2].kind, SessionEventKind::Fault);
}

TEST(SessionStore, TheDatabaseIsInWalModeSoReadersNeverBlockTheWriter) {
  const std::string db = freshDbPath("wal.db");
  std::string error;
  auto store = SessionStore::open(db, &error);
  ASSERT_TRUE(store) << error;
  EXPECT_TRUE(std::filesystem::exists(db + "-wal"));
  // A reader opened while the writer is live sees the committed session.
  const std::int64_t id = store->beginSession({}, &error);
  ASSERT_GT(id, 0);
  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->sessions(&error).size(), 1u);
}

TEST(SessionStore, RecordsAreCommittedWithinASecondWithoutAnyFlush) {
  const std::string db = freshDbPath("interval.db");
  std::string error;
  auto store = SessionStore::open(db, &error);
  ASSERT_TRUE(store) << error;
  const std::int64_t id = store->beginSession({}, &error);
  store->pushEvent({id, 0.0, SessionEventKind::Start, ""});
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->events(id, &error).size(), 1u);
}

TEST(SessionStore, AFullQueueDropsAndCountsRecordsInsteadOfWaiting) {
  const std::string db = freshDbPath("full.db");
  std::string error;
  SessionStoreConfig config;
  config.queue_capacity = 10;
  config.commit_interval_ms = 60000;  // the writer will not empty the queue during the test
  auto store = SessionStore::open(db, &error, config);
  ASSERT_TRUE(store) << error;
  int accepted = 0;
  for (int i = 0; i < 25; ++i) accepted += store->pushSample(sampleWithEverything(1, i)) ? 1 : 0;
  EXPECT_EQ(accepted, 10);
  EXPECT_EQ(store->droppedRecords(), 15u);
}

TEST(SessionStore, AFileThatIsNotADatabaseIsRefusedWithItsName) {
  const std::string path = freshDbPath("not_a_db.db");
  std::ofstream(path) << "this is a text file, not SQLite, and it is long enough to have a header.....\n";
  std::string error;
  EXPECT_FALSE(SessionStore::open(path, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(SessionReader::open(path, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  error.clear();
  EXPECT_FALSE(SessionReader::open(path + ".missing", &error));
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
}

// Runs SQL on a database file outside the store and reader; "" when it worked.
std::string rawSql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string why;
  if (sqlite3_open(path.c_str(), &db) == SQLITE_OK) {
    char* message = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) why = message ? message : "failed";
    sqlite3_free(message);
  } else {
    why = "cannot open";
  }
  sqlite3_close(db);
  return why;
}

int userVersion(const std::string& path) {
  sqlite3* db = nullptr;
  int version = -1;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, "PRAGMA user_version;", -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
      version = sqlite3_column_int(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return version;
}

// A database as the first release wrote it: schema version 1, samples without timing columns.
void writeVersionOneDatabase(const std::string& path) {
  const std::string why = rawSql(path, R"sql(
    CREATE TABLE sessions(id INTEGER PRIMARY KEY AUTOINCREMENT, started_utc TEXT NOT NULL, ended_utc TEXT,
      end_reason TEXT, experiment TEXT NOT NULL DEFAULT '', camera_spec TEXT NOT NULL DEFAULT '',
      arm_spec TEXT NOT NULL DEFAULT '', settings_json TEXT NOT NULL DEFAULT '{}',
      routine_json TEXT NOT NULL DEFAULT '{}');
    CREATE TABLE samples(session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
      seq INTEGER NOT NULL, t_s REAL NOT NULL, frame INTEGER, path_fraction REAL, state TEXT NOT NULL,
      ref_x REAL, ref_y REAL, ref_z REAL, ref_qx REAL, ref_qy REAL, ref_qz REAL, ref_qw REAL,
      exe_x REAL, exe_y REAL, exe_z REAL, exe_qx REAL, exe_qy REAL, exe_qz REAL, exe_qw REAL,
      truth_nx REAL, truth_ny REAL, truth_nz REAL, truth_px REAL, truth_py REAL, truth_pz REAL,
      distance_m REAL, PRIMARY KEY(session_id, seq)) WITHOUT ROWID;
    CREATE TABLE events(id INTEGER PRIMARY KEY AUTOINCREMENT,
      session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE, t_s REAL NOT NULL,
      kind TEXT NOT NULL CHECK(kind IN ('start','stop','halt','fault','note')), reason TEXT NOT NULL DEFAULT '');
    INSERT INTO sessions(started_utc, ended_utc, end_reason, experiment) VALUES
      ('2026-12-14T03:58:20.163Z', '2026-12-14T03:59:20.163Z', 'stopped', 'run');
    INSERT INTO samples(session_id, seq, t_s, state, ref_x, ref_y, ref_z, ref_qx, ref_qy, ref_qz, ref_qw, distance_m)
      VALUES(1, 0, 0.0, 'running', 0.1, 0.2, 0.8, 0, 0, 0, 1, 0.2), (1, 1, 0.01, 'running', 0.1, 0.2, 0.8, 0, 0, 0, 1, 0.2);
    PRAGMA user_version = 1;
  )sql");
  ASSERT_EQ(why, "");
}

TEST(SessionStore, AVersionOneDatabaseIsReadUnchangedAndUpgradedWhenRecordedInto) {
  const std::string db = freshDbPath("version_one.db");
  writeVersionOneDatabase(db);
  std::string error;
  {
    auto reader = SessionReader::open(db, &error);
    ASSERT_TRUE(reader) << error;
    const auto samples = reader->samples(1, &error);
    ASSERT_EQ(samples.size(), 2u) << error;
    EXPECT_TRUE(samples[1].reference);
    EXPECT_DOUBLE_EQ(samples[1].distance_m, 0.2);
    EXPECT_TRUE(std::isnan(samples[1].cycle_ms));
    EXPECT_TRUE(std::isnan(samples[1].latency_ms));
  }
  EXPECT_EQ(userVersion(db), 1);  // reading never changes the file

  std::int64_t id = 0;
  {
    auto store = SessionStore::open(db, &error);
    ASSERT_TRUE(store) << error;
    id = store->beginSession(SessionInfo{}, &error);
    ASSERT_EQ(id, 2) << error;
    for (int i = 0; i < 10; ++i) ASSERT_TRUE(store->pushSample(sampleWithEverything(id, i)));
    store->endSession(id, "stopped");
    ASSERT_TRUE(store->flush(&error)) << error;
  }
  EXPECT_EQ(userVersion(db), kSessionSchemaVersion);
  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->integrityCheck(), "ok");
  const auto old_samples = reader->samples(1, &error);
  ASSERT_EQ(old_samples.size(), 2u) << error;
  EXPECT_TRUE(std::isnan(old_samples[0].cycle_ms));
  EXPECT_TRUE(std::isnan(old_samples[0].path_fraction));  // NULL stays unknown
  EXPECT_FALSE(old_samples[1].truth_tangent);              // schema 1 knew no object frame
  const auto new_samples = reader->samples(id, &error);
  ASSERT_EQ(new_samples.size(), 10u) << error;
  EXPECT_DOUBLE_EQ(new_samples[3].cycle_ms, sampleWithEverything(id, 3).cycle_ms);
  EXPECT_DOUBLE_EQ(new_samples[3].latency_ms, 0.09);
  EXPECT_TRUE(new_samples[3].truth_tangent);
}

TEST(SessionStore, ADatabaseOfANewerSchemaIsRefusedAndLeftAlone) {
  const std::string db = freshDbPath("newer.db");
  writeVersionOneDatabase(db);
  ASSERT_EQ(rawSql(db, "PRAGMA user_version = " + std::to_string(kSessionSchemaVersion + 1) + ";"), "");
  std::string error;
  EXPECT_FALSE(SessionStore::open(db, &error));
  EXPECT_NE(error.find("newer"), std::string::npos) << error;
  EXPECT_NE(error.find(db), std::string::npos) << error;
  EXPECT_EQ(userVersion(db), kSessionSchemaVersion + 1);
}

}  // namespace
}  // namespace bath
