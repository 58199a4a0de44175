// A carer's whole routine on the simulated back, with real OpenGL under Xvfb; each step is saved as a
// picture (BATH_TEST_ARTIFACTS) — these are the screenshots of docs/carer-guide.md.
#include "devices/arm.h"
#include "engine/engine.h"
#include "widgets/cloud_view.h"
#include "widgets/main_window.h"
#include "widgets/path_canvas.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"

#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QToolButton>
#include <QtTest>

namespace {

void save(QWidget& window, const QString& name) {
  const QString dir = qEnvironmentVariable("BATH_TEST_ARTIFACTS", QDir::tempPath());
  QDir().mkpath(dir);
  QVERIFY(window.grab().save(dir + QLatin1Char('/') + name));
}

void drag(QWidget* w, const QPointF& from, const QPointF& to, int steps = 12) {
  QTest::mousePress(w, Qt::LeftButton, {}, from.toPoint());
  for (int i = 1; i <= steps; ++i) {
    const QPointF p = from + (to - from) * (static_cast<double>(i) / steps);
    QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &move);
    QTest::qWait(10);
  }
  QTest::mouseRelease(w, Qt::LeftButton, {}, to.toPoint());
}

double commandedSpeed(const bath::RobotSystem& system) {
  const bath::ArmCommand c = system.arm()->lastCommand();
  return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
}

}  // namespace

class CarerTourTest : public QObject {
  Q_OBJECT
 private slots:
  void a_carer_sets_up_and_runs_a_back_wash() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    bath::RobotSystem system("sim:back", "sim");
    bath::MainWindow window(system);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY2(window.cloudView()->showsCloud(), qPrintable(window.cloudView()->messageText()));
    auto* panel = window.routinePanel();
    auto* region = panel->findChild<QLabel*>(QStringLiteral("regionSummary"));

    // 1: the back is found by itself.
    QTRY_VERIFY_WITH_TIMEOUT(region->text().startsWith(QStringLiteral("Found the back")), 15000);
    QTRY_VERIFY_WITH_TIMEOUT(window.cloudView()->previewPointsShown() > 10, 5000);
    QTest::qWait(500);
    save(window, QStringLiteral("guide-1-region.png"));

    // 2: a drawn path, then the waves with a sensitive area and a slower speed.
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("drawButton")), Qt::LeftButton);
    bath::PathCanvas* canvas = panel->canvas();
    QTest::mousePress(canvas, Qt::LeftButton, {}, canvas->toPixel(QPointF(0.2, 0.15)).toPoint());
    for (int i = 1; i <= 60; ++i) {
      const double s = i / 60.0;
      const QPointF px = canvas->toPixel(QPointF(0.5 + 0.3 * std::sin(6.0 * s), 0.15 + 0.7 * s));
      QMouseEvent move(QEvent::MouseMove, px, canvas->mapToGlobal(px), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(canvas, &move);
      QTest::qWait(8);
    }
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, canvas->toPixel(QPointF(0.5, 0.85)).toPoint());
    QCOMPARE(window.routine().path_name, QStringLiteral("custom"));
    QTest::qWait(400);
    save(window, QStringLiteral("guide-2-draw.png"));

    QTest::mouseClick(panel->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("addAreaButton")), Qt::LeftButton);
    drag(canvas, canvas->toPixel(QPointF(0.62, 0.45)), canvas->toPixel(QPointF(0.72, 0.45)));
    QCOMPARE(window.routine().sensitive_areas.size(), 1);
    panel->findChild<QSlider*>(QStringLiteral("speedSlider"))->setValue(8);  // 4 cm/s
    QTest::qWait(400);
    save(window, QStringLiteral("guide-3-path.png"));

    // 3: Start, and the arm washes.
    QTRY_VERIFY2_WITH_TIMEOUT(window.startButton()->isEnabled(), qPrintable(window.startBlocker()), 10000);
    QTest::mouseClick(window.startButton(), Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(commandedSpeed(system) > 1e-4, qPrintable(window.stateText()), 15000);
    QTRY_VERIFY2_WITH_TIMEOUT(window.stateText().startsWith(QStringLiteral("Washing")), qPrintable(window.stateText()),
                              20000);
    QTest::qWait(2500);
    save(window, QStringLiteral("guide-4-washing.png"));

    // 4: Stop.
    QTest::mouseClick(window.stopButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(system) == 0.0, 2000);
    QTRY_VERIFY_WITH_TIMEOUT(window.stateText().startsWith(QStringLiteral("Stopped by you")), 3000);
    QTest::qWait(300);
    save(window, QStringLiteral("guide-5-stopped.png"));
  }
};

QTEST_MAIN(CarerTourTest)
#include "carer_tour_test.moc"
