#include "engine/engine.h"

#include "engine/constant_speed_motion.h"
#include "engine/frame_truth_probe.h"
#include "engine/window_pca_mapper.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bath {
namespace {

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

}  // namespace

const char* engineStateName(EngineState state) {
  switch (state) {
    case EngineState::Stopped: return "stopped";
    case EngineState::Ready: return "ready";
    case EngineState::Running: return "running";
    case EngineState::Halting: return "halting";
    case EngineState::Paused: return "paused";
    case EngineState::Faulted: return "faulted";
    case EngineState::Finished: return "finished";
  }
  return "stopped";
}

std::unique_ptr<MotionSource> makeDefaultMotion(const Routine& routine) {
  return std::make_unique<ConstantSpeedMotion>(routine);
}

Engine::Engine() : Engine(EngineConfig{}, FrameSource{}, nullptr, nullptr) {}

Engine::Engine(EngineConfig config, FrameSource frames, std::unique_ptr<SurfaceMapper> mapper, Arm* arm,
               MotionFactory motion)
    : config_(config),
      frames_(std::move(frames)),
      mapper_(mapper ? std::move(mapper) : std::make_unique<WindowPcaMapper>()),
      arm_(arm),
      motion_factory_(motion ? std::move(motion) : MotionFactory(&makeDefaultMotion)),
      safety_(config.safety),
      smoother_(TargetSmootherConfig{config.target_smoothing_s}) {}

Engine::~Engine() { stopThread(); }

bool Engine::post(EngineCommand command) { return commands_.push(std::move(command)); }

bool Engine::loadRoutine(const Routine& routine) {
  return post({EngineCommandType::LoadRoutine, std::make_shared<const Routine>(routine), nullptr});
}

bool Engine::loadPlan(const WashPlan& plan) {
  return post({EngineCommandType::LoadRoutine, nullptr, std::make_shared<const WashPlan>(plan)});
}

bool Engine::loadPlanNow(std::shared_ptr<const WashPlan> plan, std::string* why) {
  if (const std::string invalid = plan->validate(); !invalid.empty()) {
    *why = invalid;
    return false;
  }
  // Every step's region must be one the mapper takes; the first step's is configured last.
  for (std::size_t i = plan->steps.size(); i-- > 0;)
    if (std::string e; !mapper_->configure(plan->steps[i], &e)) {
      *why = plan->steps.size() > 1 ? describeStep(*plan, i) + ": " + e : e;
      if (routine_) {
        std::string ignored;
        mapper_->configure(*routine_, &ignored);  // the loaded routine stays as it was
      }
      return false;
    }
  std::vector<std::unique_ptr<MotionSource>> motions;
  for (const Routine& step : plan->steps) motions.push_back(motion_factory_(step));
  plan_ = std::move(plan);
  motions_ = std::move(motions);
  step_tallies_.clear();
  step_tallies_.reserve(plan_->steps.size());
  transfer_figures_ = {};
  enterStep(0);
  for (auto& m : motions_) m->reset();
  return true;
}

void Engine::enterStep(std::size_t index) {
  step_ = index;
  routine_ = std::shared_ptr<const Routine>(plan_, &plan_->steps[index]);
  motion_ = motions_[index].get();
  if (index > 0) {
    std::string ignored;  // every step's region was checked at load
    mapper_->configure(*routine_, &ignored);
  }
  smoother_.reset();
  safety_.setRegion(routine_->region);
  preview_q_.clear();
  preview_next_ = 0;
  preview_pending_ = true;
  approached_ = seeking_ = target_unseen_ = next_start_unseen_ = false;
}

void Engine::rewindPlan() {
  if (!plan_) return;
  transfer_.cancel();
  step_tallies_.clear();
  step_tallies_shared_.reset();
  const bool moved = step_ != 0;
  for (auto& m : motions_) m->reset();
  if (moved) {
    enterStep(0);
    std::string ignored;
    mapper_->configure(*routine_, &ignored);
  }
}

