// MainWindow: devices, the engine (Start/Stop, state in plain words), and the live preview.
#include "engine/engine.h"
#include "engine/routine.h"
#include "widgets/cloud_view.h"
#include "widgets/depth_image_view.h"
#include "widgets/dialogs.h"
#include "widgets/device_names.h"
#include "widgets/live_preview.h"
#include "widgets/plots_panel.h"
#include "widgets/routine_document.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"
#include "widgets/routine_preview.h"
#include "widgets/wash_summary.h"

#include <QDockWidget>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>

#include <cmath>

namespace bath {
namespace {

// The engine's body region (it sets the surface speed cap) for a region preset.
std::string engineRegion(const QString& preset) {
  if (preset.endsWith(QLatin1String("arm"))) return "arm";
  if (preset.endsWith(QLatin1String("leg"))) return "leg";
  return preset.toStdString();
}

QString haltText(HaltReason reason) {
  switch (reason) {
    case HaltReason::StopCommand: return MainWindow::tr("Stopped by you. Nothing is moving. Press Start to begin again.");
    case HaltReason::ArmDisconnected:
      return MainWindow::tr("Stopped: the arm is not connected. Check the arm, then press Start.");
    case HaltReason::StaleCamera:
      return MainWindow::tr("Holding still: the camera picture stopped coming. It continues when the camera is back.");
    case HaltReason::CycleOverrun:
      return MainWindow::tr("Holding still: the computer was too slow for a moment. It continues by itself.");
    case HaltReason::RegionLost:
      return MainWindow::tr("Holding still: the camera lost sight of the body area. It continues when it is seen again.");
    case HaltReason::InvalidPose:
    case HaltReason::NonFinitePose:
    case HaltReason::NonOrthonormalPose:
    case HaltReason::StepTooLarge:
      return MainWindow::tr("Holding still: the body surface could not be followed safely here.");
    case HaltReason::OutsideWorkspace:
      return MainWindow::tr("Holding still: the next point is outside the arm's safe working area.");
    case HaltReason::Holdoff: return MainWindow::tr("Waiting a moment before continuing…");
    case HaltReason::OperatorLost:
      return MainWindow::tr("Stopped: the screen did not respond for a moment, so Stop could not have been pressed. "
                            "Press Start to continue.");
    case HaltReason::None:
    case HaltReason::kCount: break;
  }
  return MainWindow::tr("Holding still.");
}

}  // namespace

void MainWindow::stopEverything() {
  // First and unconditionally: the engine's stop is an atomic latch its next cycle acts on.
  system_.engine().stop();
  updateStartButton();
  setStateText(stateText());
}

void MainWindow::setStateText(const QString& text) {
  if (state_label_->text() == text) return;
  // A long sentence (the end of a wash with its reasons) gets a smaller type so that all of it fits
  // the bar's three lines; the short ones stay large.
  const bool long_text = text.size() > 110;
  if (long_text != state_label_->property("longText").toBool()) {
    state_label_->setProperty("longText", long_text);
    state_label_->setStyleSheet(long_text ? QStringLiteral("font-size: 12pt; font-weight: bold;")
                                          : QStringLiteral("font-size: 15pt; font-weight: bold;"));
  }
  state_label_->setText(text);
}

bool MainWindow::armCanMove() const {
  // Running and halting move; a fault resumes by itself once it clears. Paused, ready, stopped and
  // finished do not move without a new Start.
  const EngineState s = system_.engine().state();
  return s == EngineState::Running || s == EngineState::Halting || s == EngineState::Faulted;
}

bool MainWindow::recordingEnded() const {
  const Camera* camera = system_.camera();
  return camera && camera->status().state == SourceState::Ended;
}

void MainWindow::playRecordingAgain() {
  chooseCamera(QString::fromStdString(system_.cameraSpec()));
}

std::optional<Routine> MainWindow::engineRoutine(QString* why) const { return engineRoutineFor(routine_, why); }

std::optional<Routine> MainWindow::engineRoutineFor(const RoutineDocument& step, QString* why) const {
  const auto path = bath::routinePath(step, why);
  if (!path) return std::nullopt;
  Routine r;
  r.path_name = step.path_name.toStdString();
  r.path = *path;
  r.speed_m_s = step.speed_cm_s / 100.0;
  r.repetitions = step.repetitions;
  r.region = engineRegion(step.region_preset);
  r.region_spec = regionSpecFor(step, why);
  if (r.region_spec.empty()) return std::nullopt;
  r.obstacles = routineObstacles(step);
  return r;
}

void MainWindow::showSteps(const EngineSnapshot* newest) {
  // How far the wash got with each step, once it runs the wash on screen (same number of steps).
  const bool running_this = newest && newest->step_count == static_cast<std::size_t>(wash_.steps.size()) &&
                            newest->state != EngineState::Stopped && newest->state != EngineState::Ready;
  const bool stopped_after = newest && newest->step_count == static_cast<std::size_t>(wash_.steps.size()) &&
                             newest->state == EngineState::Stopped && system_.engine().stopCount() > stops_at_start_;
  QStringList labels;
  for (int i = 0; i < wash_.steps.size(); ++i) {
    QString line = RoutinePanel::stepLabel(i, wash_.steps[i]);
    if (running_this || stopped_after) {
      const auto& done = newest->finished_step_tallies;
      const auto k = static_cast<std::size_t>(i);
      const std::size_t done_count = done ? done->size() : 0;
      if (k < done_count) line += tr(" · done, %L1 % washed").arg(washedPercent((*done)[k]));
      else if (k == done_count && newest->transfer_phase != TransferPhase::None)
        line += tr(" · moving here");
      else if (k == newest->step_index && !stopped_after)
        line += tr(" · washing, %L1 %").arg(static_cast<int>(std::lround(100.0 * newest->step_progress)));
    }
    labels << line;
  }
  routine_panel_->setSteps(labels, step_);
}

void MainWindow::startRoutine() {
  updateStartButton();
  if (!start_blocker_.isEmpty()) {
    showProblem(tr("Start"), start_blocker_);
    return;
  }
  if (!engine_routine_) {
    showProblem(tr("Start"), engine_routine_problem_);
    return;
  }
  if (!engine_plan_) {
    showProblem(tr("Start"), engine_routine_problem_);
    return;
  }
  Engine& engine = system_.engine();
  if (replaying_) plots_->showLive();
  // After a stop (latched), a finished routine or a fault, the engine starts over from a reset.
  const EngineState s = engine.state();
  // A resumed pause continues its session; anything else is a new one.
  if (s != EngineState::Paused || system_.recorder().activeSession() == 0) beginSession();
  if (s == EngineState::Stopped || s == EngineState::Finished || s == EngineState::Faulted) engine.reset();
  if (!engine.loadPlan(*engine_plan_) || !engine.start()) {
    system_.recorder().end("start refused: the arm controller was busy");
    showProblem(tr("Start"), tr("The arm controller is busy; press Start again in a moment."));
    return;
  }
  stops_at_start_ = engine.stopCount();
  routine_panel_->setEditable(false);
  state_label_->setText(tr("Starting…"));
}

void MainWindow::beginSession() {
  SessionRecorder& recorder = system_.recorder();
  if (!recorder.recording()) {
    statusBar()->showMessage(
        tr("This run is not recorded: %1").arg(QString::fromStdString(system_.sessionsProblem())), 10000);
    return;
  }
  SessionInfo info;
  info.experiment = "gui";
  info.camera_spec = system_.cameraSpec();
  info.arm_spec = system_.armSpec();
  QJsonObject settings;
  settings.insert(QStringLiteral("speed_cm_s"), routine_.speed_cm_s);
  settings.insert(QStringLiteral("repetitions"), routine_.repetitions);
  settings.insert(QStringLiteral("region_preset"), routine_.region_preset);
  if (engine_routine_) settings.insert(QStringLiteral("region_spec"), QString::fromStdString(engine_routine_->region_spec));
  settings.insert(QStringLiteral("mapper"), QStringLiteral("fitter"));
  settings.insert(QStringLiteral("motion"), QStringLiteral("planner"));
  info.settings_json = QJsonDocument(settings).toJson(QJsonDocument::Compact).toStdString();
  info.routine_json = QJsonDocument(washToJson(wash_)).toJson(QJsonDocument::Compact).toStdString();
  std::string error;
  if (recorder.begin(info, &error) == 0)
    statusBar()->showMessage(tr("This run is not recorded: %1").arg(QString::fromStdString(error)), 10000);
}

void MainWindow::onReplay(const QString& title, const std::vector<SessionSample>& samples) {
  const EngineState s = system_.engine().state();
  if (s == EngineState::Running || s == EngineState::Halting) {
    showProblem(tr("Replay"), tr("A session cannot be replayed while washing. Stop first."));
    return;
  }
  plots_dock_->show();
  plots_->showSession(title, samples);
}

QString MainWindow::stateText() const {
  EngineSnapshot snap;
  return stateTextFor(system_.engine().snapshot(&snap) ? &snap : nullptr);
}

QString MainWindow::stateTextFor(const EngineSnapshot* newest) const {
  if (!system_.arm()) return tr("Arm not connected — open Devices to connect it.");
  const bool moving = newest && (newest->state == EngineState::Running || newest->state == EngineState::Halting);
  if (recordingEnded() && !moving) return tr("The recording has ended. Nothing is moving.");
  if (!newest) return tr("Ready. Nothing is moving.");
  const EngineSnapshot& snap = *newest;
  if (snap.arm != ArmConnection::Connected) return tr("Arm not connected — check the arm or open Devices.");
  switch (snap.state) {
    case EngineState::Stopped:
      if (system_.engine().stopCount() > stops_at_start_) {
        QString text = tr("Stopped by you. Nothing is moving.");
        if (snap.tally.accounted() > 0.0) {
          const QString losses = lossesText(snap.tally, routine_.region_preset);
          text += QLatin1Char(' ') + (losses.isEmpty() ? tr("%L1 % of the path was washed.").arg(washedPercent(snap.tally))
                                                       : tr("%L1 % of the path was washed; %2.")
                                                             .arg(washedPercent(snap.tally))
                                                             .arg(losses));
        }
        if (start_blocker_.isEmpty()) text += QLatin1Char(' ') + tr("Press Start to begin again.");
        return text;
      }
      return start_blocker_.isEmpty() ? tr("Ready. Press Start to begin washing.") : tr("Ready. Nothing is moving.");
    case EngineState::Ready: return tr("Ready. Press Start to begin washing.");
    case EngineState::Running:
      if (snap.step_count > 1) {
        const int step = static_cast<int>(snap.step_index) + 1, steps = static_cast<int>(snap.step_count);
        if (snap.transfer_phase != TransferPhase::None) {
          const int done = snap.finished_step_tallies ? static_cast<int>(snap.finished_step_tallies->size()) : 0;
          return tr("Step %1 of %2 done. Moving to step %3, away from the skin…").arg(done).arg(steps).arg(done + 1);
        }
        if (!snap.approached) return tr("Step %1 of %2: moving to the start of the path…").arg(step).arg(steps);
        return tr("Washing step %1 of %2 — %L3 % of its path washed so far.")
            .arg(step)
            .arg(steps)
            .arg(washedPercent(snap.step_tally));
      }
      if (!snap.approached) return tr("Moving to the start of the path…");
      return tr("Washing — %L1 % of the path washed so far.").arg(washedPercent(snap.tally));
    case EngineState::Halting:
      return snap.halt_reason == HaltReason::StopCommand ? tr("Stopping…") : haltText(snap.halt_reason);
    case EngineState::Paused: return tr("Paused. Press Start to continue.");
    case EngineState::Faulted: return haltText(snap.halt_reason);
    case EngineState::Finished: return finishedText(snap.tally, routine_.region_preset);
  }
  return {};
}

void MainWindow::tick() {
  // The screen is alive: the engine's watchdog halts the arm when this stops (a frozen screen
  // could not take the carer's Stop).
  system_.engine().operatorAlive();
  pollCamera();
  // The engine's snapshot, labels and plots need no more than the display's ~30 Hz.
  const auto now = Clock::now();
  if (now - last_engine_poll_ >= std::chrono::milliseconds(30)) {
    last_engine_poll_ = now;
    pollEngine();
  }
}

void MainWindow::pollCamera() {
  Camera* camera = system_.camera();
  if (!camera) {
    updateCameraStatus();
    return;
  }
  if (camera->status().state == SourceState::Ended && armCanMove()) {
    // Nothing more will come: a routine must not wait for a camera that is not coming back.
    system_.engine().stop();
    statusBar()->showMessage(tr("The recording has ended: the arm was stopped."), 10000);
  }
  const DepthFramePtr frame = camera->latest();
  if (frame && (!have_frame_ || frame->sequence != last_sequence_)) {
    have_frame_ = true;
    last_sequence_ = frame->sequence;
    const auto now = Clock::now();
    frame_times_.push_back(now);
    while (!frame_times_.empty() && now - frame_times_.front() > std::chrono::seconds(2)) frame_times_.pop_front();
    if (frame_times_.size() >= 2) {
      const double span_s = std::chrono::duration<double>(frame_times_.back() - frame_times_.front()).count();
      fps_ = span_s > 0.0 ? static_cast<double>(frame_times_.size() - 1) / span_s : 0.0;
    }
    // The preview (segmentation and path fit on this thread, the engine fits its own) at most ten
    // times a second: the drawn path moves with breathing by millimetres, while the views show
    // every frame.
    if (now - last_preview_ >= std::chrono::milliseconds(100)) {
      last_preview_ = now;
      showPreview(preview_->update(frame));
    }
    cloud_view_->setFrame(frame);
    depth_view_->setFrame(frame);
  }
  updateCameraStatus();
}

void MainWindow::showPreview(const PreviewResult& preview) {
  preview_ok_ = preview.region_ok && preview.valid_poses > 0;
  if (qEnvironmentVariableIsSet("BATH_DEBUG_EVENTS")) qInfo("preview ok=%d valid=%d %s", preview.region_ok, preview.valid_poses, qPrintable(preview.region_text.left(50)));
  preview_length_m_ = preview.path_length_m;
  routine_panel_->setRegionSummary(preview.region_text, preview.region_ok);
  depth_view_->setRegionMask(preview.mask, preview.width, preview.height);
  depth_view_->setRegionBox(routine_.region_rect);
  depth_view_->setPathOverlay(preview.path_uv, preview.path_valid);
  cloud_view_->setRegionMask(preview.mask, preview.width, preview.height);
  cloud_view_->setPreviewPath(preview.path_xyz, preview.path_xyz_valid);
  cloud_view_->setPreviewPoses(preview.path_poses, preview.path_xyz_valid);
  if (preview_ok_ && preview_length_m_ > 0.0) {
    const double cap_m_s = std::min(routine_.speed_cm_s / 100.0, 0.10);
    routine_panel_->setExpectedDuration(preview_length_m_ * routine_.repetitions / cap_m_s);
  } else {
    routine_panel_->setExpectedDuration(-1.0);
  }
}

void MainWindow::pollEngine() {
  // Engine events: a refused command or a halt goes to the status bar in the engine's words, so a
  // researcher can see it; the state label says it in plain words.
  plots_->appendLive(system_.recorder().takeLive());
  while (auto event = system_.engine().popEvent()) {
    if (event->kind == EngineEventKind::CommandRefused || event->kind == EngineEventKind::Rejected)
      statusBar()->showMessage(QString::fromStdString(event->message), 10000);
    if (qEnvironmentVariableIsSet("BATH_DEBUG_EVENTS")) qInfo("engine: %s", event->message.c_str());
  }
  EngineSnapshot snap;
  const bool have = system_.engine().snapshot(&snap);
  // The plan for RViz2: a copy for the publisher's own thread (the engine's snapshot has one reader).
  if (have && system_.publishingPlan())
    system_.offerPlan(snap, engine_routine_ ? engine_routine_->region_spec : std::string());
  const bool moving = have && (snap.state == EngineState::Running || snap.state == EngineState::Halting);
  routine_panel_->setEditable(!moving);
  if (replaying_) {
    // The replayed session's pose stays in the 3-D view.
  } else if (have && snap.target_valid && (snap.state == EngineState::Running || snap.state == EngineState::Halting ||
                                    snap.state == EngineState::Faulted || snap.state == EngineState::Paused)) {
    // The target is the tool's pose, stand-off off the skin along its z: the carer is shown where the
    // sponge touches, in both views.
    const double standoff_m = engine_routine_ ? engine_routine_->standoff_m : 0.0;
    cloud_view_->setTargetPose(snap.target, standoff_m);
    const DepthFramePtr frame = system_.camera() ? system_.camera()->latest() : nullptr;
    if (frame) {
      // Base frame = camera frame unless extrinsics are configured; project the contact into the image.
      const Eigen::Vector3d p = snap.target.position + standoff_m * snap.target.rotation().col(2);
      const Intrinsics& k = frame->intrinsics;
      if (p.z() > 0.0) depth_view_->setTarget(QPointF(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy));
    }
  } else {
    cloud_view_->setTargetPose(std::nullopt);
    depth_view_->setTarget(QPointF(-1.0, -1.0));
  }
  if (have && snap.executed_valid)
    cloud_view_->setExecutedPose(snap.executed, std::chrono::duration<double>(snap.time.time_since_epoch()).count());
  else
    cloud_view_->setExecutedPose(std::nullopt, 0.0);
  // The bar shows what was washed, never how far the clock got: a skipped stretch is not washed.
  const WashTally tally = have ? snap.tally : WashTally{};
  progress_->setValue(washedPercent(tally));
  progress_->setFormat(have && snap.step_count > 1 ? tr("Step %1 of %2 · %3")
                                                         .arg(snap.step_index + 1)
                                                         .arg(snap.step_count)
                                                         .arg(progressBarText(tally))
                                                   : progressBarText(tally));
  showSteps(have ? &snap : nullptr);
  updateStartButtonFor(have ? &snap : nullptr);
  setStateText(stateTextFor(have ? &snap : nullptr));
  if (!system_.arm()) {
    arm_label_->setText(tr("Arm: not connected"));
  } else {
    const QString name = DeviceNames::arm(system_.armSpec(), system_.arm()->description());
    const bool connected = have && snap.arm == ArmConnection::Connected;
    arm_label_->setText(!connected ? tr("Arm: %1 · not connected").arg(name)
                        : moving   ? tr("Arm: %1 · moving").arg(name)
                                   : tr("Arm: %1 · still").arg(name));
  }
}

void MainWindow::updateStartButton() {
  EngineSnapshot snap;
  updateStartButtonFor(system_.engine().snapshot(&snap) ? &snap : nullptr);
}

void MainWindow::updateStartButtonFor(const EngineSnapshot* newest) {
  const bool have = newest != nullptr;
  const bool moving_now = have && (newest->state == EngineState::Running || newest->state == EngineState::Halting);
  static const EngineSnapshot kNone;
  const EngineSnapshot& snap = have ? *newest : kNone;
  QString why;
  if (!system_.arm()) {
    why = tr("Connect the arm first (Devices menu).");
  } else if (!have || snap.arm != ArmConnection::Connected) {
    why = tr("Waiting for the arm to connect.");
  } else if (snap.state == EngineState::Running || snap.state == EngineState::Halting) {
    why = tr("Washing is under way.");
  } else if (snap.state == EngineState::Faulted && snap.halt_reason != HaltReason::ArmDisconnected &&
             snap.halt_reason != HaltReason::OperatorLost && snap.halt_reason != HaltReason::StopCommand) {
    // A hold that ends by itself: Start would do nothing a carer could see, so it is not offered.
    why = tr("The arm is holding still and goes on by itself. Press STOP to end the wash.");
  } else if (recordingEnded()) {
    why = tr("The recording has ended. Play it again or choose another camera in the Devices menu.");
  } else if (!engine_routine_) {
    why = engine_routine_problem_;
  } else if (!preview_ok_) {
    why = tr("The body area is not found yet.");
  }
  start_blocker_ = why;
  start_button_->setEnabled(why.isEmpty());
  start_button_->setToolTip(why.isEmpty() ? tr("Start washing with this routine") : why);
  start_hint_->setText(recordingEnded() && !moving_now
                           ? why + QStringLiteral(" <a href=\"replay\">%1</a>").arg(tr("Play the recording again"))
                           : why.toHtmlEscaped());
}

void MainWindow::updateCameraStatus() {
  Camera* camera = system_.camera();
  if (!camera) {
    camera_label_->setText(tr("No camera — open Devices to choose one"));
    return;
  }
  const SourceStatus status = camera->status();
  const QString name = DeviceNames::camera(system_.cameraSpec(), camera->description());
  switch (status.state) {
    case SourceState::Running:
      camera_label_->setText(tr("Camera: %1 · %2 frames/s").arg(name, QLocale().toString(fps_, 'f', 0)));
      break;
    case SourceState::Paused: camera_label_->setText(tr("Camera: %1 · paused").arg(name)); break;
    case SourceState::Ended: camera_label_->setText(tr("Camera: %1 · recording ended").arg(name)); break;
    case SourceState::Error:
      camera_label_->setText(tr("Camera problem: %1").arg(QString::fromStdString(status.message)));
      break;
    case SourceState::Stopped: camera_label_->setText(tr("Camera: %1 · stopped").arg(name)); break;
  }
}

void MainWindow::onRegionBoxDrawn(const QRect& box) {
  RoutineDocument r = routine_;
  r.region_rect = box;
  if (r.region_preset == QLatin1String("back") && box.isEmpty()) r.region_preset = QStringLiteral("custom");
  onRoutineEdited(r, tr("adjust body region"));
}

void MainWindow::buildDevicesMenu(QMenu* menu) {
  QMenu* cameras = menu->addMenu(tr("&Camera"));
  for (const CameraSpecHelp& help : cameraSpecs()) {
    const QString spec = QString::fromStdString(help.spec);
    if (spec.contains(QLatin1String("DIR")) || spec.contains(QLatin1String("FILE"))) continue;
    const QString clean = spec.section(QLatin1Char('['), 0, 0);
    QAction* a = cameras->addAction(DeviceNames::cameraChoice(help.spec, help.summary));
    a->setCheckable(true);
    a->setChecked(clean.toStdString() == system_.cameraSpec());
    connect(a, &QAction::triggered, this, [this, clean] { chooseCamera(clean); });
  }
  cameras->addSeparator();
  cameras->addAction(tr("Open a recorded sequence…"), this, [this] {
    askOpenPath(this, FileKind::Recording, [this] { return tr("Recorded sequence"); }, [] { return QString(); },
                [this](const QString& dir) { chooseCamera(QStringLiteral("seq:") + dir); });
  });
  cameras->addAction(tr("Open a point cloud file…"), this, [this] {
    askOpenPath(this, FileKind::PointCloud, [this] { return tr("Point cloud"); }, [this] { return tr("Point clouds (*.pcd)"); },
                [this](const QString& file) { chooseCamera(QStringLiteral("pcd:") + file); });
  });
  const QString spec = QString::fromStdString(system_.cameraSpec());
  if (spec.startsWith(QLatin1String("seq:")) || spec.startsWith(QLatin1String("pcd:"))) {
    // A recording ends; the carer can play it again, or have it start over by itself.
    QAction* again = cameras->addAction(tr("Play the recording again"), this, &MainWindow::playRecordingAgain);
    again->setObjectName(QStringLiteral("playAgainAction"));
    QAction* loop = cameras->addAction(tr("Loop the recording"));
    loop->setObjectName(QStringLiteral("loopRecordingAction"));
    loop->setCheckable(true);
    loop->setChecked(system_.loopRecordings());
    connect(loop, &QAction::toggled, this, [this](bool on) {
      system_.setLoopRecordings(on);
      playRecordingAgain();
    });
  }
  QMenu* arms = menu->addMenu(tr("&Arm"));
  QAction* sim = arms->addAction(tr("Simulated arm"));
  sim->setCheckable(true);
  sim->setChecked(system_.armSpec() == "sim");
  connect(sim, &QAction::triggered, this, [this] { chooseArm(QStringLiteral("sim")); });
  QAction* dds = arms->addAction(tr("ROS 2 robot (DDS, this computer only)"));
  dds->setCheckable(true);
  dds->setChecked(system_.armSpec() == "dds");
  connect(dds, &QAction::triggered, this, [this] { chooseArm(QStringLiteral("dds")); });
  // The plan for RViz2; always on while the camera or the arm is ROS 2.
  menu->addSeparator();
  QAction* plan = menu->addAction(tr("Publish the plan to ROS 2"));
  plan->setObjectName(QStringLiteral("publishPlanAction"));
  plan->setCheckable(true);
  plan->setChecked(system_.publishingPlan());
  plan->setEnabled(!system_.planPublishedByItself());
  connect(plan, &QAction::toggled, this, [this, plan](bool on) {
    QSettings().setValue(QLatin1String(kPublishPlanSetting), on);
    std::string error;
    if (!system_.setPublishPlan(on, &error)) {
      const QSignalBlocker quiet(plan);
      plan->setChecked(false);
      showProblem(tr("ROS 2"), tr("The plan cannot be published to ROS 2: %1").arg(QString::fromStdString(error)));
    }
  });
}

void MainWindow::chooseCamera(const QString& spec) {
  std::string error;
  if (!system_.setCamera(spec.toStdString(), &error)) {
    showProblem(tr("Camera"), tr("The camera could not be changed: %1").arg(QString::fromStdString(error)));
    return;
  }
  have_frame_ = false;
  frame_times_.clear();
  fps_ = 0.0;
  menuBar()->clear();
  buildMenus();
  statusBar()->showMessage(tr("Camera changed."), 5000);
}

void MainWindow::chooseArm(const QString& spec) {
  std::string error;
  if (!system_.setArm(spec.toStdString(), &error)) {
    showProblem(tr("Arm"), tr("The arm could not be changed: %1").arg(QString::fromStdString(error)));
    return;
  }
  menuBar()->clear();
  buildMenus();
  statusBar()->showMessage(tr("Arm changed."), 5000);
}

}  // namespace bath
