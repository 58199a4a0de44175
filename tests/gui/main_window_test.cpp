// The main window as a carer meets it, on Qt's offscreen platform (no OpenGL there).
#include "engine/engine.h"
#include "widgets/robot_system.h"
#include "widgets/cloud_view.h"
#include "widgets/depth_image_view.h"
#include "widgets/main_window.h"
#include "widgets/plots_panel.h"
#include "widgets/session_browser.h"

#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QtTest>

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    system_ = std::make_unique<bath::RobotSystem>("sim:box-static", "sim");
    window_ = std::make_unique<bath::MainWindow>(*system_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() {
    window_.reset();
    system_.reset();
  }

  void stop_button_is_visible_enabled_and_the_largest_button() {
    QPushButton* stop = window_->stopButton();
    QVERIFY(stop->isVisible());
    QVERIFY(stop->isEnabled());
    QVERIFY(stop->height() >= 44);
    const QRect inside(QPoint(0, 0), window_->size());
    QVERIFY(inside.contains(QRect(stop->mapTo(window_.get(), QPoint(0, 0)), stop->size())));
    for (QPushButton* other : window_->findChildren<QPushButton*>()) {
      if (other == stop || !other->isVisible()) continue;
      QVERIFY2(other->width() * other->height() < stop->width() * stop->height(), qPrintable(other->text()));
    }
  }

  void stop_is_reachable_with_tab_and_space() {
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    bool reached = false;
    for (int i = 0; i < 20 && !reached; ++i) {
      QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : window_.get(), Qt::Key_Tab);
      reached = QApplication::focusWidget() == window_->stopButton();
    }
    QVERIFY2(reached, "Tab never reaches the Stop button");
    QTest::keyClick(window_->stopButton(), Qt::Key_Space);
    QVERIFY(system_->engine().stopCount() >= 1);
    QCOMPARE(system_->engine().state(), bath::EngineState::Stopped);
    auto* state = window_->findChild<QLabel*>(QStringLiteral("stateLabel"));
    QVERIFY(state->text().contains(QStringLiteral("Stopped by you")));
  }

  void escape_stops_from_anywhere_in_the_window() {
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    const auto before = system_->engine().stopCount();
    QTest::keyClick(window_->depthView(), Qt::Key_Escape);
    QCOMPARE(system_->engine().stopCount(), before + 1);
  }

  void depth_view_receives_frames_from_the_camera() {
    QTRY_VERIFY_WITH_TIMEOUT(window_->depthView()->framesShown() >= 3, 5000);
    const QImage& image = window_->depthView()->image();
    QCOMPARE(image.size(), QSize(512, 424));
    // The box (near) and the wall (far) get different colours.
    QVERIFY(image.pixelColor(256, 212) != image.pixelColor(20, 20));
    QTRY_VERIFY_WITH_TIMEOUT(window_->framesPerSecond() > 5.0, 5000);
    auto* camera_label = window_->findChild<QLabel*>(QStringLiteral("cameraLabel"));
    QVERIFY(camera_label->text().contains(QStringLiteral("frames/s")));
  }

  void language_menu_switches_every_text_at_once() {
    auto* german = window_->findChild<QAction*>(QStringLiteral("language_de"));
    QVERIFY(german);
    window_->openSessionBrowser(true);
    german->trigger();
    QTRY_COMPARE(window_->menuBar()->actions().front()->text(), QStringLiteral("&Datei"));
    QTRY_VERIFY(window_->stopButton()->isVisible());  // rebuilt, and still there
    // The plots dock and the session browser follow too (the browser is rebuilt, still open).
    auto* live = window_->plotsPanel()->findChild<QPushButton*>(QStringLiteral("plotsLiveButton"));
    QVERIFY(live);
    QCOMPARE(live->text(), QStringLiteral("Zurück zur Live-Anzeige"));
    bath::SessionBrowser* browser = window_->openSessionBrowser(false);
    QVERIFY(browser->isVisible());
    QCOMPARE(browser->windowTitle(), QStringLiteral("Aufgezeichnete Sitzungen"));
    auto* english = window_->findChild<QAction*>(QStringLiteral("language_en"));
    QVERIFY(english);
    english->trigger();
    QTRY_COMPARE(window_->menuBar()->actions().front()->text(), QStringLiteral("&File"));
    QCOMPARE(window_->stopButton()->text(), QStringLiteral("STOP"));
    QCOMPARE(live->text(), QStringLiteral("Back to live"));
    QCOMPARE(window_->openSessionBrowser(false)->windowTitle(), QStringLiteral("Recorded sessions"));
  }

  void cloud_view_explains_itself_without_opengl() {
    bath::CloudView* view = window_->cloudView();
    QVERIFY(!view->showsCloud());
    QVERIFY2(view->messageText().contains(QStringLiteral("not available")), qPrintable(view->messageText()));
    view->resetView();  // must be harmless without OpenGL
    view->setFrame(nullptr);
  }

 private:
  std::unique_ptr<bath::RobotSystem> system_;
  std::unique_ptr<bath::MainWindow> window_;
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
