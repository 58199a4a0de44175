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

namespace bath {
namespace {

constexpr int kMaxRecent = 8;
const QString kRecentKey = QStringLiteral("routines/recent");

// One edit of the routine: the whole routine before and after, so every kind of edit undoes alike.
class RoutineEdit final : public QUndoCommand {
 public:
  RoutineEdit(MainWindow* window, RoutineDocument before, RoutineDocument after, const QString& text)
      : QUndoCommand(text), window_(window), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { window_->applyRoutine(before_); }
  void redo() override { window_->applyRoutine(after_); }

 private:
  MainWindow* window_;
  RoutineDocument before_;
  RoutineDocument after_;
};

}  // namespace

void MainWindow::applyRoutine(const RoutineDocument& routine) {
  routine_ = routine;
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
  r.drawn_points = points;
  r.drawn_times_s = times_s;
  onRoutineEdited(r, tr("draw own path"));
}

void MainWindow::onRoutineEdited(const RoutineDocument& routine, const QString& what) {
  if (routine == routine_) return;
  undo_stack_->push(new RoutineEdit(this, routine_, routine, what));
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
    applyRoutine(RoutineDocument{});
    undo_stack_->setClean();
    updateTitle();
  });
}

bool MainWindow::openRoutine(const QString& path) {
  QString error;
  const auto routine = loadRoutineFile(path, &error);
  if (!routine) {
    showProblem(tr("Open routine"), error);
    return false;
  }
  undo_stack_->clear();
  routine_path_ = path;
  applyRoutine(*routine);
  undo_stack_->setClean();
  rememberRecent(path);
  updateTitle();
  statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
  return true;
}

void MainWindow::openRoutineDialog() {
  maybeSaveThen([this] {
    askOpenPath(this, FileKind::Routine, tr("Open routine"), tr("Washing routines (*.bathroutine *.json)"),
                [this](const QString& path) { openRoutine(path); });
  });
}

bool MainWindow::saveRoutineAs(const QString& path) {
  QString error;
  if (!saveRoutineFile(routine_, path, &error)) {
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
  askSavePath(this, FileKind::Routine, tr("Save routine"), routine_path_.isEmpty() ? tr("routine.bathroutine") : routine_path_,
              tr("Washing routines (*.bathroutine)"), [this, then = std::move(then)](QString path) {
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
