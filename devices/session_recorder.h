// Records the streaming engine into the sessions database without slowing it: the engine pushes a
// CycleRecord per cycle and its events into an EngineRecordSink (wait-free SPSC queues); a recorder
// thread drains them every 20 ms, adds the ground truth under the reference pose when the frame has
// one (engine/frame_truth_probe.h), and hands samples and events to SessionStore (which commits every
// 250 ms). The same converted cycles feed the GUI's live plots, recording or not.
//
// Session lifecycle: begin() opens one (a start event); it ends by itself when the engine is held
// at rest after a Stop ("stopped") or at the end of the routine ("completed"), or by end().
#pragma once

#include "devices/session_records.h"
#include "devices/session_store.h"
#include "engine/cycle_record.h"

#include <Eigen/Geometry>

#include <atomic>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace bath {

struct SessionRecorderConfig {
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
  int poll_ms = 20;
  std::size_t live_capacity = 8192;  // converted cycles kept for takeLive(); the oldest go first
};

// One engine cycle as the recorder stored it (its timing is in the sample), on a continuous clock.
struct RecordedCycle {
  SessionSample sample;  // t_s: since the session began; clock_s when no session was open
  double clock_s = 0.0;  // the cycle's engine time (steady clock, seconds): a continuous time axis
};

class SessionRecorder {
 public:
  explicit SessionRecorder(SessionRecorderConfig config = {});
  ~SessionRecorder();  // ends an open session ("the program closed"), commits, stops the thread
  SessionRecorder(const SessionRecorder&) = delete;
  SessionRecorder& operator=(const SessionRecorder&) = delete;

  // Give this to Engine::setRecordSink before the engine's thread starts.
  EngineRecordSink* sink() { return sink_.get(); }

  // Opens the database; false with *error (then sessions are not recorded, live cycles still flow).
  bool openStore(const std::string& path, std::string* error);
  bool recording() const { return store_ != nullptr; }
  std::string storePath() const { return store_ ? store_->path() : std::string(); }

  // Begins a session now (info.started_utc is set by the store); its id, or 0 with *error (no
  // database, or the insert failed). An open session is ended first ("replaced by a new session").
  std::int64_t begin(const SessionInfo& info, std::string* error);
  // Ends the open session with a stop event and `reason`; nothing when none is open.
  void end(const std::string& reason);
  std::int64_t activeSession() const { return active_.load(std::memory_order_acquire); }

  // The cycles converted since the last call (at most live_capacity), oldest first.
  std::vector<RecordedCycle> takeLive();

  // Waits until the recorder thread has handed on everything queued so far and the store committed it.
  bool flush(std::string* error);

  std::uint64_t samplesRecorded() const { return samples_recorded_.load(std::memory_order_relaxed); }
  // Records lost: the engine's queues were full, or the store's queue was.
  std::uint64_t droppedRecords() const;

 private:
  void threadMain();
  void drain();
  void convert(const CycleRecord& r);
  void event(const EngineEvent& e);
  void endLocked(const std::string& reason, Clock::time_point when);  // session_mutex_ held

  SessionRecorderConfig config_;
  std::unique_ptr<EngineRecordSink> sink_;
  std::unique_ptr<SessionStore> store_;

  std::mutex session_mutex_;  // the fields below, and the drain
  std::atomic<std::int64_t> active_{0};
  Clock::time_point session_start_{};
  std::int64_t next_seq_ = 0;
  bool seen_moving_ = false;
  std::atomic<std::uint64_t> samples_recorded_{0};
  std::atomic<std::uint64_t> store_dropped_{0};

  std::mutex live_mutex_;
  std::deque<RecordedCycle> live_;

  std::atomic<bool> quit_{false};
  std::thread thread_;
};

// The event kind a halt of the engine is recorded as: a device or timing fault (arm lost, camera
// stopped, cycle overrun) is a fault, everything else a halt.
SessionEventKind sessionEventKindFor(HaltReason reason);

}  // namespace bath
