// Stop is sacred: while the arm washes, every dialog of the app is opened in turn and Stop is
// given each way a carer would — a click on STOP, Space, Esc — with the dialog in front and its
// own widget holding the focus. Each time the very next command to the arm is a halt and the
// commanded velocity reaches zero within the controlled-halt time, and the screen says "Stopped by
// you". Clicks and keys go in through the window system (QWindow), as a real mouse and keyboard's
// do, so a modal window would block them here exactly as it would for the carer.
#include "devices/arm.h"
#include "engine/engine.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"
#include "widgets/session_browser.h"
#include "widgets/stop_guard.h"
#include "widgets/view_layers_panel.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include <chrono>
#include <functional>

namespace {

double commandedSpeed(const bath::ArmCommand& c) { return c.linear_velocity_m_s.norm() + c.angular_velocity_rad_s.norm(); }

enum class Way { Click, Space, Escape };
const char* wayName(Way w) { return w == Way::Click ? "click on STOP" : w == Way::Space ? "Space" : "Esc"; }

}  // namespace

class StopFromAnyDialogTest : public QObject {
  Q_OBJECT

  std::unique_ptr<bath::RobotSystem> system_;
  std::unique_ptr<bath::MainWindow> window_;
  QTemporaryDir dir_;

  QAction* action(const char* name) { return window_->menuBar()->findChild<QAction*>(QString::fromLatin1(name)); }

  // Starts (or restarts) washing and waits until the arm is told to move.
  bool startWashing() {
    QPushButton* start = window_->startButton();
    if (!QTest::qWaitFor([&] { return start->isEnabled(); }, 20000)) {
      qWarning("Start not offered: %s", qPrintable(window_->startBlocker()));
      return false;
    }
    QTest::mouseClick(start, Qt::LeftButton);
    return QTest::qWaitFor(
        [&] {
          return system_->engine().state() == bath::EngineState::Running &&
                 commandedSpeed(system_->arm()->lastCommand()) > 1e-4;
        },
        20000);
  }

