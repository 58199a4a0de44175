// bathassist: the carer's and researcher's desktop application.
#include "gui/command_line.h"
#include "widgets/dialogs.h"
#include "engine/engine.h"
#include "widgets/cloud_view.h"
#include "widgets/depth_image_view.h"
#include "widgets/language.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/vtk_gl_widget.h"

#include <QApplication>
#include <QMessageBox>
#include <QPainter>
#include <QPixmap>
#include <QScreen>
#include <QTimer>

#include <sys/resource.h>

#include <chrono>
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

  // Checked before any device is opened: a refused command line moves nothing.
  bath::GuiOptions options;
  QString message;
  switch (bath::parseGuiCommandLine(QCoreApplication::arguments(), &options, &message)) {
    case bath::GuiParse::Help:
    case bath::GuiParse::Version:
      std::fprintf(stdout, "%s\n", qPrintable(message.trimmed()));
      return 0;
    case bath::GuiParse::Refused:
      std::fprintf(stderr, "%s\n", qPrintable(message));
      return 2;
    case bath::GuiParse::Run:
      break;
  }

  // The picture options: a language for this run only, set before the window builds its texts.
  if (!options.language.isEmpty()) bath::applyLanguage(options.language, /*remember=*/false);

  bath::RobotSystem system(options.camera.toStdString(), options.arm.toStdString());
  bath::MainWindow window(system);
  if (!options.show.isEmpty()) window.showDocks(options.show);  // the picture options: only the docks named
  window.show();
  if (!system.devicesProblem().empty()) {
    bath::showMessage(&window, QMessageBox::Warning, QObject::tr("Devices"),
                      QObject::tr("Not every device could be opened: %1").arg(QString::fromStdString(system.devicesProblem())));
  }

  if (!options.routine.isEmpty() && !window.openRoutine(options.routine)) {
    std::fprintf(stderr, "bathassist: --routine %s: the routine could not be opened\n", qPrintable(options.routine));
    return 2;
  }
  if (options.sessions || options.show.contains(QStringLiteral("sessions"))) window.openSessionBrowser();
  if (options.start) {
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

  if (qEnvironmentVariableIsSet("BATH_REPORT_RATES")) {
    // For scripts/bench-gui: once a second, what the views drew, the camera rate shown, the engine's
    // frame-to-pose p99 and this process's CPU time (all threads), on stdout.
    struct Counts {
      std::chrono::steady_clock::time_point t = std::chrono::steady_clock::now();
      std::uint64_t cloud = 0, depth = 0, sequence = 0;
      double cpu_s = 0.0;
    };
    auto cpuSeconds = [] {
      rusage u{};
      getrusage(RUSAGE_SELF, &u);
      return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    auto last = std::make_shared<Counts>();
    last->cpu_s = cpuSeconds();
    auto* report = new QTimer(&window);
    QObject::connect(report, &QTimer::timeout, &window, [&window, &system, last, cpuSeconds] {
      Counts now;
      now.cloud = window.cloudView()->glWidget() ? window.cloudView()->glWidget()->framesDrawn() : 0;
      now.depth = window.depthView()->paintCount();
      now.cpu_s = cpuSeconds();
      // Frames the camera made (its sequence numbers), shown or not: the GUI shows only the newest.
      const bath::DepthFramePtr newest = system.camera() ? system.camera()->latest() : nullptr;
      now.sequence = newest ? newest->sequence : last->sequence;
      const double dt = std::chrono::duration<double>(now.t - last->t).count();
      bath::EngineSnapshot snap;
      const bool have = system.engine().snapshot(&snap);
      std::printf("rates: camera %.1f fps, cloud view %.1f fps, depth view %.1f fps, cpu %.1f %%, engine %s, "
                  "frame-to-pose p99 %.3f ms, camera made %.1f fps\n",
                  window.framesPerSecond(), static_cast<double>(now.cloud - last->cloud) / dt,
                  static_cast<double>(now.depth - last->depth) / dt, 100.0 * (now.cpu_s - last->cpu_s) / dt,
                  have ? bath::engineStateName(snap.state) : "none", have ? snap.timing.frame_to_pose_p99_us / 1000.0 : 0.0,
                  now.sequence >= last->sequence ? static_cast<double>(now.sequence - last->sequence) / dt : 0.0);
      std::fflush(stdout);
      *last = now;
    });
    report->start(1000);
  }

  if (!options.screenshot.isEmpty()) {
    const QString path = options.screenshot;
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
