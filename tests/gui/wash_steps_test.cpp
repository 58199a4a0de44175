// A wash of several steps in the GUI: the step list adds, duplicates, reorders and removes steps
// (each an undoable edit), selecting a step edits it, the file keeps them (schema version 3), and
// Start runs both steps of a wash to the end with each step's progress in the list; Stop works
// while the arm moves between steps.
#include "devices/arm.h"
#include "engine/engine.h"
#include "engine/path_library.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_preview.h"
#include "widgets/routine_panel.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

namespace {

double commandedSpeed(const bath::RobotSystem& system) {
  const bath::ArmCommand c = system.arm()->lastCommand();
  return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
}

bath::EngineSnapshot snapshotOf(bath::RobotSystem& system) {
  bath::EngineSnapshot s;
  system.engine().snapshot(&s);
  return s;
}

}  // namespace

class WashStepsTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    system_ = std::make_unique<bath::RobotSystem>("sim:box-static", "sim");
    QVERIFY2(system_->devicesProblem().empty(), system_->devicesProblem().c_str());
    window_ = std::make_unique<bath::MainWindow>(*system_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() {
    window_.reset();
    system_.reset();
  }

  void the_step_list_adds_reorders_duplicates_removes_and_undoes() {
    auto* panel = window_->routinePanel();
    auto* list = panel->stepList();
    QVERIFY(list);
    QCOMPARE(list->count(), 1);
    QVERIFY(!panel->findChild<QPushButton*>(QStringLiteral("stepRemove"))->isEnabled());  // never none
    click("stepAdd");
    QCOMPARE(window_->wash().steps.size(), 2);
    QCOMPARE(window_->selectedStep(), 1);
    QCOMPARE(list->count(), 2);
    QCOMPARE(list->currentRow(), 1);
    // The new step is edited with the same controls.
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_spiral")), Qt::LeftButton);
    QCOMPARE(window_->wash().steps[1].path_name, QStringLiteral("spiral"));
    QCOMPARE(window_->wash().steps[0].path_name, QStringLiteral("sinusoid"));
    QVERIFY(list->item(1)->text().startsWith(QStringLiteral("2. ")));
    QVERIFY2(list->item(1)->text().contains(bath::RoutinePanel::pathLabel(QStringLiteral("spiral"))),
             qPrintable(list->item(1)->text()));
    // Earlier: the spiral is washed first, and stays selected.
    click("stepUp");
    QCOMPARE(window_->wash().steps[0].path_name, QStringLiteral("spiral"));
    QCOMPARE(window_->selectedStep(), 0);
    QVERIFY(!panel->findChild<QPushButton*>(QStringLiteral("stepUp"))->isEnabled());
    QCOMPARE(window_->routine().path_name, QStringLiteral("spiral"));
    // Selecting the other step edits it.
    list->setCurrentRow(1);
    QCOMPARE(window_->selectedStep(), 1);
    QCOMPARE(window_->routine().path_name, QStringLiteral("sinusoid"));
    click("stepDuplicate");
    QCOMPARE(window_->wash().steps.size(), 3);
    QCOMPARE(window_->wash().steps[2], window_->wash().steps[1]);
    click("stepDown");  // the last one cannot go later
    QCOMPARE(window_->selectedStep(), 2);
    click("stepRemove");
    QCOMPARE(window_->wash().steps.size(), 2);
    QCOMPARE(list->count(), 2);
    // Every change is one undo.
    window_->undoStack()->undo();
    QCOMPARE(window_->wash().steps.size(), 3);
    window_->undoStack()->undo();  // the duplicate
    window_->undoStack()->undo();  // earlier
    QCOMPARE(window_->wash().steps.size(), 2);
    QCOMPARE(window_->wash().steps[0].path_name, QStringLiteral("sinusoid"));
    QCOMPARE(window_->wash().steps[1].path_name, QStringLiteral("spiral"));
    window_->undoStack()->undo();  // the spiral
    QCOMPARE(window_->wash().steps[1].path_name, QStringLiteral("sinusoid"));
    window_->undoStack()->undo();  // the new step
    QCOMPARE(window_->wash().steps.size(), 1);
    QCOMPARE(list->count(), 1);
  }

  void the_file_keeps_the_steps_and_a_newer_one_is_refused() {
    click("stepAdd");
    QTest::mouseClick(window_->routinePanel()->findChild<QToolButton*>(QStringLiteral("path_raster")), Qt::LeftButton);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("wash.bathroutine"));
    QVERIFY(window_->saveRoutineAs(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(json.value(QStringLiteral("schema_version")).toInt(), 3);
    QCOMPARE(json.value(QStringLiteral("steps")).toArray().size(), 2);
    window_->applyRoutine(bath::RoutineDocument{});
    QCOMPARE(window_->wash().steps.size(), 1);
    QVERIFY(window_->openRoutine(path));
    QCOMPARE(window_->wash().steps.size(), 2);
    QCOMPARE(window_->wash().steps[1].path_name, QStringLiteral("raster"));
    // A newer file, and a broken step, say so and change nothing.
    QFile newer(dir.filePath(QStringLiteral("newer.bathroutine")));
    QVERIFY(newer.open(QIODevice::WriteOnly));
    newer.write(R"({"format": "bathassist-routine", "schema_version": 4, "steps": []})");
    newer.close();
    QVERIFY(!window_->openRoutine(newer.fileName()));
    QFile broken(dir.filePath(QStringLiteral("broken.bathroutine")));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write(R"({"format": "bathassist-routine", "schema_version": 3,
                     "steps": [{"path": {"name": "raster"}}, {"path": {"name": "raster"}, "speed_cm_s": 50}]})");
    broken.close();
    QString error;
    QVERIFY(!bath::loadWashFile(broken.fileName(), &error));
    QVERIFY2(error.contains(QStringLiteral("Step 2: ")), qPrintable(error));
    QCOMPARE(window_->wash().steps.size(), 2);
  }

  void a_files_path_settings_are_kept_saved_and_dropped_with_another_path() {
    // docs/examples/whole-body.bathroutine: the raster's 10 rows and the columns' 25 % margins.
    QVERIFY(window_->openRoutine(QStringLiteral(BATH_TEST_DATA_DIR "/../../docs/examples/whole-body.bathroutine")));
    QCOMPARE(window_->wash().steps.size(), 3);
    QCOMPARE(window_->wash().steps[0].path_params.value(QStringLiteral("rows")), 10.0);
    QCOMPARE(window_->wash().steps[1].path_name, QStringLiteral("columns"));
    QCOMPARE(window_->wash().steps[1].path_params.value(QStringLiteral("margin")), 0.25);
    QString why;
    const auto rows = bath::routinePath(window_->wash().steps[0], &why);
    QVERIFY2(rows, qPrintable(why));
    QVERIFY2(std::abs(rows->length() - bath::makeRaster({10, 0.03}).length()) < 1e-9, "the path is not the file's 10 rows");
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("again.bathroutine"));
    QVERIFY(window_->saveRoutineAs(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonObject saved = json.value(QStringLiteral("steps")).toArray().at(0).toObject().value(QStringLiteral("path")).toObject();
    QCOMPARE(saved.value(QStringLiteral("params")).toObject().value(QStringLiteral("rows")).toDouble(), 10.0);
    // Settings out of the path's range say so.
    bath::RoutineDocument bad = window_->wash().steps[0];
    bad.path_params[QStringLiteral("rows")] = 500.0;
    QVERIFY(!bath::routinePath(bad, &why));
    QVERIFY2(why.contains(QStringLiteral("rows")), qPrintable(why));
    // Choosing another path drops the old one's settings.
    QTest::mouseClick(window_->routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    QVERIFY(window_->routine().path_params.isEmpty());
  }

  void a_two_step_wash_runs_to_the_end_and_stop_works_between_the_steps() {
    auto* panel = window_->routinePanel();
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_stroke-horizontal")), Qt::LeftButton);
    click("stepAdd");
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_stroke-vertical")), Qt::LeftButton);
    QCOMPARE(window_->wash().steps.size(), 2);

    // Start, and Stop while the arm moves between the steps.
    start();
    if (QTest::currentTestFailed()) return;
    QTRY_VERIFY2_WITH_TIMEOUT(snapshotOf(*system_).transfer_phase != bath::TransferPhase::None,
                              qPrintable(window_->stateText()), 60000);
    QTest::keyClick(window_.get(), Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(*system_) == 0.0, 2000);
    for (int i = 0; i < 10; ++i) {
      QTest::qWait(50);
      QCOMPARE(commandedSpeed(*system_), 0.0);
    }
    QCOMPARE(snapshotOf(*system_).state, bath::EngineState::Stopped);

    // Start again: the wash begins over at step 1 and runs both steps to the end.
    start();
    if (QTest::currentTestFailed()) return;
    QTRY_VERIFY2_WITH_TIMEOUT(snapshotOf(*system_).step_index == 0 && snapshotOf(*system_).state == bath::EngineState::Running,
                              qPrintable(window_->stateText()), 20000);
    QTRY_VERIFY2_WITH_TIMEOUT(snapshotOf(*system_).transfer_phase != bath::TransferPhase::None,
                              qPrintable(window_->stateText()), 60000);
    auto* state = window_->findChild<QLabel*>(QStringLiteral("stateLabel"));
    QTRY_VERIFY2_WITH_TIMEOUT(panel->stepList()->item(0)->text().contains(QStringLiteral("done")),
                              qPrintable(panel->stepList()->item(0)->text()), 5000);
    QTRY_VERIFY2_WITH_TIMEOUT(snapshotOf(*system_).state == bath::EngineState::Finished, qPrintable(state->text()), 90000);
    const bath::EngineSnapshot end = snapshotOf(*system_);
    QCOMPARE(end.step_count, std::size_t{2});
    QVERIFY(end.finished_step_tallies);
    QCOMPARE(end.finished_step_tallies->size(), std::size_t{2});
    QTRY_VERIFY_WITH_TIMEOUT(state->text().contains(QStringLiteral("Finished")), 2000);
    QTRY_VERIFY2_WITH_TIMEOUT(panel->stepList()->item(1)->text().contains(QStringLiteral("done")),
                              qPrintable(panel->stepList()->item(1)->text()), 2000);
    QCOMPARE(commandedSpeed(*system_), 0.0);
  }

 private:
  void click(const char* name) {
    auto* b = window_->routinePanel()->findChild<QPushButton*>(QString::fromLatin1(name));
    QVERIFY2(b, name);
    QTest::mouseClick(b, Qt::LeftButton);
  }
  void start() {
    QPushButton* start = window_->startButton();
    QTRY_VERIFY2_WITH_TIMEOUT(start->isEnabled(), qPrintable(window_->startBlocker()), 15000);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(commandedSpeed(*system_) > 1e-4, qPrintable(window_->stateText()), 15000);
  }

  std::unique_ptr<bath::RobotSystem> system_;
  std::unique_ptr<bath::MainWindow> window_;
};

QTEST_MAIN(WashStepsTest)
#include "wash_steps_test.moc"
