// bathassist: the carer's and researcher's desktop application.
#include "widgets/dialogs.h"
#include "widgets/language.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QScreen>
#include <QTimer>

#include <cstdio>
#include <memory>

int main(int argc, char** argv) {
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("bathassist"));
  QApplication::setApplicationDisplayName(QStringLiteral("Bath assistant"));
  QApplication::setApplicationVersion(QStringLiteral(BATH_VERSION));
  QApplication::setOrganizationName(QStringLiteral("bathassist"));

  bath::applyLanguage(bath::savedLanguage(), /*remember=*/false);

  QCommandLineParser parser;
  parser.setApplicationDescription(QObject::tr("Plans washing paths on live depth data for an assistive bath robot."));
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption camera_option(QStringLiteral("camera"), QObject::tr("Camera to open (default: sim:back)."),
                                   QStringLiteral("SPEC"), QStringLiteral("sim:back"));
  QCommandLineOption arm_option(QStringLiteral("arm"), QObject::tr("Arm to drive: sim or dds (default: sim)."),
                                QStringLiteral("SPEC"), QStringLiteral("sim"));
  QCommandLineOption screenshot_option(QStringLiteral("screenshot"),
                                       QObject::tr("Save a picture of the window to FILE after a few seconds, then quit."),
                                       QStringLiteral("FILE"));
  QCommandLineOption routine_option(QStringLiteral("routine"), QObject::tr("Open the routine FILE at start."),
                                    QStringLiteral("FILE"));
  QCommandLineOption start_option(
      QStringLiteral("start"),
      QObject::tr("Start the routine as soon as the camera, the arm and the body area are ready (as pressing Start)."));
  QCommandLineOption sessions_option(QStringLiteral("sessions"),
                                     QObject::tr("Open the browser of recorded sessions (File ▸ Sessions…) at start."));
  parser.addOption(sessions_option);
  parser.addOption(routine_option);
  parser.addOption(start_option);
  parser.addOption(camera_option);
  parser.addOption(arm_option);
  parser.addOption(screenshot_option);
  parser.process(app);

  bath::RobotSystem system(parser.value(camera_option).toStdString(), parser.value(arm_option).toStdString());
  bath::MainWindow window(system);
  window.show();
  if (!system.devicesProblem().empty()) {
    bath::showMessage(&window, QMessageBox::Warning, QObject::tr("Devices"),
                      QObject::tr("Not every device could be opened: %1").arg(QString::fromStdString(system.devicesProblem())));
  }

  if (parser.isSet(routine_option) && !window.openRoutine(parser.value(routine_option))) {
    std::fprintf(stderr, "bathassist: --routine %s: the routine could not be opened\n",
                 qPrintable(parser.value(routine_option)));
    return 2;
  }
  if (parser.isSet(sessions_option)) window.openSessionBrowser();
  if (parser.isSet(start_option)) {
    // Press Start once it is offered (devices connected, body area found); give up after a minute.
    auto* poll = new QTimer(&window);
    auto waited_ms = std::make_shared<int>(0);
    QObject::connect(poll, &QTimer::timeout, &window, [&window, poll, waited_ms] {
      *waited_ms += 200;
      if (window.startBlocker().isEmpty()) {
        poll->stop();
        window.startRoutine();
        std::fprintf(stdout, "started the routine\n");
        std::fflush(stdout);
      } else if (*waited_ms >= 60000) {
        poll->stop();
        std::fprintf(stderr, "bathassist: --start: not started within 60 s: %s\n", qPrintable(window.startBlocker()));
      }
    });
    poll->start(200);
  }

  if (parser.isSet(screenshot_option)) {
    const QString path = parser.value(screenshot_option);
    QTimer::singleShot(3000, &window, [&window, path] {
      const bool ok = window.grab().save(path);
      std::fprintf(ok ? stdout : stderr, ok ? "saved %s\n" : "could not save %s\n", qPrintable(path));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
