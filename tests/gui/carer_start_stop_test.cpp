// The moment that matters: the carer presses Start, poses stream to the (simulated) arm, and Space
// stops it — the commanded velocity reaches zero and stays there, and the screen says what happened.
#include "devices/arm.h"
#include "devices/camera.h"
#include "engine/engine.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"

#include <QLabel>
#include <QStatusBar>
#include <QPushButton>
#include <QToolButton>
#include <QtTest>

namespace {

double commandedSpeed(const bath::RobotSystem& system) {
  const bath::ArmCommand c = system.arm()->lastCommand();
  return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
}

// The carer picks the back and the waves and presses Start; returns once the arm is told to move.
void pickTheBackAndTheWavesAndStart(bath::MainWindow& window, const bath::RobotSystem& system) {
  QTest::mouseClick(window.routinePanel()->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
  QTest::mouseClick(window.routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
  QPushButton* start = window.startButton();
  QTRY_VERIFY2_WITH_TIMEOUT(start->isEnabled(), qPrintable(window.startBlocker()), 15000);
  QTest::mouseClick(start, Qt::LeftButton);
  QTRY_VERIFY2_WITH_TIMEOUT(commandedSpeed(system) > 1e-4, qPrintable(window.stateText()), 15000);
}

}  // namespace

class CarerStartStopTest : public QObject {
  Q_OBJECT
 private slots:
  void start_streams_poses_and_space_stops_the_arm() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    bath::RobotSystem system("sim:box-static", "sim");
    QVERIFY2(system.devicesProblem().empty(), system.devicesProblem().c_str());
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));

    // The carer picks the back and the waves and starts; poses stream: the arm is told to move.
    pickTheBackAndTheWavesAndStart(window, system);
    if (QTest::currentTestFailed()) return;
    QPushButton* start = window.startButton();
    const std::uint64_t sent_before = system.arm()->lastCommand().sequence;
    QTest::qWait(300);
    QVERIFY(system.arm()->lastCommand().sequence > sent_before);
    // No second Start while washing. (On a starved machine the engine may hold for a stale camera
    // and then offers Start again, rightly; only a running engine must refuse it.)
    bath::EngineSnapshot snap;
    if (system.engine().snapshot(&snap) && snap.state == bath::EngineState::Running) QVERIFY(!start->isEnabled());
    QVERIFY(window.stopButton()->isEnabled());

    // Space stops it, from wherever the focus is.
    QTest::keyClick(&window, Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(system) == 0.0, 2000);
    for (int i = 0; i < 10; ++i) {  // and it stays at zero
      QTest::qWait(50);
      QCOMPARE(commandedSpeed(system), 0.0);
    }
    auto* state = window.findChild<QLabel*>(QStringLiteral("stateLabel"));
    QTRY_VERIFY_WITH_TIMEOUT(state->text().contains(QStringLiteral("Stopped by you")), 2000);
    // The screen says what to do next, and Start is offered again.
    QVERIFY(state->text().contains(QStringLiteral("Start")));
    QTRY_VERIFY_WITH_TIMEOUT(start->isEnabled(), 3000);
  }
  // A hold that ends by itself (the camera picture stops coming) does not offer Start: pressing it
  // would do nothing a carer could see. The screen says the arm goes on by itself, and it does.
  void a_hold_that_resumes_by_itself_does_not_offer_start() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    bath::RobotSystem system("sim:box-static", "sim");
    QVERIFY2(system.devicesProblem().empty(), system.devicesProblem().c_str());
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    pickTheBackAndTheWavesAndStart(window, system);
    if (QTest::currentTestFailed()) return;
    QPushButton* start = window.startButton();

    system.camera()->setPaused(true);
    bath::EngineSnapshot snap;
    QTRY_VERIFY_WITH_TIMEOUT(system.engine().snapshot(&snap) && snap.state == bath::EngineState::Faulted &&
                                 snap.halt_reason == bath::HaltReason::StaleCamera,
                             5000);
    QTRY_VERIFY_WITH_TIMEOUT(window.startBlocker().contains(QStringLiteral("goes on by itself")), 2000);
    QVERIFY(!start->isEnabled());
    QVERIFY(window.stopButton()->isEnabled());

    system.camera()->setPaused(false);
    QTRY_VERIFY_WITH_TIMEOUT(system.engine().snapshot(&snap) && snap.state == bath::EngineState::Running, 10000);
    QTest::mouseClick(window.stopButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(system) == 0.0, 2000);
  }
};

QTEST_MAIN(CarerStartStopTest)
#include "carer_start_stop_test.moc"