  // Gives Stop one way, with `dialog` (may be null) in front; checks the arm halts at once.
  void stopAndCheck(Way way, QWidget* dialog, const QString& what) {
    const QString where = what + QStringLiteral(", ") + QString::fromLatin1(wayName(way));
    QVERIFY2(QApplication::activeModalWidget() == nullptr,
             qPrintable(where + QStringLiteral(": a modal window blocks the main window")));
    // Moving, or held by a fault it would resume from by itself (a starved test machine's camera).
    QVERIFY2(window_->armCanMove(), qPrintable(where + QStringLiteral(": the arm could not move before the stop")));
    const std::uint64_t stops = system_->engine().stopCount();
    const auto pressed_at = std::chrono::steady_clock::now();
    if (way == Way::Click) {
      QPushButton* stop = window_->stopButton();
      QTest::mouseClick(window_->windowHandle(), Qt::LeftButton, Qt::NoModifier,
                        stop->mapTo(window_.get(), stop->rect().center()));
    } else {
      // The key goes to the window in front (the dialog, its own widget focused) or the main window.
      QWindow* target = dialog && dialog->windowHandle() ? dialog->windowHandle() : window_->windowHandle();
      QTest::keyClick(target, way == Way::Space ? Qt::Key_Space : Qt::Key_Escape);
    }
    // The press itself latched the stop (an atomic the engine's next cycle reads).
    QVERIFY2(system_->engine().stopCount() > stops, qPrintable(where + QStringLiteral(": the press did not stop the arm")));
    // Commands counted from the newest one once the press has latched (a loaded machine can hold this
    // thread for many cycles before the press): one cycle may be under way as the stop latches; every
    // later one must halt.
    const bath::ArmCommand at_press = system_->arm()->lastCommand();
    // Every command after the one cycle that may already have been under way is a halt, and the
    // commanded speed only falls, to exactly zero within the controlled-halt time (0.25 s).
    double last_speed = 1e9;
    bool rest = false;
    while (!rest && std::chrono::steady_clock::now() - pressed_at < std::chrono::seconds(2)) {
      const bath::ArmCommand c = system_->arm()->lastCommand();
      if (c.sequence > at_press.sequence + 1) {
        const QString state = QString::fromLatin1(c.engine_state);
        QVERIFY2(state == QLatin1String("halting") || state == QLatin1String("stopped"),
                 qPrintable(where + QStringLiteral(": command %1 after the press was '%2'")
                                        .arg(c.sequence - at_press.sequence)
                                        .arg(state)));
        QVERIFY2(commandedSpeed(c) <= last_speed + 1e-12, qPrintable(where + QStringLiteral(": sped up while halting")));
        last_speed = commandedSpeed(c);
        rest = last_speed == 0.0;
      }
      QTest::qWait(2);
    }
    QVERIFY2(rest, qPrintable(where + QStringLiteral(": the arm did not come to rest")));
    const double halt_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed_at).count();
    QVERIFY2(halt_s < 1.0, qPrintable(where + QStringLiteral(": took %1 s").arg(halt_s)));
    auto* label = window_->findChild<QLabel*>(QStringLiteral("stateLabel"));
    QVERIFY2(QTest::qWaitFor([&] { return label->text().contains(QStringLiteral("Stopped by you")); }, 2000),
             qPrintable(where + QStringLiteral(": the screen says '") + label->text() + QLatin1Char('\'')));
  }

  // Opens each dialog with `open`, then stops each way while it is in front.
  void eachWay(const QString& what, const std::function<QWidget*()>& open) {
    for (Way way : {Way::Click, Way::Space, Way::Escape}) {
      QVERIFY2(startWashing(), qPrintable(what + QStringLiteral(": washing did not start: ") + window_->stateText()));
      QPointer<QWidget> dialog = open();
      QVERIFY2(dialog, qPrintable(what + QStringLiteral(": did not open")));
      QVERIFY(QTest::qWaitForWindowExposed(dialog));
      dialog->activateWindow();
      stopAndCheck(way, dialog, what);
      if (QTest::currentTestFailed()) return;
      // The key went to the arm, not to the dialog: it is still open, and nothing was typed into it.
      QVERIFY2(dialog && dialog->isVisible(), qPrintable(what + QStringLiteral(": the stop key also closed the dialog")));
      for (QLineEdit* edit : dialog->findChildren<QLineEdit*>())
        QVERIFY2(!edit->text().contains(QLatin1Char(' ')), qPrintable(what + QStringLiteral(": Space was typed in")));
      dialog->close();
    }
  }

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("stop-from-any-dialog"));
    // Real dialogs here (the other GUI tests turn them off).
    qunsetenv("BATH_TEST_NO_DIALOGS");
    QVERIFY(dir_.isValid());
    qputenv("BATH_SESSIONS_DB", dir_.filePath(QStringLiteral("sessions.db")).toLocal8Bit());
    system_ = std::make_unique<bath::RobotSystem>("sim:box-static", "sim");
    QVERIFY2(system_->devicesProblem().empty(), system_->devicesProblem().c_str());
    window_ = std::make_unique<bath::MainWindow>(*system_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QTest::mouseClick(window_->routinePanel()->findChild<QPushButton*>(QStringLiteral("region_back")), Qt::LeftButton);
    QTest::mouseClick(window_->routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
  }

  void stop_with_nothing_open_and_focus_in_the_routine_panel() {
    QVERIFY(startWashing());
    window_->routinePanel()->setFocus();
    for (Way way : {Way::Click, Way::Space, Way::Escape}) {
      if (way != Way::Click) QVERIFY(startWashing());
      stopAndCheck(way, nullptr, QStringLiteral("no dialog"));
    }
  }

  void stop_while_save_routine_as_is_open() {
    eachWay(QStringLiteral("File > Save routine as"), [&]() -> QWidget* {
      action("saveAsAction")->trigger();
      return window_->findChild<QFileDialog*>(QStringLiteral("saveDialog_routine"));
    });
  }

  void stop_while_open_routine_is_open() {
    eachWay(QStringLiteral("File > Open routine"), [&]() -> QWidget* {
      action("openAction")->trigger();
      return window_->findChild<QFileDialog*>(QStringLiteral("openDialog_routine"));
    });
  }

  void stop_while_about_is_open() {
    eachWay(QStringLiteral("Help > About"), [&]() -> QWidget* {
      action("aboutAction")->trigger();
      return window_->findChild<QMessageBox*>(QStringLiteral("aboutBox"));
    });
  }

  void stop_while_the_session_browser_is_open() {
    eachWay(QStringLiteral("File > Sessions"), [&]() -> QWidget* { return window_->openSessionBrowser(); });
  }

  void stop_while_save_picture_is_open() {
    eachWay(QStringLiteral("File > Save picture"), [&]() -> QWidget* {
      window_->viewLayersPanel()->savePictureDialog();
      return window_->viewLayersPanel()->findChild<QFileDialog*>(QStringLiteral("saveDialog_picture"));
    });
  }

  void stop_while_open_a_recorded_sequence_is_open() {
    eachWay(QStringLiteral("Devices > Open a recorded sequence"), [&]() -> QWidget* {
      for (QAction* a : window_->menuBar()->findChildren<QAction*>())
        if (a->text().startsWith(QStringLiteral("Open a recorded sequence"))) a->trigger();
      return window_->findChild<QFileDialog*>(QStringLiteral("openDialog_recording"));
    });
  }

  void stop_while_a_menu_is_open() {
    // An open menu takes the next click to close itself: the guard stops the arm on that click.
    QVERIFY(startWashing());
    QMenu* file = window_->menuBar()->findChildren<QMenu*>().value(0);
    QVERIFY(file);
    file->popup(window_->mapToGlobal(QPoint(10, 10)));
    QVERIFY(QTest::qWaitForWindowExposed(file));
    QVERIFY(QApplication::activePopupWidget() != nullptr);
    const std::uint64_t stops = system_->engine().stopCount();
    QPushButton* stop = window_->stopButton();
    // With a popup open, the window system hands the press to the popup.
    const QPoint global = stop->mapToGlobal(stop->rect().center());
    QTest::mouseClick(file->windowHandle(), Qt::LeftButton, Qt::NoModifier, file->mapFromGlobal(global));
    QVERIFY2(system_->engine().stopCount() > stops, "a click on STOP with a menu open did not stop the arm");
    QTRY_VERIFY_WITH_TIMEOUT(commandedSpeed(system_->arm()->lastCommand()) == 0.0, 2000);
    if (file->isVisible()) file->close();
  }

  void a_modal_dialog_opened_while_washing_is_made_non_modal() {
    // Code the app does not own (a library's warning) may exec() a modal box: while the arm can
    // move, the guard shows it non-modal, so STOP still takes the click.
    QVERIFY(startWashing());
    bool checked = false;
    const int defused_before = window_->stopGuard()->modalWindowsDefused();
    QTimer::singleShot(0, window_.get(), [&] {
      QMessageBox box(QMessageBox::Warning, QStringLiteral("modal"), QStringLiteral("an exec()'d box"), QMessageBox::Ok,
                      window_.get());
      QTimer::singleShot(300, &box, [&] {
        stopAndCheck(Way::Click, &box, QStringLiteral("an exec()'d QMessageBox"));
        checked = true;
        box.close();
      });
      box.exec();
    });
    QTRY_VERIFY_WITH_TIMEOUT(checked, 10000);
    QVERIFY(window_->stopGuard()->modalWindowsDefused() > defused_before);
  }

  void without_the_arm_moving_keys_reach_the_dialog() {
    // Nothing moves: Esc closes a dialog and Space types, as anywhere else.
    QTRY_VERIFY_WITH_TIMEOUT(!window_->armCanMove(), 3000);
    action("saveAsAction")->trigger();
    // It deletes itself when closed.
    QPointer<QFileDialog> dialog = window_->findChild<QFileDialog*>(QStringLiteral("saveDialog_routine"));
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    QLineEdit* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
    QVERIFY(name);
    name->setFocus();
    name->clear();
    QTest::keyClick(dialog->windowHandle(), Qt::Key_A);
    QTest::keyClick(dialog->windowHandle(), Qt::Key_Space);
    QTest::keyClick(dialog->windowHandle(), Qt::Key_B);
    QCOMPARE(name->text(), QStringLiteral("a b"));
    QTest::keyClick(dialog->windowHandle(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!dialog || !dialog->isVisible(), 2000);
  }

  void cleanupTestCase() {
    window_.reset();
    system_.reset();
  }
};

QTEST_MAIN(StopFromAnyDialogTest)
#include "stop_from_any_dialog_test.moc"