void Engine::endStep(Clock::time_point now, const MotionSample& sample) {
  step_tallies_.push_back(sample.tally);
  step_tallies_shared_ = std::make_shared<const std::vector<WashTally>>(step_tallies_);
  const std::string name = plan_->steps.size() > 1 ? describeStep(*plan_, step_) + " " : std::string();
  if (step_ + 1 < plan_->steps.size()) {
    transfer_.begin(safety_.lastValidTarget(), routine_->standoff_m, plan_->steps[step_ + 1].standoff_m,
                    plan_->transfer_distance_m);
    ++transfer_figures_.transfers;
    transfer_waiting_said_ = false;
    clearance_frame_.reset();
    emitEvent(EngineEventKind::Info, HaltReason::None, now,
              name + "finished: " + describeTally(sample.tally) + "; moving to " + describeStep(*plan_, step_ + 1) +
                  " at " + std::to_string(static_cast<int>(std::lround(plan_->transfer_distance_m * 100.0))) +
                  " cm from the skin");
    return;
  }
  run_requested_ = false;
  finished_ = true;
  WashTally tally;
  double progress = 0.0;
  washFigures(sample, &tally, &progress);
  emitEvent(EngineEventKind::Info, HaltReason::None, now,
            (plan_->steps.size() > 1 ? "wash of " + std::to_string(plan_->steps.size()) + " steps" : std::string("routine")) +
                " finished: " + describeTally(tally));
}

void Engine::washFigures(const MotionSample& sample, WashTally* tally, double* progress) const {
  *tally = {};
  *progress = 0.0;
  if (!plan_) return;
  const double n = static_cast<double>(plan_->steps.size());
  for (const WashTally& t : step_tallies_) tally->add(t, 1.0 / n);
  // The current step counts until it is finished (then it is in step_tallies_ already).
  const bool current_done = step_tallies_.size() > step_;
  if (!current_done) tally->add(sample.tally, 1.0 / n);
  *progress = std::min(1.0, (static_cast<double>(step_) + (current_done ? 1.0 : sample.progress)) / n);
}

MotionStepInput Engine::stepInput(double dt_s, bool arm_following) const {
  MotionStepInput in;
  in.dt_s = dt_s;
  in.metres_per_unit = mapper_->metresPerUnit();
  in.arm_following = arm_following;
  in.tool_metres_per_unit = mapper_->toolMetresPerUnit(routine_ ? routine_->standoff_m : 0.0);
  return in;
}

MappedPose Engine::transferTarget(const DepthFramePtr& clearance_frame, double dt_s) {
  if (clearance_frame && clearance_frame != clearance_frame_) {
    clearance_.build(clearance_frame->depth_m, clearance_frame->intrinsics, config_.camera_to_base);
    clearance_frame_ = clearance_frame;
  }
  MappedPose far, near;
  if (transfer_.phase() != TransferPhase::Retreat) {
    const MotionSample first = motion_->current();
    far = mapper_->map(first.point, first.tangent, plan_->transfer_distance_m);
    near = mapper_->map(first.point, first.tangent, routine_->standoff_m);
  }
  next_start_unseen_ = far.status == MapStatus::TooFewPixels || far.status == MapStatus::Invalid;
  next_start_reason_ = far.ok() ? (near.ok() ? std::string() : near.reason) : far.reason;
  MappedPose t = transfer_.target(far, near, clearance_, config_.camera_to_base.translation(), safety_.commanded().position, dt_s);
  if (!t.ok()) ++transfer_figures_.halts;
  const double c = transfer_.clearance_m();
  if (std::isfinite(c)) {
    const auto lower = [c](double* m) { *m = std::isfinite(*m) ? std::min(*m, c) : c; };
    lower(&transfer_figures_.min_clearance_m);
    if (transfer_.phase() == TransferPhase::Traverse) lower(&transfer_figures_.min_traverse_clearance_m);
  }
  return t;
}

void Engine::emitEvent(EngineEventKind kind, HaltReason reason, Clock::time_point now, std::string message) {
  if (record_sink_ && !record_sink_->events.push(EngineEvent{kind, reason, now, message}))
    record_sink_->events_dropped.fetch_add(1, std::memory_order_relaxed);
  if (!events_.push(EngineEvent{kind, reason, now, std::move(message)}))
    events_dropped_.fetch_add(1, std::memory_order_relaxed);
}

