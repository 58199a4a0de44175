#include "devices/session_recorder.h"

#include "engine/frame_truth_probe.h"
#include "engine/table_one.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>

namespace bath {
namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

SessionEventKind sessionEventKindFor(HaltReason reason) {
  switch (reason) {
    case HaltReason::ArmDisconnected:
    case HaltReason::StaleCamera:
    case HaltReason::CycleOverrun: return SessionEventKind::Fault;
    default: return SessionEventKind::Halt;
  }
}

SessionRecorder::SessionRecorder(SessionRecorderConfig config)
    : config_(config), sink_(std::make_unique<EngineRecordSink>()) {
  thread_ = std::thread([this] { threadMain(); });
}

SessionRecorder::~SessionRecorder() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
  drain();
  end("the program was closed");
  if (store_) {
    std::string error;
    store_->flush(&error);
  }
}

bool SessionRecorder::openStore(const std::string& path, std::string* error) {
  std::lock_guard<std::mutex> lock(session_mutex_);
  if (active_.load() != 0) {
    if (error) *error = "a session is being recorded";
    return false;
  }
  // The default place (~/.local/share/bathassist) may not exist yet.
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  std::string why;
  auto store = SessionStore::open(path, &why);
  if (!store) {
    if (error) *error = why;
    return false;
  }
  store_ = std::move(store);
  return true;
}

std::int64_t SessionRecorder::begin(const SessionInfo& info, std::string* error) {
  std::lock_guard<std::mutex> lock(session_mutex_);
  const Clock::time_point now = Clock::now();
  if (active_.load() != 0) endLocked("replaced by a new session", now);
  if (!store_) {
    if (error) *error = "no sessions database is open";
    return 0;
  }
  std::string why;
  const std::int64_t id = store_->beginSession(info, &why);
  if (id == 0) {
    if (error) *error = why;
    return 0;
  }
  session_start_ = now;
  next_seq_ = 0;
  seen_moving_ = false;
  active_.store(id, std::memory_order_release);
  std::string what = info.experiment.empty() ? std::string("start") : info.experiment;
  store_->pushEvent({id, 0.0, SessionEventKind::Start, what});
  return id;
}

void SessionRecorder::end(const std::string& reason) {
  std::lock_guard<std::mutex> lock(session_mutex_);
  endLocked(reason, Clock::now());
}

void SessionRecorder::endLocked(const std::string& reason, Clock::time_point when) {
  const std::int64_t id = active_.load();
  if (id == 0 || !store_) return;
  store_->pushEvent({id, std::max(0.0, seconds(when - session_start_)), SessionEventKind::Stop, reason});
  store_->endSession(id, reason);
  active_.store(0, std::memory_order_release);
}

std::vector<RecordedCycle> SessionRecorder::takeLive() {
  std::lock_guard<std::mutex> lock(live_mutex_);
  std::vector<RecordedCycle> out(std::make_move_iterator(live_.begin()), std::make_move_iterator(live_.end()));
  live_.clear();
  return out;
}

bool SessionRecorder::flush(std::string* error) {
  drain();
  return store_ ? store_->flush(error) : true;
}

std::uint64_t SessionRecorder::droppedRecords() const {
  return sink_->cycles_dropped.load(std::memory_order_relaxed) + sink_->events_dropped.load(std::memory_order_relaxed) +
         store_dropped_.load(std::memory_order_relaxed);
}

void SessionRecorder::threadMain() {
  while (!quit_.load(std::memory_order_acquire)) {
    drain();
    std::this_thread::sleep_for(std::chrono::milliseconds(config_.poll_ms));
  }
}

void SessionRecorder::drain() {
  // One consumer at a time: the thread, or flush()/the destructor.
  std::lock_guard<std::mutex> lock(session_mutex_);
  // Events first up to the newest cycle's time would interleave exactly; in practice the order of
  // a drain (events, then cycles) is enough: both carry their own time.
  while (auto e = sink_->events.pop()) event(*e);
  while (auto r = sink_->cycles.pop()) convert(*r);
}

void SessionRecorder::event(const EngineEvent& e) {
  const std::int64_t id = active_.load();
  if (id == 0 || !store_ || e.time < session_start_) return;
  SessionEvent out;
  out.session_id = id;
  out.t_s = seconds(e.time - session_start_);
  switch (e.kind) {
    case EngineEventKind::Halt:
    case EngineEventKind::Rejected:
      out.kind = sessionEventKindFor(e.reason);
      out.reason = e.message + " [" + haltReasonName(e.reason) + "]";
      break;
    case EngineEventKind::CommandRefused:
      out.kind = SessionEventKind::Note;
      out.reason = e.message;
      break;
    case EngineEventKind::Info:
      out.kind = SessionEventKind::Note;
      out.reason = e.message;
      break;
  }
  if (!store_->pushEvent(out)) store_dropped_.fetch_add(1, std::memory_order_relaxed);
}

void SessionRecorder::convert(const CycleRecord& r) {
  RecordedCycle c;
  SessionSample& s = c.sample;
  const std::int64_t id = active_.load();
  const bool record = id != 0 && store_ && r.time >= session_start_;
  s.session_id = record ? id : 0;
  s.seq = record ? next_seq_ : static_cast<std::int64_t>(r.cycle);
  c.clock_s = seconds(r.time.time_since_epoch());
  s.t_s = record ? seconds(r.time - session_start_) : c.clock_s;
  s.frame = r.frame ? static_cast<std::int64_t>(r.frame->sequence) : -1;
  s.path_fraction = r.progress;
  s.state = engineStateName(r.state);
  if (r.target_valid) {
    s.reference = r.target;
    if (r.frame) {
      if (const auto truth = truthUnderTool(*r.frame, r.target, r.standoff_m, config_.camera_to_base)) {
        s.truth_normal = truth->normal;
        s.truth_point = truth->point;
      }
      // A rigid object's own frame replaces the pixel's: the face normal, and the path's heading on
      // the face (the truth of the frame the map was built from, at most a frame period old).
      if (const FrameTruth* frame_truth = r.frame->truth.get())
        if (const auto face = objectFace(*frame_truth, config_.camera_to_base)) {
          s.truth_normal = face->normal;
          s.truth_tangent = TableOne::faceTangent(*face, r.canonical_tangent);
          if (!s.truth_point) s.truth_point = face->centre;
        }
    }
  }
  if (r.executed_valid) s.executed = r.executed;
  s.distance_m = r.range_m;
  s.cycle_ms = r.cycle_us / 1000.0;
  s.latency_ms = r.frame_to_pose_us / 1000.0;

  if (record) {
    ++next_seq_;
    if (store_->pushSample(s)) samples_recorded_.fetch_add(1, std::memory_order_relaxed);
    else store_dropped_.fetch_add(1, std::memory_order_relaxed);
    // Ends by itself once the engine has moved and is held again: stopped, or the routine done.
    if (r.state == EngineState::Running || r.state == EngineState::Halting) seen_moving_ = true;
    if (seen_moving_ && r.safety_mode == SafetyMode::Held) {
      if (r.state == EngineState::Stopped) endLocked("stopped; " + tallyFields(r.tally), r.time);
      else if (r.state == EngineState::Finished) endLocked("completed; " + tallyFields(r.tally), r.time);
    }
  }
  {
    std::lock_guard<std::mutex> lock(live_mutex_);
    live_.push_back(std::move(c));
    while (live_.size() > config_.live_capacity) live_.pop_front();
  }
}

}  // namespace bath
