// The GUI publishes the plan for RViz2: with Devices > Publish the plan to ROS 2 on, a routine
// started on the simulated devices sends its path and the region outline over DDS, and an
// independent ROS 2 peer process (tests/tools/dds_camera_peer.c, its own IDL) receives them. The
// setting is remembered; turned off, nothing is published.
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"

#include <QAction>
#include <QElapsedTimer>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>
#include <QtTest>

#include <unistd.h>

class Ros2PlanTest : public QObject {
  Q_OBJECT
 private slots:
  void the_gui_publishes_the_path_and_the_region_to_a_ros2_peer() {
#if BATH_HAVE_DDS && defined(BATH_DDS_CAMERA_PEER_PATH)
    // Settings of its own: other GUI tests running meanwhile must not see the plan setting on.
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests-ros2"));
    QSettings().setValue(QLatin1String(bath::kPublishPlanSetting), false);
    // A domain of this test's own (the fault tests use 10..199).
    const QByteArray domain = QByteArray::number(200 + static_cast<int>(getpid() % 30));
    qputenv("ROS_DOMAIN_ID", domain);
    QProcess peer;
    peer.setProcessChannelMode(QProcess::MergedChannels);
    peer.start(QStringLiteral(BATH_DDS_CAMERA_PEER_PATH),
               {QStringLiteral("--domain"), QString::fromLatin1(domain), QStringLiteral("--topic"),
                QStringLiteral("/unused/image"), QStringLiteral("--listen-path"), QStringLiteral("--listen-marker"),
                QStringLiteral("--count"), QStringLiteral("1"), QStringLiteral("--linger"), QStringLiteral("120")});
    QVERIFY(peer.waitForStarted(5000));
    QByteArray heard;
    auto output = [&] {
      heard += peer.readAll();
      return heard;
    };

    bath::RobotSystem system("sim:box-static", "sim");
    QVERIFY2(system.devicesProblem().empty(), system.devicesProblem().c_str());
    QVERIFY(!system.publishingPlan());  // a simulated camera and arm: off unless asked for
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* publish = window.findChild<QAction*>(QStringLiteral("publishPlanAction"));
    QVERIFY(publish);
    QVERIFY(publish->isEnabled());
    QVERIFY(!publish->isChecked());
    // Opening the publisher (a DDS participant, no waiting on peers) is the only DDS work on the GUI
    // thread; it must stay well inside the screen watchdog's 1 s, after which the arm would halt.
    QElapsedTimer opening;
    opening.start();
    publish->trigger();
    const qint64 opening_ms = opening.elapsed();
    qInfo("opening the plan publisher on the GUI thread took %lld ms", static_cast<long long>(opening_ms));
    QVERIFY2(opening_ms < 500, qPrintable(QString::number(opening_ms)));
    QVERIFY(publish->isChecked());
    QVERIFY2(system.publishingPlan(), system.planProblem().c_str());
    QCOMPARE(QSettings().value(QLatin1String(bath::kPublishPlanSetting)).toBool(), true);

    // The carer picks the back and the waves and starts: the path goes out while it runs.
    QTest::mouseClick(window.routinePanel()->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QTest::mouseClick(window.routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    // The region outline needs no Start: it follows the routine's region on the camera's frames.
    QTRY_VERIFY2_WITH_TIMEOUT(output().contains("marker type=4 action=0"), output().constData(), 30000);
    QVERIFY2(output().contains("frame=base_link ns=bathassist_region closed=1"), output().constData());
    QPushButton* start = window.startButton();
    QTRY_VERIFY2_WITH_TIMEOUT(start->isEnabled(), qPrintable(window.startBlocker()), 15000);
    QTest::mouseClick(start, Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(output().contains("path poses="), output().constData(), 30000);
    QVERIFY2(output().contains("frame=base_link"), output().constData());
    QTest::keyClick(&window, Qt::Key_Space);

    // Off again: the publisher is closed and the choice remembered.
    publish->trigger();
    QVERIFY(!publish->isChecked());
    QVERIFY(!system.publishingPlan());
    QCOMPARE(QSettings().value(QLatin1String(bath::kPublishPlanSetting)).toBool(), false);
    peer.kill();
    peer.waitForFinished(5000);
#else
    QSKIP("this build has no DDS");
#endif
  }
};

QTEST_MAIN(Ros2PlanTest)
#include "ros2_plan_test.moc"
