// A researcher watches a back wash on the simulated back with every 3-D layer on, real OpenGL under Xvfb;
// the pictures (BATH_TEST_ARTIFACTS) are the screenshots of docs/researcher-guide.md ("The 3-D view").
#include "widgets/cloud_view.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/routine_panel.h"
#include "widgets/view_layers_panel.h"
#include "widgets/vtk_gl_widget.h"

#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>
#include <QtTest>

class ResearcherViewTest : public QObject {
  Q_OBJECT
 private slots:
  void a_researcher_sees_every_layer_during_a_wash_and_saves_a_picture() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("researcher-view-test"));
    QSettings().remove(QStringLiteral("view3d"));
    bath::RobotSystem system("sim:back", "sim");
    bath::MainWindow window(system);
    window.resize(1600, 1000);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    bath::CloudView* view = window.cloudView();
    QVERIFY2(view->showsCloud(), qPrintable(view->messageText()));
    QVERIFY(!window.viewLayersDock()->isVisible());
    window.viewLayersDock()->toggleViewAction()->trigger();
    QTRY_VERIFY(window.viewLayersDock()->isVisible());

    bath::ViewLayersPanel* panel = window.viewLayersPanel();
    for (bath::CloudView::Layer layer : bath::CloudView::allLayers()) {
      auto* box = panel->findChild<QCheckBox*>(QStringLiteral("layer_") + bath::CloudView::layerKey(layer));
      QVERIFY(box);
      if (!box->isChecked()) box->click();
      QVERIFY(view->layerVisible(layer));
    }
    auto* region = window.routinePanel()->findChild<QLabel*>(QStringLiteral("regionSummary"));
    QTRY_VERIFY_WITH_TIMEOUT(region->text().startsWith(QStringLiteral("Found the back")), 15000);
    QTest::mouseClick(window.routinePanel()->findChild<QToolButton*>(QStringLiteral("path_sinusoid")), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(view->previewArrowCount() > 8, 5000);
    QTRY_VERIFY2_WITH_TIMEOUT(window.startButton()->isEnabled(), qPrintable(window.startBlocker()), 10000);
    QTest::mouseClick(window.startButton(), Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(window.stateText().startsWith(QStringLiteral("Washing")), qPrintable(window.stateText()),
                              20000);
    // One trail sample per display tick; a loaded machine ticks slowly, so only ask for a few.
    QTRY_VERIFY_WITH_TIMEOUT(view->trailPointCount() > 5, 20000);
    QVERIFY(view->hasExecutedPose());
    // Under load the engine may hold for a moment (a late frame); the picture is taken while it washes.
    for (int i = 0; i < 150 && !window.stateText().startsWith(QStringLiteral("Washing")); ++i) QTest::qWait(100);
    // A little way into the wash, so the trail and the arm's frame are on the back (not waited for long).
    auto* progress = window.findChild<QProgressBar*>(QStringLiteral("routineProgress"));
    QVERIFY(progress);
    for (int i = 0; i < 300 && progress->value() < 8; ++i) QTest::qWait(100);
    QTest::qWait(500);

    const QString dir = qEnvironmentVariable("BATH_TEST_ARTIFACTS", QDir::tempPath());
    QDir().mkpath(dir);
    QVERIFY(window.grab().save(dir + QStringLiteral("/researcher-3d-view.png")));
    // The panel's own Save picture: a PNG of the 3-D view at its size on screen.
    const QString picture = dir + QStringLiteral("/researcher-3d-view-picture.png");
    QFile::remove(picture);
    auto* save = panel->findChild<QPushButton*>(QStringLiteral("savePictureButton"));
    QVERIFY(save->isEnabled());
    QVERIFY(panel->savePictureTo(picture));
    QImage saved(picture);
    QVERIFY(!saved.isNull());
    QCOMPARE(saved.size(), view->glWidget()->size() * view->glWidget()->devicePixelRatio());
    QVERIFY(panel->findChild<QLabel*>(QStringLiteral("savePictureResult"))->text().startsWith(QStringLiteral("Saved")));

    // Cost of drawing the view with every layer on (printed, not checked: it depends on the machine).
    QElapsedTimer timer;
    timer.start();
    constexpr int kFrames = 10;
    for (int i = 0; i < kFrames; ++i) view->glWidget()->grabFramebuffer();
    qInfo("3-D view, every layer on, %dx%d: %.1f ms per drawn frame", view->glWidget()->width(),
          view->glWidget()->height(), static_cast<double>(timer.elapsed()) / kFrames);

    QTest::mouseClick(window.stopButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(window.stateText().startsWith(QStringLiteral("Stopped by you")), 3000);
    QSettings().remove(QStringLiteral("view3d"));
  }
};

QTEST_MAIN(ResearcherViewTest)
#include "researcher_view_test.moc"
