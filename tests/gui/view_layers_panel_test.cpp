// The researcher's 3-D view layers panel on Qt's offscreen platform (no OpenGL there): every switch
// reaches the view, arrow density changes what would be drawn, and saving a picture says why it cannot.
#include "engine/pose.h"
#include "widgets/cloud_view.h"
#include "widgets/main_window.h"
#include "widgets/robot_system.h"
#include "widgets/view_layers_panel.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QtTest>

namespace {

// 40 poses along x at 1 m; every fifth one (4, 9, ...) is invalid.
void fortyPoses(std::vector<bath::Pose>* poses, std::vector<bool>* valid) {
  poses->clear();
  valid->clear();
  for (int i = 0; i < 40; ++i) {
    bath::Pose p;
    p.position = Eigen::Vector3d(-0.2 + 0.01 * i, 0.0, 1.0);
    p.orientation = Eigen::Quaterniond(bath::toolFrame(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0)));
    poses->push_back(p);
    valid->push_back(i % 5 != 4);
  }
}

}  // namespace

class ViewLayersPanelTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    QCoreApplication::setOrganizationName(QStringLiteral("bathassist-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("view-layers-test"));
    QSettings().remove(QStringLiteral("view3d"));
  }

  void every_layer_switch_reaches_the_view_and_is_remembered() {
    bath::CloudView view;
    bath::ViewLayersPanel panel(&view);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    for (bath::CloudView::Layer layer : bath::CloudView::allLayers()) {
      const QString key = bath::CloudView::layerKey(layer);
      auto* box = panel.findChild<QCheckBox*>(QStringLiteral("layer_") + key);
      QVERIFY2(box, qPrintable(key));
      QCOMPARE(box->isChecked(), bath::CloudView::layerOnByDefault(layer));
      QCOMPARE(view.layerVisible(layer), box->isChecked());
      QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(8, box->height() / 2));
      QCOMPARE(view.layerVisible(layer), !bath::CloudView::layerOnByDefault(layer));
      QCOMPARE(QSettings().value(QStringLiteral("view3d/") + key).toBool(), view.layerVisible(layer));
    }
    // A new panel (the next start of the program) brings the choices back.
    bath::CloudView again;
    bath::ViewLayersPanel restored(&again);
    for (bath::CloudView::Layer layer : bath::CloudView::allLayers()) {
      QCOMPARE(again.layerVisible(layer), !bath::CloudView::layerOnByDefault(layer));
      auto* box = restored.findChild<QCheckBox*>(QStringLiteral("layer_") + bath::CloudView::layerKey(layer));
      QCOMPARE(box->isChecked(), again.layerVisible(layer));
    }
  }

  void density_and_size_change_what_would_be_drawn() {
    bath::CloudView view;
    bath::ViewLayersPanel panel(&view);
    std::vector<bath::Pose> poses;
    std::vector<bool> valid;
    fortyPoses(&poses, &valid);
    view.setPreviewPoses(poses, valid);
    auto* stride = panel.findChild<QSpinBox*>(QStringLiteral("arrowStrideSpin"));
    auto* count = panel.findChild<QLabel*>(QStringLiteral("arrowCountLabel"));
    QVERIFY(stride && count);
    stride->setValue(1);
    QCOMPARE(view.arrowStride(), 1);
    QCOMPARE(view.previewArrowCount(), std::size_t{32});  // the 8 invalid poses get no frame
    QVERIFY2(count->text().contains(QStringLiteral("32")), qPrintable(count->text()));
    stride->setValue(3);
    QCOMPARE(view.previewArrowCount(), std::size_t{11});  // poses 0, 3, ..., 39 less the invalid 9, 24, 39
    stride->setValue(5);
    QCOMPARE(view.previewArrowCount(), std::size_t{8});  // 0, 5, ..., 35: all valid
    QVERIFY2(count->text().contains(QStringLiteral("8")), qPrintable(count->text()));
    QCOMPARE(QSettings().value(QStringLiteral("view3d/arrowStride")).toInt(), 5);

    auto* size = panel.findChild<QDoubleSpinBox*>(QStringLiteral("arrowSizeSpin"));
    QVERIFY(size);
    size->setValue(7.5);
    QCOMPARE(view.arrowSize_cm(), 7.5);
    QCOMPARE(QSettings().value(QStringLiteral("view3d/arrowSize_cm")).toDouble(), 7.5);
  }

  void the_trail_keeps_only_its_last_seconds() {
    bath::CloudView view;
    view.setTrailSeconds(2.0);
    bath::Pose p;
    for (int i = 0; i <= 100; ++i) {  // 10 s at 10 Hz
      p.position = Eigen::Vector3d(0.001 * i, 0.0, 1.0);
      view.setExecutedPose(p, 100.0 + i / 10.0);
    }
    QVERIFY(view.hasExecutedPose());
    QCOMPARE(view.trailPointCount(), std::size_t{21});  // 8.0 s .. 10.0 s
    view.setExecutedPose(std::nullopt, 0.0);
    QVERIFY(!view.hasExecutedPose());
    QCOMPARE(view.trailPointCount(), std::size_t{21});
    // A far longer run never holds more than the ring's fixed capacity.
    view.setTrailSeconds(15.0);
    for (int i = 0; i < 2000; ++i) view.setExecutedPose(p, 200.0 + i / 100.0);
    QVERIFY(view.trailPointCount() <= 512);
    QVERIFY(view.trailPointCount() >= 500);
    view.clearTrail();
    QCOMPARE(view.trailPointCount(), std::size_t{0});
  }

  void saving_a_picture_is_disabled_offscreen_with_the_reason() {
    bath::CloudView view;
    bath::ViewLayersPanel panel(&view);
    auto* save = panel.findChild<QPushButton*>(QStringLiteral("savePictureButton"));
    QVERIFY(save);
    QVERIFY(!view.showsCloud());
    QVERIFY(!save->isEnabled());
    QVERIFY2(save->toolTip().contains(QStringLiteral("OpenGL")), qPrintable(save->toolTip()));
    QVERIFY(view.picture().isNull());
    const QString path = QDir::temp().filePath(QStringLiteral("bath-view-layers-test.png"));
    QFile::remove(path);
    QVERIFY(!panel.savePictureTo(path));
    QVERIFY(!QFile::exists(path));
    auto* result = panel.findChild<QLabel*>(QStringLiteral("savePictureResult"));
    QVERIFY2(result->text().contains(QStringLiteral("OpenGL")), qPrintable(result->text()));
  }

  void the_main_window_keeps_the_panel_hidden_until_asked() {
    bath::RobotSystem system("sim:box-static", "sim");
    bath::MainWindow window(system);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QDockWidget* dock = window.viewLayersDock();
    QVERIFY(dock);
    QVERIFY(!dock->isVisible());
    QAction* action = dock->toggleViewAction();
    QCOMPARE(action->objectName(), QStringLiteral("viewLayersAction"));
    bool in_view_menu = false;
    for (QAction* menu : window.menuBar()->actions())
      if (menu->menu() && menu->menu()->actions().contains(action)) in_view_menu = true;
    QVERIFY(in_view_menu);
    action->trigger();
    QTRY_VERIFY(dock->isVisible());
    QVERIFY(QSettings().value(QStringLiteral("view3d/panelVisible")).toBool());
    auto* box = dock->findChild<QCheckBox*>(QStringLiteral("layer_previewArrows"));
    QVERIFY(box && box->isVisible());
    box->click();
    QVERIFY(window.cloudView()->layerVisible(bath::CloudView::Layer::PreviewArrows));
    QAction* picture = nullptr;
    for (QAction* menu : window.menuBar()->actions())
      if (menu->menu())
        for (QAction* a : menu->menu()->actions())
          if (a->objectName() == QLatin1String("savePictureAction")) picture = a;
    QVERIFY(picture);
    QVERIFY(!picture->isEnabled());
    QVERIFY2(picture->toolTip().contains(QStringLiteral("OpenGL")), qPrintable(picture->toolTip()));
    action->trigger();
    QTRY_VERIFY(!dock->isVisible());
    QVERIFY(!QSettings().value(QStringLiteral("view3d/panelVisible")).toBool());
  }
};

QTEST_MAIN(ViewLayersPanelTest)
#include "view_layers_panel_test.moc"
