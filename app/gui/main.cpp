// bathassist: the carer's and researcher's desktop application.
#include "devices/camera.h"
#include "engine/engine.h"
#include "widgets/language.h"
#include "widgets/main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QScreen>
#include <QTimer>

#include <cstdio>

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
  QCommandLineOption camera_option(QStringLiteral("camera"), QObject::tr("Camera to open (default: sim:box-static)."),
                                   QStringLiteral("SPEC"), QStringLiteral("sim:box-static"));
  QCommandLineOption screenshot_option(QStringLiteral("screenshot"),
                                       QObject::tr("Save a picture of the window to FILE after a few seconds, then quit."),
                                       QStringLiteral("FILE"));
  parser.addOption(camera_option);
  parser.addOption(screenshot_option);
  parser.process(app);

  std::string error;
  std::unique_ptr<bath::Camera> camera = bath::makeCamera(parser.value(camera_option).toStdString(), &error);
  bath::Engine engine;
  bath::MainWindow window(engine, std::move(camera));
  window.show();
  if (!error.empty()) {
    QMessageBox::warning(&window, QObject::tr("Camera"),
                         QObject::tr("The camera could not be opened: %1").arg(QString::fromStdString(error)));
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