void Engine::handleCommands(Clock::time_point now, const ArmFeedback& feedback) {
  const std::uint64_t stops = stop_count_.load(std::memory_order_acquire);
  if (stops != stops_seen_) {
    stops_seen_ = stops;
    safety_.latchStop();
    run_requested_ = false;
  }
  while (auto command = commands_.pop()) {
    switch (command->type) {
      case EngineCommandType::None: break;
      case EngineCommandType::LoadRoutine:
        if (prev_mode_ != SafetyMode::Held) {
          emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "load refused: pause or stop first");
        } else if (!command->plan && (!command->routine || command->routine->path.empty())) {
          emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "load refused: the routine has no path");
        } else if (std::string why; !loadPlanNow(command->plan ? command->plan
                                                               : std::make_shared<const WashPlan>(WashPlan::single(*command->routine)),
                                                 &why)) {
          emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "load refused: " + why);
        } else {
          transfer_.cancel();
          run_requested_ = paused_ = finished_ = false;
          std::string names;
          for (const Routine& r : plan_->steps) names += (names.empty() ? "" : ", ") + r.path_name;
          emitEvent(EngineEventKind::Info, HaltReason::None, now,
                    "routine loaded: " + names +
                        (plan_->steps.size() > 1 ? " (" + std::to_string(plan_->steps.size()) + " steps)" : std::string()));
        }
        break;
      case EngineCommandType::Start:
        if (!routine_) emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "start refused: no routine loaded");
        else if (safety_.stopLatched())
          emitEvent(EngineEventKind::CommandRefused, HaltReason::StopCommand, now, "start refused: stop is latched, reset first");
        else if (finished_)
          emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "start refused: routine finished, reset to run it again");
        else {
          safety_.acknowledge();
          run_requested_ = true;
          paused_ = false;
          emitEvent(EngineEventKind::Info, HaltReason::None, now, "start");
        }
        break;
      case EngineCommandType::Pause:
        if (run_requested_) emitEvent(EngineEventKind::Info, HaltReason::None, now, "pause");
        run_requested_ = false;
        paused_ = routine_ != nullptr && !finished_;
        break;
      case EngineCommandType::Reset:
        if (!safety_.reset()) {
          emitEvent(EngineEventKind::CommandRefused, HaltReason::None, now, "reset refused: the arm is still moving (stop or pause, then reset once it is at rest)");
          break;
        }
        rewindPlan();
        smoother_.reset();
        preview_q_.clear();
        preview_next_ = 0;
        preview_pending_ = true;
        run_requested_ = paused_ = finished_ = approached_ = seeking_ = target_unseen_ = next_start_unseen_ = false;
        if (feedback.executed_valid) safety_.resetTo(feedback.executed);
        emitEvent(EngineEventKind::Info, HaltReason::None, now, "reset");
        break;
    }
  }
}

void Engine::advancePreview(Clock::time_point now, bool new_frame) {
  if (!motion_ || !routine_) {
    preview_.reset();
    preview_q_.clear();
    preview_next_ = 0;
    return;
  }
  preview_pending_ = preview_pending_ || new_frame;
  if (preview_next_ >= preview_q_.size()) {
    if (!preview_pending_) return;
    preview_pending_ = false;
    preview_q_ = motion_->preview(config_.preview_points);
    preview_ok_.assign(preview_q_.size(), false);
    preview_next_ = 0;
    preview_frame_failed_ = false;
    preview_building_.reset();
    for (const auto& b : preview_pool_)
      if (b.use_count() == 1) {
        preview_building_ = b;
        break;
      }
    if (!preview_building_) {
      preview_building_ = std::make_shared<std::vector<Pose>>();
      // Bounded: the snapshot slots, the published preview and a GUI copy hold a few at most.
      if (preview_pool_.size() < 8) preview_pool_.push_back(preview_building_);
    }
    preview_building_->clear();
    preview_building_->reserve(preview_q_.size());
  }
  const std::size_t end =
      std::min(preview_q_.size(), preview_next_ + static_cast<std::size_t>(std::max(1, config_.preview_points_per_cycle)));
  for (; preview_next_ < end; ++preview_next_) {
    const MappedPose p = mapper_->map(preview_q_[preview_next_], Eigen::Vector2d::UnitX(), 0.0);
    preview_ok_[preview_next_] = p.ok();
    // Region lost or no frame: the whole frame failed, which says nothing about a stretch of the path.
    preview_frame_failed_ = preview_frame_failed_ || p.status == MapStatus::RegionLost || p.status == MapStatus::NoFrame;
    if (p.ok()) preview_building_->push_back(p.pose);
  }
  if (preview_next_ < preview_q_.size()) return;
  preview_ = std::move(preview_building_);
  // Nor while a transfer is under way: the next step's map has only just been fitted (one or two
  // frames into its median) and the plan has not started; its unseen stretches are judged once the
  // tool is there.
  if (preview_frame_failed_ || !map_result_.ok() || transfer_.active()) return;
  const std::string change = motion_->avoidUnmappable(preview_q_, preview_ok_, mapper_->metresPerUnit());
  if (!change.empty()) {
    ++unmappable_avoided_;
    emitEvent(EngineEventKind::Info, HaltReason::None, now, change);
  }
}

