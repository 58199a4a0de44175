// The streaming engine: a fixed-rate thread (default 100 Hz), independent of the GUI, that each
// cycle takes the newest camera frame, updates the surface map when a frame is new, advances the
// motion, maps it to a 6-D target, passes it through the safety filter and hands it to the arm.
// GUI -> engine: Engine::stop() (an atomic latch, any thread) and typed commands through an SPSC
// queue (one producer thread). Engine -> GUI: a snapshot per cycle through a latest-value slot and
// log events through a second SPSC queue. No lock is shared with the GUI, so a blocked GUI thread
// cannot delay a halt.
//
// Adapter seam: the motion (MotionSource, default ConstantSpeedMotion) and the perception
// (SurfaceMapper, default WindowPcaMapper) are injected; the planner and the fitter plug in there.
#pragma once

#include "engine/arm_port.h"
#include "engine/cycle_record.h"
#include "engine/engine_command.h"
#include "engine/engine_event.h"
#include "engine/engine_snapshot.h"
#include "engine/engine_state.h"
#include "engine/motion_source.h"
#include "engine/robot_truth.h"
#include "engine/safety_filter.h"
#include "engine/self_filter.h"
#include "engine/spsc_queue.h"
#include "engine/step_transfer.h"
#include "engine/surface_clearance.h"
#include "engine/surface_mapper.h"
#include "engine/target_smoother.h"
#include "engine/timing_stats.h"
#include "engine/triple_buffer.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace bath {

struct EngineConfig {
  double rate_hz = 100.0;
  double camera_rate_hz = 30.0;  // nominal, for the stale-camera rule
  int preview_points = 48;
  // The preview is mapped after the cycle's command went to the arm, at most this many points a
  // cycle, so the frame-to-pose path carries only the segmentation and the one current pose.
  int preview_points_per_cycle = 16;
  // The routine's plan starts once the commanded pose is this close to the first target.
  double approach_tolerance_m = 0.01;
  // Low-pass on the mapped target (engine/target_smoother.h); 0 = off. makeMethodEngine sets it.
  double target_smoothing_s = 0.0;
  SafetyConfig safety;
  // The move between two steps of a wash (engine/step_transfer.h).
  TransferConfig transfer;
  // Camera pose in the robot base frame: for judging poses against a simulated frame's truth
  // (ArmViewFigures) and the transfers' clearance from the live depth; the mapper has its own copy.
  Eigen::Isometry3d camera_to_base = Eigen::Isometry3d::Identity();
};

// The arm in the camera's view, counted over a run (Engine::armViewFigures()).
struct ArmViewFigures {
  std::uint64_t poses_judged = 0;            // targets on a new frame with truth
  std::uint64_t poses_on_robot_pixels = 0;   // ... whose window used pixels of the arm itself
  std::uint64_t target_cycles = 0;           // cycles with a target the self-filter looked at
  std::uint64_t hidden_cycles = 0;           // ... whose window was at least half hidden by the arm
  std::uint64_t hidden_refusals = 0;         // windows refused for hiding (too old or too much memory)
  std::uint64_t filter_faults = 0;           // frames the self-filter could not filter (a halt)
  double normal_error_median_deg = 0.0;      // tool normal vs. the true normal under it; NaN = none
  std::uint64_t normal_errors = 0;
};

// A wash's transfers between steps, counted over a run (Engine::transferFigures()).
struct TransferFigures {
  std::uint64_t transfers = 0;       // begun
  std::uint64_t halts = 0;           // cycles on which the clearance check refused the target
  // Least distance from the commanded tool to the live surface while moving across at the transfer
  // distance (the traverse), and over the whole transfer; NaN = no such cycle.
  double min_traverse_clearance_m = std::numeric_limits<double>::quiet_NaN();
  double min_clearance_m = std::numeric_limits<double>::quiet_NaN();
};

// The newest frame of a camera (e.g. [&cam] { return cam.latest(); }); null before the first.
using FrameSource = std::function<DepthFramePtr()>;
using MotionFactory = std::function<std::unique_ptr<MotionSource>(const Routine&)>;

// The default MotionFactory: ConstantSpeedMotion.
std::unique_ptr<MotionSource> makeDefaultMotion(const Routine& routine);

