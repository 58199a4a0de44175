// A recording process killed with SIGKILL (no destructor, no flush) must leave a sound database:
// the session row and every event older than about a second before the kill are there, and
// PRAGMA integrity_check says "ok".
#include "devices/session_reader.h"
#include "devices/session_store.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace bath {
namespace {

constexpr int kEventPeriod_ms = 10;

// The child: records one event every 10 ms (and a sample per event) until it is killed. Never
// returns; nothing gtest-related runs in it.
[[noreturn]] void recordUntilKilled(const std::string& db, int ready_fd) {
  std::string error;
  auto store = SessionStore::open(db, &error);
  if (!store) _exit(3);
  SessionInfo info;
  info.experiment = "kill-test";
  const std::int64_t id = store->beginSession(info, &error);
  if (id == 0) _exit(4);
  // The clock starts before the parent's does, so the parent's "time of the kill" never runs ahead.
  const auto start = std::chrono::steady_clock::now();
  const char go = 'g';
  if (write(ready_fd, &go, 1) != 1) _exit(5);
  for (std::int64_t i = 0;; ++i) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(kEventPeriod_ms * i));
    // The time actually reached, not the nominal one: on a loaded machine the loop lags.
    const double t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    store->pushEvent({id, t_s, i == 0 ? SessionEventKind::Start : SessionEventKind::Note, std::to_string(i)});
    SessionSample s;
    s.session_id = id;
    s.seq = i;
    s.t_s = t_s;
    s.state = "running";
    store->pushSample(s);
  }
}

TEST(SessionStoreKill, AKilledRecorderLosesAtMostTheLastSecondAndLeavesASoundDatabase) {
  const auto dir = std::filesystem::temp_directory_path() / ("bath_kill_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string db = (dir / "killed.db").string();
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);

  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(fds[0]);
    recordUntilKilled(db, fds[1]);
  }
  close(fds[1]);
  char go = 0;
  ASSERT_EQ(read(fds[0], &go, 1), 1) << "the recorder did not start";
  close(fds[0]);
  const auto started = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  ASSERT_EQ(kill(child, SIGKILL), 0);
  const double killed_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the recorder exited by itself";

  std::string error;
  auto reader = SessionReader::open(db, &error);
  ASSERT_TRUE(reader) << error;
  EXPECT_EQ(reader->integrityCheck(), "ok");
  const auto sessions = reader->sessions(&error);
  ASSERT_EQ(sessions.size(), 1u) << error;
  EXPECT_EQ(sessions[0].experiment, "kill-test");
  EXPECT_TRUE(sessions[0].ended_utc.empty()) << "a killed session cannot have an end";

  const auto events = reader->events(sessions[0].id, &error);
  ASSERT_FALSE(events.empty()) << error;
  EXPECT_EQ(events.front().kind, SessionEventKind::Start);
  // Committed records form a prefix: nothing in the middle is lost.
  for (std::size_t i = 0; i < events.size(); ++i) ASSERT_EQ(events[i].reason, std::to_string(i));
  // At most the last second is lost (commits every 250 ms; the margin covers a loaded machine).
  const double last_t_s = events.back().t_s;
  EXPECT_GT(last_t_s, killed_after_s - 1.0) << "only " << events.size() << " events survived a kill after "
                                            << killed_after_s << " s";
  EXPECT_LE(last_t_s, killed_after_s + 0.5);  // sanity: the child's clock starts a little earlier
  // Each event's sample is queued right after it, so a commit may fall between the two.
  const auto samples = reader->samples(sessions[0].id, &error);
  EXPECT_LE(samples.size(), events.size() + 1);
  EXPECT_GE(samples.size() + 1, events.size());

  // The store opens again for writing after the crash (the WAL is recovered).
  auto store = SessionStore::open(db, &error);
  ASSERT_TRUE(store) << error;
  EXPECT_GT(store->beginSession({}, &error), sessions[0].id);
}

}  // namespace
}  // namespace bath