EngineState Engine::deriveState(const SafetyOutput& out) const {
  if (safety_.stopLatched() || !routine_) return EngineState::Stopped;
  if (run_requested_) {
    if (out.mode == SafetyMode::Tracking) return EngineState::Running;
    return out.mode == SafetyMode::Decelerating ? EngineState::Halting : EngineState::Faulted;
  }
  if (out.mode != SafetyMode::Held) return EngineState::Halting;
  if (finished_) return EngineState::Finished;
  return paused_ ? EngineState::Paused : EngineState::Ready;
}

void Engine::runCycleScheduled(Clock::time_point now, Clock::time_point scheduled) {
  const auto real_start = Clock::now();
  const double dt_s = have_cycle_ ? seconds(now - last_cycle_time_) : 1.0 / config_.rate_hz;
  last_cycle_time_ = now;
  have_cycle_ = true;
  ++cycle_;

  ArmFeedback feedback;
  if (arm_) feedback = arm_->feedback(now);
  else feedback.message = "no arm configured";
  if (self_filter_ && feedback.executed_valid) self_filter_->recordPose(now, feedback.executed);
  if (!safety_initialised_ && feedback.executed_valid) {
    safety_.resetTo(feedback.executed);
    safety_initialised_ = true;
  }
  handleCommands(now, feedback);
  // The retreat from the last step ended: the next step's region is segmented from this frame on.
  if (transfer_.takeRetreatDone()) {
    enterStep(step_ + 1);
    emitEvent(EngineEventKind::Info, HaltReason::None, now,
              "transfer: looking for " + describeStep(*plan_, step_) + "'s region (" + routine_->region_spec + ")");
  }

  // Newest frame: the map is rebuilt only when the frame is new.
  bool new_frame = false;
  Clock::time_point frame_pickup{};
  DepthFramePtr frame = frames_ ? frames_() : nullptr;
  DepthFramePtr mapped_frame;  // what the mapper got: the frame, or the self-filter's version of it
  if (frame && frame != last_frame_) {
    frame_pickup = Clock::now();
    last_frame_ = frame;
    last_new_frame_time_ = now;
    have_frame_ = true;
    mapped_frame = frame;
    if (self_filter_) {
      SelfFilterResult filtered = self_filter_->filter(frame);
      if (filtered.ok) {
        mapped_frame = std::move(filtered.frame);
        self_filter_fault_.clear();
      } else if (filtered.skip) {
        mapped_frame.reset();  // from before the engine started: not used, no fault
      } else {
        // Never an unfiltered frame: the mapper keeps the last one and no target is trusted.
        if (self_filter_fault_.empty()) ++arm_view_.filter_faults;
        self_filter_fault_ = filtered.reason.empty() ? std::string("self-filter failed") : filtered.reason;
        mapped_frame.reset();
      }
    }
    if (mapped_frame) {
      map_result_ = mapper_->update(mapped_frame);
      last_mapped_frame_ = mapped_frame;
    }
    new_frame = true;
    ++frames_seen_;
  }

  // Motion advances only while the arm is actually tracking it, so a halt also holds the plan.
  MotionSample sample;
  if (motion_ && transfer_.active()) {
    // The plan waits for the transfer; but a next start the camera cannot see (its window has too
    // little depth: a limb's side at its end) moves on along the plan, unwashed, as a spot passed
    // unseen does, while the tool waits above the last step, until a point of the plan maps (once it
    // has, a start that flickers out of view holds the move instead).
    if (run_requested_ && transfer_.waiting() && !transfer_.nextStartSeen() && next_start_unseen_ && !safety_.stopLatched() &&
        prev_mode_ == SafetyMode::Tracking)
      sample = motion_->step(stepInput(dt_s, false));
    else
      sample = motion_->current();
  } else if (motion_) {
    // The plan waits until the arm has reached its start (the approach), then runs.
    if (!approached_ && safety_.hasValidTarget() &&
        (safety_.commanded().position - safety_.lastValidTarget().position).norm() < config_.approach_tolerance_m)
      approached_ = true;
    if (run_requested_ && prev_mode_ == SafetyMode::Tracking && approached_) {
      sample = motion_->step(stepInput(dt_s, true));
    } else {
      if (prev_mode_ == SafetyMode::Tracking) motion_->hold();
      if (run_requested_ && approached_ && target_unseen_ && !safety_.stopLatched()) {
        // Held because the camera cannot see the spot the plan has reached: the plan moves on at its
        // own capped pace while the arm holds, until its target maps again (the safety filter then
        // takes the arm there within its speed limits) — instead of waiting at the spot for ever.
        if (!seeking_)
          emitEvent(EngineEventKind::Info, HaltReason::InvalidPose, now,
                    "moving on past a spot the camera cannot see; the arm waits until the path is visible again");
        seeking_ = true;
        sample = motion_->step(stepInput(dt_s, false));
      } else {
        sample = motion_->current();
      }
    }
    if (prev_mode_ == SafetyMode::Tracking) seeking_ = false;
  }

  SafetyInput in;
  in.now = now;
  in.dt_s = dt_s;
  in.cycle_period_s = 1.0 / config_.rate_hz;
  in.demand = run_requested_ ? MotionDemand::Track : MotionDemand::Hold;
  in.frame_age_s = have_frame_ ? seconds(now - last_new_frame_time_) : 1e9;
  in.camera_period_s = 1.0 / config_.camera_rate_hz;
  if (routine_ && motion_ && transfer_.active()) {
    in.target = transferTarget(last_mapped_frame_, dt_s);
    if (transfer_.waiting() && (!transfer_waiting_said_ || now - transfer_waiting_since_ >= std::chrono::seconds(10))) {
      // Said when the wait begins and every 10 s while it lasts, with why the start is not mapped.
      transfer_waiting_said_ = true;
      transfer_waiting_since_ = now;
      emitEvent(EngineEventKind::Info, HaltReason::None, now,
                "transfer: waiting " + std::string(transfer_.nextStartSeen() ? "on the approach" : "above the last step") +
                    " until the camera finds " + describeStep(*plan_, step_) + "'s start" +
                    (next_start_reason_.empty() ? std::string() : " (" + next_start_reason_ + ")"));
    }
  } else if (routine_ && motion_) {
    // The target is mapped from a frame picked up frame_age_s ago: the smoother predicts it that far
    // ahead along the surface's estimated motion (bounded by the smoother).
    in.target = smoother_.filter(mapper_->map(sample.point, sample.tangent, routine_->standoff_m), routine_->standoff_m,
                                 dt_s, in.frame_age_s);
    judgeArmView(&in.target, mapped_frame);
  } else {
    in.target.status = MapStatus::Invalid;
    in.target.reason = "no routine loaded";
  }
  in.arm = feedback.connection;
  in.arm_message = feedback.message;
  if (const Clock::rep alive = operator_alive_ns_.load(std::memory_order_acquire); alive != 0)
    in.operator_silence_s = std::max(0.0, seconds(now - Clock::time_point(Clock::duration(alive))));
  // Only a window the camera cannot see (not a lost region or no frame) lets the plan move on alone.
  // A window the fit fails on (Invalid) is unseen ground too: no pose is known there.
  // A frame the self-filter could not filter is a halt, never ground to move on past.
  target_unseen_ = routine_ && motion_ && !transfer_.active() && self_filter_fault_.empty() &&
                   (in.target.status == MapStatus::TooFewPixels || in.target.status == MapStatus::Invalid);
  const SafetyOutput out = safety_.step(in);

  ArmCommand command;
  command.pose = out.pose;
  command.linear_velocity_m_s = out.linear_velocity_m_s;
  command.angular_velocity_rad_s = out.angular_velocity_rad_s;
  command.stamp = now;
  command.sequence = cycle_;
  command.engine_state = engineStateName(deriveState(out));
  command.halt_reason = haltReasonName(out.reason);
  if (arm_ && safety_initialised_) {
    arm_->command(command);
    ++commands_sent_;
  }
  const auto real_sent = Clock::now();
  if (new_frame) timing_.recordFrameToPose(micros(real_sent - frame_pickup), micros(real_sent - frame->stamp));
  // After the command: the rest of the frame's perception, the preview and what the motion makes
  // of it never delay the pose.
  if (mapped_frame)
    if (auto finished = mapper_->finishFrame()) map_result_ = std::move(*finished);
  advancePreview(now, new_frame);

  if (out.new_fault) {
    emitEvent(out.target_rejected ? EngineEventKind::Rejected : EngineEventKind::Halt, out.reason, now, out.message);
  }
  if (transfer_.active() && run_requested_ && out.mode == SafetyMode::Tracking) {
    transfer_.advance(dt_s, out.pose.position);
    if (!transfer_.active()) {
      // Above the next step's start at its stand-off: its plan starts as the first one did.
      smoother_.reset();
      emitEvent(EngineEventKind::Info, HaltReason::None, now, describeStep(*plan_, step_) + " started");
    }
  } else if (motion_ && !transfer_.active() && sample.status == MotionStatus::Finished && run_requested_ &&
             step_tallies_.size() <= step_) {
    endStep(now, sample);
  }
  prev_mode_ = out.mode;
  const EngineState st = deriveState(out);
  // stop() may have raced with this cycle; the latch is only ever cleared by the cycle itself.
  if (stop_count_.load(std::memory_order_acquire) == stops_seen_) state_.store(st, std::memory_order_release);

  EngineSnapshot* snap = &snapshot_.back();
  snap->cycle = cycle_;
  snap->time = now;
  snap->state = st;
  snap->safety_mode = out.mode;
  snap->halt_reason = out.reason;
  snap->message = out.message;
  snap->target = safety_.lastValidTarget();
  snap->target_valid = safety_.hasValidTarget();
  snap->commanded = out.pose;
  snap->commanded_velocity_m_s = out.linear_velocity_m_s;
  snap->executed = feedback.executed;
  snap->executed_valid = feedback.executed_valid;
  snap->range_m = feedback.range_m;
  snap->arm = feedback.connection;
  snap->routine_name = routine_ ? routine_->path_name : std::string();
  washFigures(sample, &snap->tally, &snap->progress);
  snap->step_index = step_;
  snap->step_count = plan_ ? plan_->steps.size() : 0;
  snap->step_progress = sample.progress;
  snap->step_tally = sample.tally;
  snap->finished_step_tallies = step_tallies_shared_;
  snap->transfer_phase = transfer_.phase();
  snap->transfer_clearance_m = transfer_.active() ? transfer_.clearance_m() : std::nan("");
  snap->approached = approached_;
  snap->canonical_target = sample.point;
  snap->canonical_tangent = sample.tangent;
  snap->preview_path = preview_;
  snap->frames = frames_seen_;
  const auto real_end = Clock::now();
  const double end_late_us = micros(real_end - scheduled) - 1e6 / config_.rate_hz;
  timing_.recordCycle(micros(real_sent - real_start), micros(real_start - scheduled), end_late_us);
  timing_.recordWork(micros(real_end - real_start));
  if (cycle_ % static_cast<std::uint64_t>(std::max(1.0, config_.rate_hz / 10.0)) == 1) timing_copy_ = timing_.summary();
  snap->timing = timing_copy_;
  if (record_sink_) recordCycle(*snap, micros(real_sent - real_start), new_frame ? micros(real_sent - frame_pickup) : std::nan(""));
  snapshot_.publish();  // the GUI may read *snap from here on
}

