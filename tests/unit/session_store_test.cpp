// Sessions database round trip: what SessionStore writes, SessionReader reads back unchanged.
#include "devices/session_reader.h"
#include "devices/session_store.h"

#include <gtest/gtest.h>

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
  s.distance_m = 0.2;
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
  EXPECT_DOUBLE_EQ(got.distance_m, 0.2);
  const SessionSample& last = samples.back();
  EXPECT_STREQ(last.state, "halting");
  EXPECT_FALSE(last.reference);
  EXPECT_FALSE(last.executed);
  EXPECT_FALSE(last.truth_normal);
  EXPECT_TRUE(std::isnan(last.distance_m));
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

}  // namespace
}  // namespace bath
