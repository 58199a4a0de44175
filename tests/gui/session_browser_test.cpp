// A researcher's sessions in the GUI: a Start…Stop in the main window (simulated box and arm) is
// recorded; the session browser lists it with its events, exports its CSV, shows its Table I, and
// replays it into the plots without moving the arm.
#include "devices/arm.h"
#include "devices/session_export.h"
#include "devices/session_reader.h"
#include "devices/session_recorder.h"
#include "engine/engine.h"
#include "widgets/main_window.h"
#include "widgets/plots_panel.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"
#include "widgets/session_browser.h"

#include <QDockWidget>
#include <QFile>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

namespace {

double commandedSpeed(const bath::RobotSystem& system) {
  const bath::ArmCommand c = system.arm()->lastCommand();
  return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm();
}

}  // namespace

class SessionBrowserTest : public QObject {
  Q_OBJECT
 private slots:
  void a_gui_run_is_recorded_listed_exported_reported_and_replayed() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("sessions.db"));
    qputenv("BATH_SESSIONS_DB", db.toUtf8());

    bath::RobotSystem system("sim:box-static", "sim");
    QVERIFY2(system.devicesProblem().empty(), system.devicesProblem().c_str());
    QVERIFY2(system.recorder().recording(), system.sessionsProblem().c_str());
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.plotsDock()->show();

    // Opened before the run: it must follow the database by itself, without Refresh.
    bath::SessionBrowser* watching = window.openSessionBrowser(true);
    const int rows_before = watching->sessionsTable()->rowCount();

    QTest::mouseClick(window.routinePanel()->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QTest::mouseClick(window.routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(window.startButton()->isEnabled(), qPrintable(window.startBlocker()), 15000);
    QTest::mouseClick(window.startButton(), Qt::LeftButton);
    const std::int64_t id = system.recorder().activeSession();
    QVERIFY(id > 0);
    QTRY_VERIFY2_WITH_TIMEOUT(commandedSpeed(system) > 1e-4, qPrintable(window.stateText()), 15000);
    QTRY_COMPARE_WITH_TIMEOUT(watching->sessionsTable()->rowCount(), rows_before + 1,
                              3 * bath::SessionBrowser::kWatch_ms);
    QCOMPARE(watching->sessionsTable()->item(0, 8)->text(), QStringLiteral("recording now"));
    QTest::qWait(1500);
    // The live plots fill while washing.
    QTRY_VERIFY_WITH_TIMEOUT(window.plotsPanel()->referencePointCount() > 10, 3000);
    QTest::mouseClick(window.stopButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(system) == 0.0, 3000);
    // The session ends by itself once the arm is held after the stop.
    QTRY_COMPARE_WITH_TIMEOUT(system.recorder().activeSession(), std::int64_t{0}, 5000);
    std::string error;
    QVERIFY2(system.recorder().flush(&error), error.c_str());
    QTRY_VERIFY_WITH_TIMEOUT(watching->sessionsTable()->item(0, 8)->text().startsWith(QStringLiteral("stopped")),
                             3 * bath::SessionBrowser::kWatch_ms);

    bath::SessionBrowser* browser = window.openSessionBrowser(false);
    QVERIFY(browser->selectSession(id));
    QTableWidget* table = browser->sessionsTable();
    const int row = table->currentRow();
    QCOMPARE(table->item(row, 0)->text(), QString::number(id));
    QCOMPARE(table->item(row, 3)->text(), QStringLiteral("sim:box-static"));
    QCOMPARE(table->item(row, 5)->text(), QStringLiteral("Waves"));  // as the path's button names it
    // The end says what of the path was washed: a stop mid-way never reads as all of it.
    const QString ended = table->item(row, 8)->text();
    QVERIFY2(ended.startsWith(QStringLiteral("stopped — ")) && ended.contains(QStringLiteral("% washed")), qPrintable(ended));
    QVERIFY2(!ended.contains(QStringLiteral("100 % washed")), qPrintable(ended));
    QVERIFY(QLocale().toInt(table->item(row, 6)->text()) > 100);
    QStringList kinds;
    for (int r = 0; r < browser->eventsTable()->rowCount(); ++r) kinds << browser->eventsTable()->item(r, 1)->text();
    QVERIFY2(kinds.size() >= 2, qPrintable(kinds.join(u',')));
    QCOMPARE(kinds.front(), QStringLiteral("start"));
    QCOMPARE(kinds.back(), QStringLiteral("stop"));

    const QString csv_path = dir.filePath(QStringLiteral("session.csv"));
    QVERIFY2(browser->exportCsv(csv_path), qPrintable(browser->message()));
    QFile csv(csv_path);
    QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
    QCOMPARE(csv.readLine().trimmed(), QByteArray(bath::kSessionCsvHeader));
    int lines = 0;
    while (!csv.readLine().isEmpty()) ++lines;
    QCOMPARE(lines, QLocale().toInt(table->item(row, 6)->text()));

    QVERIFY2(browser->showReport(), qPrintable(browser->message()));
    QVERIFY(browser->reportText().contains(QStringLiteral("session %1").arg(id)));
    QVERIFY(browser->reportText().contains(QStringLiteral("roll (deg)")));

    // Replay: the plots show the session, the slider moves its pose, the arm stays still.
    const std::uint64_t stops = system.engine().stopCount();
    QVERIFY2(browser->replay(), qPrintable(browser->message()));
    QVERIFY(window.replaying());
    QVERIFY(window.plotsPanel()->replaying());
    QVERIFY(window.plotsPanel()->referencePointCount() > 10);
    // The engine timing was recorded with the session: its chart is shown in the replay too.
    QVERIFY(window.plotsPanel()->timingShown());
    QVERIFY2(window.plotsPanel()->timingPointCount() > 100, qPrintable(QString::number(window.plotsPanel()->timingPointCount())));
    QSlider* slider = window.plotsPanel()->replaySlider();
    QVERIFY(slider->maximum() > 100);
    for (int v : {slider->maximum() / 2, slider->maximum()}) {
      slider->setValue(v);
      QTest::qWait(50);
      QCOMPARE(commandedSpeed(system), 0.0);
    }
    QCOMPARE(system.engine().stopCount(), stops);
    QVERIFY(system.engine().state() != bath::EngineState::Running);
    window.plotsPanel()->showLive();
    QVERIFY(!window.replaying());
  }

  void a_session_without_ground_truth_says_so() {
    QTemporaryDir dir;
    const std::string db = dir.filePath(QStringLiteral("plain.db")).toStdString();
    std::string error;
    {
      auto store = bath::SessionStore::open(db, &error);
      QVERIFY2(store, error.c_str());
      bath::SessionInfo info;
      info.experiment = "run";
      const std::int64_t id = store->beginSession(info, &error);
      QVERIFY(id > 0);
      bath::SessionSample s;
      s.session_id = id;
      s.state = "running";
      bath::Pose p;
      s.reference = p;
      store->pushSample(s);
      store->pushEvent({id, 0.0, bath::SessionEventKind::Start, "run"});
      QVERIFY(store->flush(&error));
    }
    bath::SessionBrowser browser(QString::fromStdString(db));
    QVERIFY(browser.refresh(0));
    QCOMPARE(browser.sessionsTable()->rowCount(), 1);
    QCOMPARE(browser.sessionsTable()->item(0, 8)->text(), QStringLiteral("did not end (the program stopped)"));
    QVERIFY(!browser.showReport());
    QVERIFY2(browser.message().contains(QStringLiteral("no ground truth")), qPrintable(browser.message()));
    QVERIFY(browser.reportText().contains(QStringLiteral("no Table I")));

    // Its one sample has no engine timing (as in a session of schema 1): the chart gives way to a sentence.
    auto reader = bath::SessionReader::open(db, &error);
    QVERIFY2(reader, error.c_str());
    bath::PlotsPanel plots;
    const auto sessions = reader->sessions(&error);
    QCOMPARE(sessions.size(), std::size_t{1});
    plots.showSession(QStringLiteral("plain"), reader->samples(sessions.front().id, &error));
    QVERIFY(plots.replaying());
    QVERIFY(!plots.timingShown());
    QCOMPARE(plots.timingPointCount(), 0);
  }
};

QTEST_MAIN(SessionBrowserTest)
#include "session_browser_test.moc"
