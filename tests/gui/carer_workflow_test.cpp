// The carer's workflow, driven with synthesized mouse and keyboard events on the offscreen platform.
#include "engine/engine.h"
#include "widgets/robot_system.h"
#include "widgets/main_window.h"
#include "widgets/path_canvas.h"
#include "widgets/routine_panel.h"

#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

class CarerWorkflowTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    system_ = std::make_unique<bath::RobotSystem>("sim:box-static", "sim");
    window_ = std::make_unique<bath::MainWindow>(*system_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() {
    window_.reset();
    system_.reset();
  }

  void choosing_region_path_area_and_speed_edits_the_routine_and_undoes() {
    auto* panel = window_->routinePanel();
    auto* arm = panel->findChild<QPushButton*>(QStringLiteral("region_left-upper-arm"));
    QVERIFY(arm);
    QTest::mouseClick(arm, Qt::LeftButton);
    QCOMPARE(window_->routine().region_preset, QStringLiteral("left-upper-arm"));
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QCOMPARE(window_->routine().region_preset, QStringLiteral("back"));

    auto* spiral = panel->findChild<QToolButton*>(QStringLiteral("path_spiral"));
    QVERIFY(spiral);
    QTest::mouseClick(spiral, Qt::LeftButton);
    QCOMPARE(window_->routine().path_name, QStringLiteral("spiral"));
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    QCOMPARE(window_->routine().path_name, QStringLiteral("sinusoid"));

    // An injury disk in the middle of the canvas: press at the centre, drag out to its radius.
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("addAreaButton")), Qt::LeftButton);
    bath::PathCanvas* canvas = panel->canvas();
    const QPoint centre = canvas->toPixel(QPointF(0.5, 0.5)).toPoint();
    const QPoint edge = canvas->toPixel(QPointF(0.6, 0.5)).toPoint();
    QTest::mousePress(canvas, Qt::LeftButton, {}, centre);
    QMouseEvent move(QEvent::MouseMove, QPointF(edge), canvas->mapToGlobal(QPointF(edge)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &move);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, edge);
    QCOMPARE(window_->routine().sensitive_areas.size(), 1);
    const bath::SensitiveArea area = window_->routine().sensitive_areas.front();
    QVERIFY(std::abs(area.centre.x() - 0.5) < 0.02 && std::abs(area.centre.y() - 0.5) < 0.02);
    QVERIFY(std::abs(area.radius_x - 0.1) < 0.02);

    auto* speed = panel->findChild<QSlider*>(QStringLiteral("speedSlider"));
    speed->setValue(16);  // 8 cm/s
    QCOMPARE(window_->routine().speed_cm_s, 8.0);
    panel->findChild<QSpinBox*>(QStringLiteral("repetitions"))->setValue(3);
    QCOMPARE(window_->routine().repetitions, 3);

    QUndoStack* undo = window_->undoStack();
    QVERIFY(!undo->isClean());
    undo->undo();  // repetitions
    undo->undo();  // speed
    QCOMPARE(window_->routine().speed_cm_s, 5.0);
    QCOMPARE(window_->routine().repetitions, 1);
    QCOMPARE(speed->value(), 10);
    undo->redo();
    QCOMPARE(window_->routine().speed_cm_s, 8.0);
  }

  void a_drawn_path_is_learned_and_becomes_my_own_path() {
    auto* panel = window_->routinePanel();
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("drawButton")), Qt::LeftButton);
    bath::PathCanvas* canvas = panel->canvas();
    QCOMPARE(canvas->mode(), bath::PathCanvas::Mode::Draw);
    QTest::mousePress(canvas, Qt::LeftButton, {}, canvas->toPixel(QPointF(0.1, 0.2)).toPoint());
    for (int i = 1; i <= 40; ++i) {
      const double s = i / 40.0;
      const QPointF c(0.1 + 0.8 * s, 0.2 + 0.6 * s * s);
      const QPointF px = canvas->toPixel(c);
      QMouseEvent move(QEvent::MouseMove, px, canvas->mapToGlobal(px), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(canvas, &move);
      QTest::qWait(5);
    }
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, canvas->toPixel(QPointF(0.9, 0.8)).toPoint());
    const bath::RoutineDocument& r = window_->routine();
    QCOMPARE(r.path_name, QStringLiteral("custom"));
    QVERIFY(r.drawn_points.size() >= 30);
    QCOMPARE(r.drawn_points.size(), r.drawn_times_s.size());
    // The canvas shows the learned, smoothed path: it starts and ends where the drawing did.
    const QVector<QPointF>& shown = canvas->path();
    QVERIFY(shown.size() > 10);
    QVERIFY(QLineF(shown.front(), QPointF(0.1, 0.2)).length() < 0.03);
    QVERIFY(QLineF(shown.back(), QPointF(0.9, 0.8)).length() < 0.03);
    QVERIFY(panel->findChild<QToolButton*>(QStringLiteral("path_custom"))->isChecked());
  }

  void a_routine_saved_and_reopened_is_the_same() {
    auto* panel = window_->routinePanel();
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_raster")), Qt::LeftButton);
    panel->findChild<QSlider*>(QStringLiteral("speedSlider"))->setValue(7);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("back.bathroutine"));
    QVERIFY(window_->saveRoutineAs(path));
    QVERIFY(window_->undoStack()->isClean());
    const bath::RoutineDocument saved = window_->routine();
    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_spiral")), Qt::LeftButton);
    QVERIFY(window_->openRoutine(path));
    QVERIFY(window_->routine() == saved);
    QCOMPARE(window_->routine().speed_cm_s, 3.5);
    // A file that is not a routine is refused with a message, and the open routine stays.
    const QString junk = dir.filePath(QStringLiteral("junk.bathroutine"));
    QFile f(junk);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"schema_version\": 99}");
    f.close();
    QVERIFY(!window_->openRoutine(junk));
    QVERIFY(window_->routine() == saved);
  }

 private:
  std::unique_ptr<bath::RobotSystem> system_;
  std::unique_ptr<bath::MainWindow> window_;
};

QTEST_MAIN(CarerWorkflowTest)
#include "carer_workflow_test.moc"
