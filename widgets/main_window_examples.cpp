// MainWindow: File ▸ Open example — the example routines that come with the program, by title, opened
// without a file dialog (widgets/example_routines.h finds them).
#include "widgets/example_routines.h"
#include "widgets/main_window.h"

#include <QAction>
#include <QMenu>
#include <QStatusBar>
#include <QUndoStack>

namespace bath {

void MainWindow::buildExamplesMenu(QMenu* file_menu) {
  QMenu* menu = file_menu->addMenu(tr("Open &example"));
  menu->setObjectName(QStringLiteral("examplesMenu"));
  const QVector<ExampleRoutine> examples = installedExamples();
  for (const ExampleRoutine& example : examples) {
    QAction* action = menu->addAction(example.title, this, [this, example] { openExample(example.path, example.title); });
    action->setToolTip(example.path);
  }
  // Said rather than hidden: a missing folder means a broken installation or a wrong BATH_DATA_DIR.
  if (examples.isEmpty()) {
    menu->setEnabled(false);
    menu->menuAction()->setToolTip(tr("No example routines were found in %1").arg(examplesDir()));
  }
}

bool MainWindow::openExample(const QString& path, const QString& title) {
  if (undo_stack_->isClean() || qEnvironmentVariableIsSet("BATH_TEST_NO_DIALOGS")) return loadExample(path, title);
  // Unsaved changes: the (non-modal) question first; the example opens after Save or Discard.
  maybeSaveThen([this, path, title] { loadExample(path, title); });
  return false;
}

bool MainWindow::loadExample(const QString& path, const QString& title) {
  QString error;
  const auto wash = loadWashFile(path, &error);
  if (!wash) {
    showProblem(tr("Open example"), error);
    return false;
  }
  undo_stack_->clear();
  // The installed file is not the carer's to overwrite: the example opens as a new routine, so Save
  // asks where to keep their own copy, and it does not go into Open recent.
  routine_path_.clear();
  applyWash(*wash, 0);
  undo_stack_->setClean();
  updateTitle();
  statusBar()->showMessage(tr("Opened the example “%1”; Save routine as… keeps your own copy.").arg(title), 8000);
  return true;
}

}  // namespace bath