void Engine::judgeArmView(MappedPose* target, const DepthFramePtr& mapped_frame) {
  if (self_filter_) {
    if (!self_filter_fault_.empty()) {
      target->status = MapStatus::Invalid;
      target->reason = self_filter_fault_;
    } else {
      // A window the mapper could not fit is judged where the last trusted target was, so that
      // "hidden by the arm" rather than "too few pixels" is what the person reads.
      const bool fitted = target->ok();
      if (fitted || (target->status == MapStatus::TooFewPixels && safety_.hasValidTarget())) {
        const HiddenWindow w =
            self_filter_->checkWindow(fitted ? target->pose : safety_.lastValidTarget(), routine_->standoff_m);
        ++arm_view_.target_cycles;
        if (w.hidden_fraction >= 0.5) ++arm_view_.hidden_cycles;
        if (!w.ok) {
          if (fitted) ++arm_view_.hidden_refusals;
          target->status = MapStatus::Invalid;
          target->reason = w.reason;
        }
      }
    }
  }
  // Truth, on a new frame's pose only (simulated cameras): the figures `run` prints.
  if (!mapped_frame || !target->ok() || !mapped_frame->truth) return;
  ++arm_view_.poses_judged;
  const double standoff = routine_->standoff_m;
  if (robotPixelsUnderTool(*mapped_frame, target->pose, standoff, config_.camera_to_base, 0.03) > 0)
    ++arm_view_.poses_on_robot_pixels;
  if (const auto truth = truthUnderTool(*mapped_frame, target->pose, standoff, config_.camera_to_base)) {
    const Eigen::Vector3d fitted_normal = -target->pose.rotation().col(2);
    normal_errors_.add(std::acos(std::clamp(fitted_normal.dot(truth->normal), -1.0, 1.0)) * 180.0 / 3.14159265358979323846);
  }
}

