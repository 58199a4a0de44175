// The 3-D view really draws points with OpenGL (run under Xvfb with Mesa's llvmpipe).
#include "engine/depth_frame.h"
#include "widgets/cloud_view.h"
#include "widgets/vtk_gl_widget.h"

#include <QDir>
#include <QtTest>
#include <QWindow>

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace {

// A plane at 1 m covering the middle of a Kinect v2 image, nothing elsewhere.
bath::DepthFramePtr planeFrame() {
  auto frame = std::make_shared<bath::DepthFrame>();
  frame->intrinsics = bath::Intrinsics::kinectV2();
  frame->depth_m.assign(512 * 424, bath::DepthFrame::kNoReturn);
  for (int v = 106; v < 318; ++v)
    for (int u = 128; u < 384; ++u) frame->depth_m[v * 512 + u] = 1.0f + 0.3f * (u - 128) / 256.0f;
  return frame;
}

// Pixels whose colour is saturated (points), as opposed to the grey background gradient.
int colouredPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (c.hsvSaturation() > 120 && c.value() > 80) ++n;
    }
  return n;
}

void saveArtifact(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("BATH_TEST_ARTIFACTS", QDir::tempPath());
  QDir().mkpath(dir);
  image.save(dir + QLatin1Char('/') + name);
}

}  // namespace

class CloudViewRenderTest : public QObject {
  Q_OBJECT
 private slots:
  void known_cloud_is_drawn_as_coloured_points() {
    bath::CloudView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY2(view.showsCloud(), qPrintable(view.messageText()));
    view.setFrame(planeFrame());
    QVERIFY(view.pointsShown() > 10000);
    QTest::qWait(300);
    const QImage image = view.glWidget()->grabFramebuffer();
    saveArtifact(image, QStringLiteral("cloud_view_plane.png"));
    const int coloured = colouredPixels(image);
    const int total = image.width() * image.height();
    // The plane fills a good part of the view; the rest is background, never all black or white.
    QVERIFY2(coloured > total / 10, qPrintable(QStringLiteral("coloured %1 of %2").arg(coloured).arg(total)));
    QVERIFY2(coloured < total * 9 / 10, qPrintable(QStringLiteral("coloured %1 of %2").arg(coloured).arg(total)));
    const QColor corner = image.pixelColor(2, 2);
    QVERIFY(corner.value() > 10 && corner.value() < 200);
  }

  void mouse_drag_rotates_and_reset_view_restores() {
    bath::CloudView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.showsCloud());
    view.setFrame(planeFrame());
    QTest::qWait(100);
    vtkCamera* camera = view.glWidget()->renderer()->GetActiveCamera();
    double before[3];
    camera->GetPosition(before);
    // The view's mouse events go to the native window VTK draws into.
    QWindow* gl = view.glWidget()->glWindow();
    QTest::mousePress(gl, Qt::LeftButton, {}, QPoint(320, 240));
    for (int i = 1; i <= 10; ++i) {
      const QPointF at(320 + 12 * i, 240);
      QMouseEvent move(QEvent::MouseMove, at, gl->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
      QGuiApplication::sendEvent(gl, &move);
    }
    QTest::mouseRelease(gl, Qt::LeftButton, {}, QPoint(440, 240));
    double after[3];
    camera->GetPosition(after);
    const double moved = std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
    QVERIFY2(moved > 0.05, qPrintable(QStringLiteral("camera moved %1 m").arg(moved)));
    view.resetView();
    camera->GetPosition(after);
    QVERIFY(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]) < 1e-6);
    QTest::qWait(100);
    QVERIFY(colouredPixels(view.glWidget()->grabFramebuffer()) > 1000);
  }
};

QTEST_MAIN(CloudViewRenderTest)
#include "cloud_view_render_test.moc"
