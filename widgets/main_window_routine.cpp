// MainWindow: the routine as a document — edits on the undo stack, open/save, recent files, quit prompt.
#include "engine/path_library.h"
#include "engine/routine.h"
#include "widgets/main_window.h"
#include "widgets/dialogs.h"
#include "widgets/live_preview.h"
#include "widgets/routine_panel.h"
#include "widgets/routine_preview.h"

#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QUndoCommand>

#include <algorithm>

namespace bath {
namespace {

constexpr int kMaxRecent = 8;
const QString kRecentKey = QStringLiteral("routines/recent");

// One edit of the wash: the whole wash (and the selected step) before and after, so every kind of
// edit undoes alike.
class RoutineEdit final : public QUndoCommand {
 public:
  RoutineEdit(MainWindow* window, WashDocument before, int before_step, WashDocument after, int after_step,
              const QString& text)
      : QUndoCommand(text),
        window_(window),
        before_(std::move(before)),
        after_(std::move(after)),
        before_step_(before_step),
        after_step_(after_step) {}
  void undo() override { window_->applyWash(before_, before_step_); }
  void redo() override { window_->applyWash(after_, after_step_); }

 private:
  MainWindow* window_;
  WashDocument before_;
  WashDocument after_;
  int before_step_;
  int after_step_;
};

}  // namespace

void MainWindow::applyRoutine(const RoutineDocument& routine) {
  WashDocument wash;
  wash.steps = {routine};
  applyWash(wash, 0);
}

void MainWindow::applyWash(const WashDocument& wash, int step) {
  wash_ = wash;
  if (wash_.steps.isEmpty()) wash_.steps = {RoutineDocument{}};
  step_ = std::clamp(step, 0, static_cast<int>(wash_.steps.size()) - 1);
  routine_ = wash_.steps[step_];
  // Every step as the engine will get it; the first that has none says why.
  auto plan = std::make_shared<WashPlan>();
  plan->transfer_distance_m = wash_.transfer_distance_m;
  QString plan_problem;
  for (int i = 0; i < wash_.steps.size() && plan_problem.isEmpty(); ++i) {
    QString why;
    auto r = engineRoutineFor(wash_.steps[i], &why);
    if (!r) {
      plan_problem = wash_.steps.size() > 1 ? tr("Step %1: %2").arg(i + 1).arg(why) : why;
      break;
    }
    r->step_name = RoutinePanel::stepLabel(i, wash_.steps[i]).toStdString();
    plan->steps.push_back(std::move(*r));
  }
  if (plan_problem.isEmpty())
    if (const std::string invalid = plan->validate(); !invalid.empty()) plan_problem = QString::fromStdString(invalid);
  engine_plan_ = plan_problem.isEmpty() ? std::shared_ptr<const WashPlan>(std::move(plan)) : nullptr;
  showSteps(nullptr);
  routine_panel_->setRoutine(routine_);
  QString error;
  const auto path = bath::routinePath(routine_, &error);
  routine_panel_->setPathPoints(path ? toQPoints(path->points()) : QVector<QPointF>{});
  QVector<QPointF> planned;
  if (path && !routine_.sensitive_areas.isEmpty()) planned = plannedMotion(routine_, *path, &error);
  routine_panel_->setPlannedPoints(planned);
  engine_routine_problem_.clear();
  auto engine_routine = engineRoutine(&engine_routine_problem_);
  engine_routine_ = engine_routine ? std::make_shared<const Routine>(std::move(*engine_routine)) : nullptr;
  if (engine_routine_ && !engine_plan_) {
    engine_routine_problem_ = plan_problem;
    engine_routine_.reset();
  }
  std::optional<Routine> previewed;
  if (engine_routine_) {
    previewed = *engine_routine_;
    // Around sensitive areas the preview follows the planned motion, as the arm will.
    if (planned.size() >= 2) {
      std::vector<Eigen::Vector2d> pts;
      for (const QPointF& p : planned) pts.emplace_back(p.x(), p.y());
      const CanonicalPath planned_path("planned", pts);
      if (!planned_path.empty()) previewed->path = planned_path;
    }
  }
  preview_->configure(routine_, previewed);
  have_frame_ = false;  // refit the preview on the newest frame now
  last_preview_ = {};
  if (!error.isEmpty()) statusBar()->showMessage(error, 10000);
}

void MainWindow::onDrawingFinished(const QVector<QPointF>& points, const QVector<double>& times_s) {
  QString error;
  if (!learnDrawnPath(points, times_s, &error)) {
    showProblem(tr("Draw my own"), error);
    return;
  }
  RoutineDocument r = routine_;
  r.path_name = QStringLiteral("custom");
  r.path_params.clear();
  r.drawn_points = points;
  r.drawn_times_s = times_s;
  onRoutineEdited(r, tr("draw own path"));
}

void MainWindow::onRoutineEdited(const RoutineDocument& routine, const QString& what) {
  if (routine == routine_) return;
  WashDocument after = wash_;
  after.steps[step_] = routine;
  undo_stack_->push(new RoutineEdit(this, wash_, step_, after, step_, what));
}

void MainWindow::onStepSelected(int index) {
  if (index == step_ || index < 0 || index >= wash_.steps.size()) return;
  applyWash(wash_, index);
}

void MainWindow::onStepCommand(int command) {
  WashDocument after = wash_;
  int selected = step_;
  QString what;
  switch (static_cast<RoutinePanel::StepCommand>(command)) {
    case RoutinePanel::StepCommand::Add:
      if (after.steps.size() >= WashDocument::kMaxSteps) return;
      after.steps.insert(step_ + 1, RoutineDocument{});
      selected = step_ + 1;
      what = tr("add step");
      break;
    case RoutinePanel::StepCommand::Duplicate:
      if (after.steps.size() >= WashDocument::kMaxSteps) return;
      after.steps.insert(step_ + 1, routine_);
      selected = step_ + 1;
      what = tr("duplicate step");
      break;
    case RoutinePanel::StepCommand::Remove:
      if (after.steps.size() <= 1) return;
      after.steps.removeAt(step_);
      selected = std::min(step_, static_cast<int>(after.steps.size()) - 1);
      what = tr("remove step");
      break;
    case RoutinePanel::StepCommand::MoveUp:
      if (step_ == 0) return;
      after.steps.swapItemsAt(step_, step_ - 1);
      selected = step_ - 1;
      what = tr("move step earlier");
      break;
    case RoutinePanel::StepCommand::MoveDown:
      if (step_ + 1 >= after.steps.size()) return;
      after.steps.swapItemsAt(step_, step_ + 1);
      selected = step_ + 1;
      what = tr("move step later");
      break;
  }
  undo_stack_->push(new RoutineEdit(this, wash_, step_, after, selected, what));
}

void MainWindow::updateTitle() {
  const QString name = routine_path_.isEmpty() ? tr("New routine") : QFileInfo(routine_path_).completeBaseName();
  setWindowTitle(tr("%1[*] — Bath assistant").arg(name));
  setWindowModified(!undo_stack_->isClean());
}

void MainWindow::newRoutine() {
  maybeSaveThen([this] {
    undo_stack_->clear();
    routine_path_.clear();
    applyWash(WashDocument{}, 0);
    undo_stack_->setClean();
    updateTitle();
  });
}

bool MainWindow::openRoutine(const QString& path) {
  QString error;
  const auto wash = loadWashFile(path, &error);
  if (!wash) {
    showProblem(tr("Open routine"), error);
    return false;
  }
  undo_stack_->clear();
  routine_path_ = path;
  applyWash(*wash, 0);
  undo_stack_->setClean();
  rememberRecent(path);
  updateTitle();
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::openRoutineDialog() {
  maybeSaveThen([this] {
    askOpenPath(this, FileKind::Routine, [this] { return tr("Open routine"); },
                [this] { return tr("Washing routines (*.bathroutine *.json)"); },
                [this](const QString& path) { openRoutine(path); });
  });
}

bool MainWindow::saveRoutineAs(const QString& path) {
  QString error;
  if (!saveWashFile(wash_, path, &error)) {
    showProblem(tr("Save routine"), error + QLatin1Char('\n') + tr("Your routine is still open and nothing was lost."));
    return false;
  }
  routine_path_ = path;
  undo_stack_->setClean();
  rememberRecent(path);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::saveRoutine() {
  if (routine_path_.isEmpty()) saveRoutineAsDialog();
  else saveRoutineAs(routine_path_);
}

void MainWindow::saveRoutineAsDialog(std::function<void()> then) {
  askSavePath(this, FileKind::Routine, [this] { return tr("Save routine"); },
              routine_path_.isEmpty() ? tr("routine.bathroutine") : routine_path_,
              [this] { return tr("Washing routines (*.bathroutine)"); }, [this, then = std::move(then)](QString path) {
                if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".bathroutine");
                if (saveRoutineAs(path) && then) then();
              });
}

void MainWindow::maybeSaveThen(std::function<void()> proceed) {
  if (undo_stack_->isClean() || qEnvironmentVariableIsSet("BATH_TEST_NO_DIALOGS")) {
    proceed();
    return;
  }
  askQuestion(this, tr("Unsaved routine"), tr("The routine has changes that are not saved. Save them?"),
              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save,
              [this, proceed = std::move(proceed)](QMessageBox::StandardButton answer) {
                if (answer == QMessageBox::Discard) proceed();
                else if (answer == QMessageBox::Save && !routine_path_.isEmpty()) {
                  if (saveRoutineAs(routine_path_)) proceed();
                } else if (answer == QMessageBox::Save) {
                  saveRoutineAsDialog(proceed);
                }
              });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // Closing always stops the arm first; the question about unsaved changes comes after.
  stopEverything();
  if (close_confirmed_ || undo_stack_->isClean() || qEnvironmentVariableIsSet("BATH_TEST_NO_DIALOGS")) {
    event->accept();
    return;
  }
  event->ignore();
  maybeSaveThen([this] {
    close_confirmed_ = true;
    close();
  });
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(kRecentKey).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecent) recent.removeLast();
  settings.setValue(kRecentKey, recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value(kRecentKey).toStringList();
  for (const QString& path : recent) {
    recent_menu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      maybeSaveThen([this, path] { openRoutine(path); });
    })->setToolTip(path);
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

}  // namespace bath
