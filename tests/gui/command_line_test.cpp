// The GUI's command line refuses what it does not understand, in one line and before any device
// is opened (issue 22); its --help lists every option of its table.
#include "gui/command_line.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

namespace {

QString refusalOf(const QStringList& words) {
  bath::GuiOptions options;
  QString message;
  QStringList arguments{QStringLiteral("bathassist")};
  arguments += words;
  const bath::GuiParse result = bath::parseGuiCommandLine(arguments, &options, &message);
  return result == bath::GuiParse::Refused ? message : QStringLiteral("(not refused)");
}

}  // namespace

class CommandLineTest : public QObject {
  Q_OBJECT
 private slots:
  void refusals_name_the_option_data() {
    QTest::addColumn<QStringList>("words");
    QTest::addColumn<QString>("expected");
    QTest::newRow("typo") << QStringList{"--camra", "sim:back"}
                          << "bathassist: unknown option --camra; did you mean --camera?";
    QTest::newRow("unknown") << QStringList{"--colour"} << "bathassist: unknown option --colour; see --help";
    QTest::newRow("stray") << QStringList{"sim:back"}
                           << "bathassist: unexpected argument \"sim:back\" (bathassist takes only options; see --help)";
    QTest::newRow("repeated") << QStringList{"--camera", "sim:back", "--camera", "sim:box-static"}
                              << "bathassist: --camera given 2 times; it may be given once";
    QTest::newRow("repeated flag") << QStringList{"--start", "--start"}
                                   << "bathassist: --start given 2 times; it may be given once";
    QTest::newRow("arm") << QStringList{"--arm", "dsd"} << "bathassist: --arm dsd: not one of sim, dds; did you mean dds?";
    QTest::newRow("empty") << QStringList{"--routine="} << "bathassist: --routine: empty value (expected FILE)";
    QTest::newRow("missing value") << QStringList{"--camera"} << "bathassist: --camera needs a value";
    QTest::newRow("flag value") << QStringList{"--start=yes"} << "bathassist: --start takes no value";
  }
  void refusals_name_the_option() {
    QFETCH(QStringList, words);
    QFETCH(QString, expected);
    QCOMPARE(refusalOf(words), expected);
  }

  void accepted_values_reach_the_options() {
    bath::GuiOptions options;
    QString message;
    QCOMPARE(bath::parseGuiCommandLine({"bathassist", "--camera=sim:box-static", "--arm", "dds", "--start", "--routine",
                                        "r.json"},
                                       &options, &message),
             bath::GuiParse::Run);
    QCOMPARE(options.camera, QStringLiteral("sim:box-static"));
    QCOMPARE(options.arm, QStringLiteral("dds"));
    QVERIFY(options.start);
    QVERIFY(!options.sessions);
    QCOMPARE(options.routine, QStringLiteral("r.json"));
    bath::GuiOptions defaults;
    QCOMPARE(bath::parseGuiCommandLine({"bathassist"}, &defaults, &message), bath::GuiParse::Run);
    QCOMPARE(defaults.camera, QStringLiteral("sim:back"));
    QCOMPARE(defaults.arm, QStringLiteral("sim"));
  }

  void help_lists_every_option_of_the_table() {
    bath::GuiOptions options;
    QString help;
    QCOMPARE(bath::parseGuiCommandLine({"bathassist", "--help"}, &options, &help), bath::GuiParse::Help);
    QVERIFY2(help.startsWith(QStringLiteral("Usage: ")), qPrintable(help));
    for (const QCommandLineOption& o : bath::guiOptionTable())
      QVERIFY2(help.contains(QStringLiteral("--") + o.names().front()), qPrintable(o.names().front()));
  }

  // The program itself: exit 2 and one line, quickly, without recording a session.
  void the_program_refuses_before_opening_anything() {
    const QString db = qEnvironmentVariable("BATH_SESSIONS_DB");
    if (!db.isEmpty()) QFile::remove(db);
    QProcess app;
    // Qt's own start-up warnings (no XDG_RUNTIME_DIR on a build machine) are not the program's line.
    QTemporaryDir runtime;
    QVERIFY(runtime.isValid());
    QFile::setPermissions(runtime.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtime.path());
    app.setProcessEnvironment(env);
    app.start(QStringLiteral(BATH_GUI_PATH), {QStringLiteral("--start"), QStringLiteral("--camra"), QStringLiteral("sim:back")});
    QVERIFY(app.waitForFinished(60000));
    QCOMPARE(app.exitStatus(), QProcess::NormalExit);
    QCOMPARE(app.exitCode(), 2);
    const QString err = QString::fromLocal8Bit(app.readAllStandardError()).trimmed();
    QCOMPARE(err, QStringLiteral("bathassist: unknown option --camra; did you mean --camera?"));
    QVERIFY(app.readAllStandardOutput().isEmpty());
    if (!db.isEmpty()) QVERIFY2(!QFile::exists(db), "a refused start created the sessions database");
  }
};

QTEST_GUILESS_MAIN(CommandLineTest)
#include "command_line_test.moc"
