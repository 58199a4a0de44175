// The end of a recording is a state of its own: the screen says the recording has ended (not that
// the camera will come back), Start is not offered, and the carer can play it again or loop it.
#include "devices/camera.h"
#include "engine/engine.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"

#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QtTest>

class RecordingEndTest : public QObject {
  Q_OBJECT

  static QAction* action(bath::MainWindow& window, const char* name) {
    return window.menuBar()->findChild<QAction*>(QString::fromLatin1(name));
  }

 private slots:
  void an_ended_recording_says_so_and_can_be_played_again_or_looped() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("recording-end"));
    // Three frames at their recorded gaps: it ends within a second.
    const std::string spec = std::string("seq:") + BATH_SHARED_DATA_DIR + "/pcl_grabber_boxes";
    bath::RobotSystem system(spec, "sim");
    QVERIFY2(system.devicesProblem().empty(), system.devicesProblem().c_str());
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* label = window.findChild<QLabel*>(QStringLiteral("stateLabel"));
    QTRY_VERIFY_WITH_TIMEOUT(system.camera()->status().state == bath::SourceState::Ended, 10000);
    QTRY_COMPARE_WITH_TIMEOUT(label->text(), QStringLiteral("The recording has ended. Nothing is moving."), 3000);
    QVERIFY(!label->text().contains(QStringLiteral("continues")));
    QVERIFY(!window.startButton()->isEnabled());
    QVERIFY2(window.startBlocker().contains(QStringLiteral("recording has ended")), qPrintable(window.startBlocker()));
    auto* hint = window.findChild<QLabel*>(QStringLiteral("startHint"));
    QVERIFY2(hint->text().contains(QStringLiteral("href=\"replay\"")), qPrintable(hint->text()));

    // Play it again: frames come again from the first one.
    QAction* again = action(window, "playAgainAction");
    QVERIFY(again);
    again->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(system.camera()->status().state != bath::SourceState::Ended, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(system.camera()->status().state == bath::SourceState::Ended, 10000);

    // Loop it: it starts over by itself and never reads "ended".
    QAction* loop = action(window, "loopRecordingAction");
    QVERIFY(loop);
    loop->trigger();
    QVERIFY(system.loopRecordings());
    QTRY_VERIFY_WITH_TIMEOUT(system.camera()->status().state == bath::SourceState::Running, 3000);
    for (int i = 0; i < 20; ++i) {
      QTest::qWait(100);
      QVERIFY(system.camera()->status().state != bath::SourceState::Ended);
    }
    QVERIFY(label->text() != QStringLiteral("The recording has ended. Nothing is moving."));
  }
};

QTEST_MAIN(RecordingEndTest)
#include "recording_end_test.moc"
