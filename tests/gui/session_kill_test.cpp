// kill -9 of the real `bathassist` program while it washes (started with --routine FILE --start on
// the simulated box and arm, offscreen): the database keeps the session with its start event and its
// samples up to less than a second before the kill, passes PRAGMA integrity_check, and the session
// browser opened afterwards lists the session as not ended.
#include "devices/session_reader.h"
#include "widgets/session_browser.h"

#include <QDateTime>
#include <QFile>
#include <QProcess>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimeZone>
#include <QtTest>

#include <signal.h>

class SessionKillTest : public QObject {
  Q_OBJECT
 private slots:
  void killing_the_app_mid_session_keeps_a_sound_session() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("sessions.db"));
    const QString routine = dir.filePath(QStringLiteral("back.bathroutine"));
    {
      QFile f(routine);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(R"({"path": "sinusoid", "region": "back", "speed_m_s": 0.05, "repetitions": 3})");
    }
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("BATH_TEST_NO_DIALOGS"), QStringLiteral("1"));
    env.insert(QStringLiteral("BATH_SESSIONS_DB"), db);
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(QStringLiteral(BATH_GUI_PATH), {QStringLiteral("--camera"), QStringLiteral("sim:box-static"),
                                              QStringLiteral("--arm"), QStringLiteral("sim"),
                                              QStringLiteral("--routine"), routine, QStringLiteral("--start")});
    QVERIFY2(app.waitForStarted(10000), qPrintable(app.errorString()));

    // Wait until the session has recorded two seconds of washing, then one more second.
    std::string error;
    std::int64_t id = 0;
    QDeadlineTimer deadline(90000);
    while (!deadline.hasExpired()) {
      QTest::qWait(200);
      QVERIFY2(app.state() == QProcess::Running, "the app ended before it was killed");
      auto reader = bath::SessionReader::open(db.toStdString(), &error);
      if (!reader) continue;
      const auto sessions = reader->sessions(&error);
      if (sessions.empty()) continue;
      const auto samples = reader->samples(sessions.back().id, &error);
      if (!samples.empty() && samples.back().t_s >= 2.0) {
        id = sessions.back().id;
        break;
      }
    }
    QVERIFY2(id > 0, "no session with two seconds of samples appeared");
    QTest::qWait(1000);
    const qint64 killed_ms = QDateTime::currentMSecsSinceEpoch();
    QCOMPARE(::kill(static_cast<pid_t>(app.processId()), SIGKILL), 0);
    QVERIFY(app.waitForFinished(10000));
    QCOMPARE(app.exitStatus(), QProcess::CrashExit);

    auto reader = bath::SessionReader::open(db.toStdString(), &error);
    QVERIFY2(reader, error.c_str());
    QCOMPARE(reader->integrityCheck(), std::string("ok"));
    const auto info = reader->session(id, &error);
    QVERIFY2(info, error.c_str());
    QVERIFY(info->ended_utc.empty());  // it never ended
    QCOMPARE(info->experiment, std::string("gui"));
    const auto events = reader->events(id, &error);
    QVERIFY(!events.empty());
    QCOMPARE(events.front().kind, bath::SessionEventKind::Start);
    const auto samples = reader->samples(id, &error);
    QVERIFY(!samples.empty());
    QDateTime started = QDateTime::fromString(QString::fromStdString(info->started_utc), Qt::ISODateWithMs);
    started.setTimeZone(QTimeZone::utc());
    QVERIFY(started.isValid());
    const double last_s = static_cast<double>(started.toMSecsSinceEpoch()) / 1000.0 + samples.back().t_s;
    const double kill_s = static_cast<double>(killed_ms) / 1000.0;
    QVERIFY2(last_s > kill_s - 1.0, qPrintable(QStringLiteral("last sample %1 s before the kill").arg(kill_s - last_s)));
    for (std::size_t i = 1; i < samples.size(); ++i) QCOMPARE(samples[i].seq, samples[i - 1].seq + 1);

    // Opened again, the browser lists the session as not ended.
    bath::SessionBrowser browser(db);
    QVERIFY(browser.refresh(0));
    QVERIFY(browser.selectSession(id));
    const int row = browser.sessionsTable()->currentRow();
    QCOMPARE(browser.sessionsTable()->item(row, 8)->text(), QStringLiteral("did not end (the program stopped)"));
  }
};

QTEST_MAIN(SessionKillTest)
#include "session_kill_test.moc"