ArmViewFigures Engine::armViewFigures() const {
  ArmViewFigures f = arm_view_;
  f.normal_error_median_deg = normal_errors_.medianDeg();
  f.normal_errors = normal_errors_.count();
  return f;
}

void Engine::recordCycle(const EngineSnapshot& snap, double cycle_us, double frame_to_pose_us) {
  CycleRecord r;
  r.cycle = snap.cycle;
  r.time = snap.time;
  r.state = snap.state;
  r.safety_mode = snap.safety_mode;
  r.halt_reason = snap.halt_reason;
  r.target = snap.target;
  r.target_valid = snap.target_valid;
  r.executed = snap.executed;
  r.executed_valid = snap.executed_valid;
  r.range_m = snap.range_m;
  r.progress = snap.progress;
  r.tally = snap.tally;
  r.canonical_tangent = snap.canonical_tangent;
  r.standoff_m = routine_ ? routine_->standoff_m : 0.0;
  r.cycle_us = cycle_us;
  r.frame_to_pose_us = frame_to_pose_us;
  r.frame = last_frame_;
  if (!record_sink_->cycles.push(std::move(r))) record_sink_->cycles_dropped.fetch_add(1, std::memory_order_relaxed);
}

void Engine::startThread() {
  if (thread_.joinable()) return;
  quit_ = false;
  thread_ = std::thread([this] { threadMain(); });
}

void Engine::stopThread() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
}

void Engine::threadMain() {
  // Ask for a real-time class; without the privilege the engine still runs, at normal priority.
  sched_param param{};
  param.sched_priority = 20;
  if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0)
    emitEvent(EngineEventKind::Info, HaltReason::None, Clock::now(), "engine thread runs SCHED_FIFO priority 20");
  else
    emitEvent(EngineEventKind::Info, HaltReason::None, Clock::now(),
         "engine thread runs at normal priority (no permission for SCHED_FIFO)");
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  auto next = Clock::now();
  while (!quit_.load(std::memory_order_acquire)) {
    runCycleScheduled(Clock::now(), next);
    next += period;
    const auto now = Clock::now();
    if (next + period < now) next = now;  // fell far behind: do not burst to catch up
    std::this_thread::sleep_until(next);
  }
}

}  // namespace bath