class Engine {
 public:
  // An engine with no devices: commands and the stop latch work, nothing is sent anywhere.
  Engine();
  // `arm` must outlive the engine. A null `mapper` or `motion` selects the defaults.
  Engine(EngineConfig config, FrameSource frames, std::unique_ptr<SurfaceMapper> mapper, Arm* arm,
         MotionFactory motion = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // Latches a controlled halt. Safe to call from any thread, any number of times.
  void stop() {
    stop_count_.fetch_add(1, std::memory_order_acq_rel);
    state_.store(EngineState::Stopped, std::memory_order_release);
  }
  EngineState state() const { return state_.load(std::memory_order_acquire); }
  // The operator's screen is alive (its event loop ran) at `when`. Any thread. With
  // config.safety.operator_timeout_s > 0, a run halts and latches when this has not been called
  // for longer than that: a frozen screen could not take the carer's Stop.
  void operatorAlive(Clock::time_point when = Clock::now()) {
    operator_alive_ns_.store(when.time_since_epoch().count(), std::memory_order_release);
  }
  std::uint64_t stopCount() const { return stop_count_.load(std::memory_order_relaxed); }

  // Command queue: call from one producer thread only. Returns false when the queue is full.
  bool post(EngineCommand command);
  bool loadRoutine(const Routine& routine);
  // A wash of several steps run in order with a transfer between each two (WashPlan::validate()
  // must pass, or the load is refused with its reason).
  bool loadPlan(const WashPlan& plan);
  bool start() { return post({EngineCommandType::Start, nullptr, nullptr}); }
  bool pause() { return post({EngineCommandType::Pause, nullptr, nullptr}); }
  bool reset() { return post({EngineCommandType::Reset, nullptr, nullptr}); }

  // Optional recorder: each cycle and each event is also pushed to `sink` (never waiting). Set it
  // while the thread is not running; the sink must outlive the engine's thread. Null detaches.
  void setRecordSink(EngineRecordSink* sink) { record_sink_ = sink; }
  // Optional self-filter (engine/self_filter.h): every new frame passes through it before the
  // mapper; a frame it cannot filter is a halt with its reason. Set while the thread is not running.
  void setSelfFilter(std::unique_ptr<SelfFilter> filter) { self_filter_ = std::move(filter); }
  const SelfFilter* selfFilter() const { return self_filter_.get(); }

  // Runs the cycle on its own thread at config.rate_hz until stopThread().
  void startThread();
  void stopThread();
  bool threadRunning() const { return thread_.joinable(); }

  // One cycle at engine time `now`, without a thread: what tests call.
  void runCycle(Clock::time_point now) { runCycleScheduled(now, now); }

  // The newest snapshot; false before the first cycle. Call from one reader thread only (the GUI).
  bool snapshot(EngineSnapshot* out) { return snapshot_.read(out); }
  // Log events, oldest first; call from one consumer thread only.
  std::optional<EngineEvent> popEvent() { return events_.pop(); }
  std::uint64_t eventsDropped() const { return events_dropped_.load(std::memory_order_relaxed); }

  // Exact figures: read them from the engine thread's owner after stopThread() (or between
  // runCycle() calls); the snapshot carries a copy refreshed ten times a second.
  TimingSummary timingSummary() const { return timing_.summary(); }
  const SafetyFilter& safety() const { return safety_; }
  std::uint64_t commandsSent() const { return commands_sent_; }
  // Stretches of the path ahead the motion planned around because the preview could not map them.
  std::uint64_t unmappableAvoided() const { return unmappable_avoided_; }
  ArmViewFigures armViewFigures() const;
  const TransferFigures& transferFigures() const { return transfer_figures_; }

 private:
  void runCycleScheduled(Clock::time_point now, Clock::time_point scheduled);
  void handleCommands(Clock::time_point now, const ArmFeedback& feedback);
  void emitEvent(EngineEventKind kind, HaltReason reason, Clock::time_point now, std::string message);
  // Maps up to preview_points_per_cycle points of the preview; starts a new pass on a new frame.
  void advancePreview(Clock::time_point now, bool new_frame);
  void recordCycle(const EngineSnapshot& snap, double cycle_us, double frame_to_pose_us);
  EngineState deriveState(const SafetyOutput& out) const;
  void threadMain();
  // The self-filter's verdict on this cycle's target (and the truth figures on a new frame).
  void judgeArmView(MappedPose* target, const DepthFramePtr& mapped_frame);
  // Loads a plan (the LoadRoutine command); false and a one-line *why refuse it.
  bool loadPlanNow(std::shared_ptr<const WashPlan> plan, std::string* why);
  // Makes step `index` current: its routine, motion, region and speed cap.
  void enterStep(std::size_t index);
  // Back to the first step, everything unwashed.
  void rewindPlan();
  // The step's motion finished: start the transfer to the next step, or finish the wash.
  void endStep(Clock::time_point now, const MotionSample& sample);
  // The transfer's target this cycle (the live depth is `clearance_frame`).
  MappedPose transferTarget(const DepthFramePtr& clearance_frame, double dt_s);
  // The motion's step input: dt, the map's metres per unit for the skin and the tool.
  MotionStepInput stepInput(double dt_s, bool arm_following) const;
  // The whole wash's tally and progress from the finished steps and the current one.
  void washFigures(const MotionSample& sample, WashTally* tally, double* progress) const;

  EngineConfig config_;
  FrameSource frames_;
  std::unique_ptr<SurfaceMapper> mapper_;
  Arm* arm_ = nullptr;
  MotionFactory motion_factory_;

  std::atomic<EngineState> state_{EngineState::Stopped};
  std::atomic<std::uint64_t> stop_count_{0};
  std::atomic<Clock::rep> operator_alive_ns_{0};  // 0: never
  SpscQueue<EngineCommand, 64> commands_;
  SpscQueue<EngineEvent, 1024> events_;
  std::atomic<std::uint64_t> events_dropped_{0};
  TripleBuffer<EngineSnapshot> snapshot_;
  std::thread thread_;
  std::atomic<bool> quit_{false};

  // Owned by the cycle (the engine thread, or the test calling runCycle).
  SafetyFilter safety_;
  TargetSmoother smoother_;
  TimingStats timing_;
  TimingSummary timing_copy_;
  std::uint64_t stops_seen_ = 0;
  std::shared_ptr<const WashPlan> plan_;
  std::shared_ptr<const Routine> routine_;  // the current step of plan_
  std::vector<std::unique_ptr<MotionSource>> motions_;  // one per step
  MotionSource* motion_ = nullptr;                     // the current step's
  std::size_t step_ = 0;
  StepTransfer transfer_;
  SurfaceClearance clearance_;
  DepthFramePtr clearance_frame_;  // the frame clearance_ was built from
  std::vector<WashTally> step_tallies_;  // of the finished steps
  std::shared_ptr<const std::vector<WashTally>> step_tallies_shared_;
  TransferFigures transfer_figures_;
  bool transfer_waiting_said_ = false;
  Clock::time_point transfer_waiting_since_{};
  std::string next_start_reason_;  // why the next step's start did not map in the last cycle
  bool run_requested_ = false;
  bool paused_ = false;
  bool finished_ = false;
  bool approached_ = false;
  bool safety_initialised_ = false;
  SafetyMode prev_mode_ = SafetyMode::Held;
  DepthFramePtr last_frame_;
  DepthFramePtr last_mapped_frame_;  // the newest frame the mapper got (after the self-filter)
  Clock::time_point last_new_frame_time_{};
  bool have_frame_ = false;
  MapResult map_result_{MapStatus::NoFrame, "no frame yet"};
  Clock::time_point last_cycle_time_{};
  bool have_cycle_ = false;
  std::uint64_t cycle_ = 0;
  std::uint64_t commands_sent_ = 0;
  std::uint64_t frames_seen_ = 0;
  std::shared_ptr<const std::vector<Pose>> preview_;
  // The preview pass in progress: canonical points, which of them mapped, their poses. Finished
  // passes go out through a small pool of buffers that is reused once the GUI has let go of one.
  std::vector<Eigen::Vector2d> preview_q_;
  std::vector<bool> preview_ok_;
  std::size_t preview_next_ = 0;
  bool preview_pending_ = false;       // a new frame arrived: a pass is due
  bool preview_frame_failed_ = false;  // this pass met a lost region or no frame
  std::vector<std::shared_ptr<std::vector<Pose>>> preview_pool_;
  std::shared_ptr<std::vector<Pose>> preview_building_;
  std::uint64_t unmappable_avoided_ = 0;
  EngineRecordSink* record_sink_ = nullptr;
  bool target_unseen_ = false;  // last cycle's target fell on a window without enough depth
  bool seeking_ = false;        // the plan moves on alone past such a spot (arm held)
  bool next_start_unseen_ = false;  // a waiting transfer's next start fell on such a window
  std::unique_ptr<SelfFilter> self_filter_;
  std::string self_filter_fault_;  // why the newest frame could not be filtered; empty = filtered
  ArmViewFigures arm_view_;
  AngleHistogram normal_errors_;
};

}  // namespace bath
