// bathassist: the carer's and researcher's desktop application.
#include "widgets/language.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QScreen>
#include <QTimer>

#include <algorithm>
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

  // --- Picture options (--show, --language): a picture of any state of the window, taken headless. ---
  QCommandLineOption show_option(QStringLiteral("show"),
                                 QObject::tr("Open these docks and windows at start: plots, layers, sessions "
                                             "(comma-separated)."),
                                 QStringLiteral("LIST"));
  QCommandLineOption language_option(QStringLiteral("language"),
                                     QObject::tr("Use this language for this run only: en, el, de or it."),
                                     QStringLiteral("CODE"));
  parser.addOption(show_option);
  parser.addOption(language_option);
  // --- end of the picture options ---

  parser.process(app);

  // --- Picture options, applied before the window is built (its texts are set when built). ---
  QStringList show;
  if (parser.isSet(show_option)) {
    show = parser.value(show_option).split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (QString& name : show) {
      name = name.trimmed();
      if (name != QLatin1String("plots") && name != QLatin1String("layers") && name != QLatin1String("sessions")) {
        std::fprintf(stderr, "bathassist: --show %s: \"%s\" is not one of plots, layers, sessions\n",
                     qPrintable(parser.value(show_option)), qPrintable(name));
        return 2;
      }
    }
  }
  if (parser.isSet(language_option)) {
    const QString code = parser.value(language_option);
    bool known = false;
    for (const bath::LanguageChoice& choice : bath::availableLanguages()) known = known || (!code.isEmpty() && choice.code == code);
    if (!known) {
      std::fprintf(stderr, "bathassist: --language %s: not one of en, el, de, it\n", qPrintable(code));
      return 2;
    }
    bath::applyLanguage(code, /*remember=*/false);
  }
  // --- end of the picture options ---

  bath::RobotSystem system(parser.value(camera_option).toStdString(), parser.value(arm_option).toStdString());
  bath::MainWindow window(system);
  if (parser.isSet(show_option)) window.showDocks(show);  // the picture options: only the docks named
  window.show();
  if (!system.devicesProblem().empty()) {
    QMessageBox::warning(&window, QObject::tr("Devices"),
                         QObject::tr("Not every device could be opened: %1")
                             .arg(QString::fromStdString(system.devicesProblem())));
  }

  if (parser.isSet(routine_option) && !window.openRoutine(parser.value(routine_option))) {
    std::fprintf(stderr, "bathassist: --routine %s: the routine could not be opened\n",
                 qPrintable(parser.value(routine_option)));
    return 2;
  }
  if (parser.isSet(sessions_option) || show.contains(QStringLiteral("sessions"))) window.openSessionBrowser();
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
      // The window, and the session browser over it where it is open (a window of its own).
      QPixmap picture = window.grab();
      QWidget* browser = window.findChild<QWidget*>(QStringLiteral("sessionBrowser"));
      if (browser && browser->isVisible()) {
        const QPixmap over = browser->grab();
        QPoint at = browser->geometry().topLeft() - window.geometry().topLeft();
        at.setX(std::clamp(at.x(), 0, std::max(0, picture.width() - over.width())));
        at.setY(std::clamp(at.y(), 0, std::max(0, picture.height() - over.height())));
        QPainter painter(&picture);
        painter.drawPixmap(at, over);
      }
      const bool ok = picture.save(path);
      std::fprintf(ok ? stdout : stderr, ok ? "saved %s\n" : "could not save %s\n", qPrintable(path));
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
