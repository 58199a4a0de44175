// The 3-D view's pose arrows and researcher layers, drawn with real OpenGL under Xvfb: a known pose from
// a fixed camera, checked from the pixels along each arrow's projected direction.
#include "engine/depth_frame.h"
#include "engine/pose.h"
#include "widgets/cloud_view.h"
#include "widgets/vtk_gl_widget.h"

#include <QDir>
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <functional>

namespace {

using Layer = bath::CloudView::Layer;

enum class Hue { Other, Red, Green, Blue, LightRed, LightGreen, LightBlue, Violet, White, Grey };

// The colour classes of the view's palette (cloud_view.cpp), with room for blending at line edges.
Hue hueOf(const QColor& c) {
  const int r = c.red(), g = c.green(), b = c.blue();
  if (r > 200 && g < 100 && b < 100) return Hue::Red;
  if (g > 130 && r < 110 && b < 110) return Hue::Green;
  if (b > 190 && r < 80 && g > 100 && g < 170) return Hue::Blue;
  if (r > 235 && g > 145 && g < 200 && b > 145 && b < 200) return Hue::LightRed;
  if (g > 215 && r > 155 && r < 200 && b > 155 && b < 200) return Hue::LightGreen;
  if (b > 235 && g > 190 && g < 230 && r > 125 && r < 175) return Hue::LightBlue;
  if (r > 180 && r < 230 && g < 100 && b > 225) return Hue::Violet;
  if (r > 225 && g > 225 && b > 225) return Hue::White;
  if (r > 130 && r < 170 && g > 145 && g < 185 && b > 150 && b < 195 && b - r > 10) return Hue::Grey;
  return Hue::Other;
}

int count(const QImage& image, Hue hue) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (hueOf(image.pixelColor(x, y)) == hue) ++n;
  return n;
}

int countIn(const QImage& image, const QRect& rect, const std::function<bool(Hue)>& test) {
  int n = 0;
  const QRect r = rect.intersected(image.rect());
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if (test(hueOf(image.pixelColor(x, y)))) ++n;
  return n;
}

// Whether a pixel of `hue` lies within `radius` of image point p.
bool near(const QImage& image, const QPointF& p, Hue hue, int radius = 2) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint q(static_cast<int>(std::lround(p.x())) + dx, static_cast<int>(std::lround(p.y())) + dy);
      if (image.rect().contains(q) && hueOf(image.pixelColor(q)) == hue) return true;
    }
  return false;
}

// A pose at (0, 0, 1) m with its normal towards the camera and its path tangent along +x.
bath::Pose knownPose() {
  bath::Pose p;
  p.position = Eigen::Vector3d(0.0, 0.0, 1.0);
  p.orientation = Eigen::Quaterniond(bath::toolFrame(Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0)));
  return p;
}

// Where the view draws a pose's frame: a little off the skin along the normal.
Eigen::Vector3d drawnAt(const bath::Pose& p) {
  return p.position - bath::CloudView::kArrowLift_m * p.rotation().col(2);
}

void saveArtifact(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("BATH_TEST_ARTIFACTS", QDir::tempPath());
  QDir().mkpath(dir);
  image.save(dir + QLatin1Char('/') + name);
}

class Fixture {
 public:
  Fixture() {
    view.resize(640, 480);
    view.show();
  }
  bool ready() { return QTest::qWaitForWindowExposed(&view) && view.showsCloud(); }
  // A fixed camera 0.6 m from the pose, above, left of and in front of it, so all three axes are seen
  // well apart on the screen.
  void lookAtPose() {
    vtkCamera* camera = view.glWidget()->renderer()->GetActiveCamera();
    const Eigen::Vector3d focus = knownPose().position;
    const Eigen::Vector3d from = focus + 0.6 * Eigen::Vector3d(-0.45, -0.55, -1.0).normalized();
    camera->SetFocalPoint(focus.data());
    camera->SetPosition(from.data());
    camera->SetViewUp(0.0, -1.0, 0.0);
    camera->SetViewAngle(40.0);
    camera->SetClippingRange(0.05, 5.0);
  }
  QImage render() {
    view.glWidget()->requestRender();
    QTest::qWait(150);
    return view.glWidget()->grabFramebuffer();
  }
  // Image position (top-left origin) of a world point, through the renderer's own transform.
  QPointF project(const Eigen::Vector3d& w, const QImage& image) {
    vtkRenderer* renderer = view.glWidget()->renderer();
    renderer->SetWorldPoint(w.x(), w.y(), w.z(), 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    return {d[0], image.height() - 1 - d[1]};
  }

  bath::CloudView view;
};

}  // namespace

class PoseArrowsRenderTest : public QObject {
  Q_OBJECT
 private slots:
  void target_arrows_point_along_the_normal_and_tangents_in_their_colours() {
    Fixture f;
    QVERIFY2(f.ready(), qPrintable(f.view.messageText()));
    f.view.setArrowSize_cm(10.0);
    f.view.setTargetPose(knownPose());
    f.lookAtPose();
    const QImage image = f.render();
    saveArtifact(image, QStringLiteral("pose_arrows_target.png"));

    const bath::Pose pose = knownPose();
    const Eigen::Matrix3d r = pose.rotation();
    const Eigen::Vector3d o = drawnAt(pose);
    const QPointF origin = f.project(o, image);
    struct Axis {
      const char* name;
      Eigen::Vector3d direction;
      Hue hue;
    };
    const Axis axes[] = {{"tangent x", r.col(0), Hue::Red}, {"tangent y", r.col(1), Hue::Green},
                         {"normal", -r.col(2), Hue::Blue}};
    for (const Axis& axis : axes) {
      const QPointF tip = f.project(o + 0.10 * axis.direction, image);
      const double length_px = std::hypot(tip.x() - origin.x(), tip.y() - origin.y());
      QVERIFY2(length_px > 40.0, qPrintable(QStringLiteral("%1 projects to %2 px").arg(axis.name).arg(length_px)));
      int hits = 0, samples = 0, others = 0;
      for (double t = 0.25; t <= 0.9; t += 0.05) {
        const QPointF p = origin + t * (tip - origin);
        ++samples;
        if (near(image, p, axis.hue)) ++hits;
        for (const Axis& other : axes)
          if (other.hue != axis.hue && near(image, p, other.hue, 1)) ++others;
      }
      QVERIFY2(hits == samples, qPrintable(QStringLiteral("%1: %2 of %3 samples in its colour")
                                               .arg(axis.name).arg(hits).arg(samples)));
      QVERIFY2(others == 0, qPrintable(QStringLiteral("%1: %2 samples in another arrow's colour").arg(axis.name).arg(others)));
      // It goes this way, not the other, and it ends at the arrow length.
      for (double t : {-0.6, -0.4, 1.3, 1.5})
        QVERIFY2(!near(image, origin + t * (tip - origin), axis.hue, 1),
                 qPrintable(QStringLiteral("%1 drawn at t = %2").arg(axis.name).arg(t)));
    }
    // Nothing of the other layers: no arm, no trail, no box, no frustum.
    for (Hue hue : {Hue::LightRed, Hue::LightGreen, Hue::LightBlue, Hue::Violet, Hue::White})
      QCOMPARE(count(image, hue), 0);

    f.view.setLayerVisible(Layer::Target, false);
    const QImage off = f.render();
    for (Hue hue : {Hue::Red, Hue::Green, Hue::Blue}) QCOMPARE(count(off, hue), 0);
  }

  void preview_arrows_follow_the_density_and_their_switch() {
    Fixture f;
    QVERIFY2(f.ready(), qPrintable(f.view.messageText()));
    std::vector<bath::Pose> poses;
    std::vector<bool> valid;
    for (int i = 0; i < 24; ++i) {
      bath::Pose p = knownPose();
      p.position.x() = -0.12 + 0.01 * i;
      poses.push_back(p);
      valid.push_back(true);
    }
    f.view.setArrowSize_cm(3.0);
    f.view.setPreviewPoses(poses, valid);
    f.lookAtPose();
    QVERIFY(!f.view.layerVisible(Layer::PreviewArrows));  // a researcher's layer: off at first
    QCOMPARE(count(f.render(), Hue::Blue), 0);
    f.view.setLayerVisible(Layer::PreviewArrows, true);
    f.view.setArrowStride(8);
    QCOMPARE(f.view.previewArrowCount(), std::size_t{3});
    const QImage sparse = f.render();
    f.view.setArrowStride(1);
    QCOMPARE(f.view.previewArrowCount(), std::size_t{24});
    const QImage dense = f.render();
    saveArtifact(dense, QStringLiteral("pose_arrows_preview.png"));
    const int sparse_blue = count(sparse, Hue::Blue);
    const int dense_blue = count(dense, Hue::Blue);
    QVERIFY2(sparse_blue > 20, qPrintable(QString::number(sparse_blue)));
    QVERIFY2(dense_blue > 3 * sparse_blue, qPrintable(QStringLiteral("%1 vs %2").arg(dense_blue).arg(sparse_blue)));
    // Each of the three sparse frames (poses 0, 8, 16) has its blue normal where it projects.
    for (int i : {0, 8, 16}) {
      const Eigen::Vector3d o = drawnAt(poses[i]);
      const QPointF a = f.project(o, sparse);
      const QPointF b = f.project(o - 0.03 * poses[i].rotation().col(2), sparse);
      QVERIFY2(near(sparse, a + 0.7 * (b - a), Hue::Blue), qPrintable(QStringLiteral("pose %1").arg(i)));
    }
    f.view.setLayerVisible(Layer::PreviewArrows, false);
    QCOMPARE(count(f.render(), Hue::Blue), 0);
  }

  void the_arm_pose_and_its_trail_have_their_own_look_and_switches() {
    Fixture f;
    QVERIFY2(f.ready(), qPrintable(f.view.messageText()));
    f.view.setArrowSize_cm(10.0);
    f.lookAtPose();
    // The arm sweeps 8.5 cm diagonally (along no arrow of its own) in 2 s; the trail behind it fades out.
    const Eigen::Vector3d diagonal = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
    bath::Pose arm = knownPose();
    for (int i = 0; i <= 40; ++i) {
      arm.position = knownPose().position + (0.085 - 0.002125 * i) * diagonal;
      f.view.setExecutedPose(arm, 50.0 + i / 20.0);
    }
    f.view.setLayerVisible(Layer::Executed, true);
    QImage image = f.render();
    saveArtifact(image, QStringLiteral("pose_arrows_arm.png"));
    for (Hue hue : {Hue::LightRed, Hue::LightGreen, Hue::LightBlue})
      QVERIFY2(count(image, hue) > 20, qPrintable(QString::number(count(image, hue))));
    for (Hue hue : {Hue::Red, Hue::Green, Hue::Blue, Hue::Violet}) QCOMPARE(count(image, hue), 0);
    // The light normal points along the pose's normal.
    const QPointF o = f.project(drawnAt(arm), image);
    const QPointF tip = f.project(drawnAt(arm) - 0.1 * arm.rotation().col(2), image);
    QVERIFY(near(image, o + 0.6 * (tip - o), Hue::LightBlue));

    f.view.setLayerVisible(Layer::Trail, true);
    image = f.render();
    saveArtifact(image, QStringLiteral("pose_arrows_trail.png"));
    QVERIFY2(count(image, Hue::Violet) > 10, qPrintable(QString::number(count(image, Hue::Violet))));
    // The newest end (0.4 s old) is bright violet, the oldest (1.7 s of 5 s) faded towards the background.
    QVERIFY(near(image, f.project(drawnAt(knownPose()) + 0.017 * diagonal, image), Hue::Violet, 3));
    QVERIFY(!near(image, f.project(drawnAt(knownPose()) + 0.08 * diagonal, image), Hue::Violet, 3));

    f.view.setLayerVisible(Layer::Executed, false);
    f.view.setLayerVisible(Layer::Trail, false);
    image = f.render();
    for (Hue hue : {Hue::LightRed, Hue::LightGreen, Hue::LightBlue, Hue::Violet}) QCOMPARE(count(image, hue), 0);
  }

  void region_box_frustum_and_legend_appear_only_when_switched_on() {
    Fixture f;
    QVERIFY2(f.ready(), qPrintable(f.view.messageText()));
    // A plane at 1 m, the middle of it the region.
    auto frame = std::make_shared<bath::DepthFrame>();
    frame->intrinsics = bath::Intrinsics::kinectV2();
    frame->depth_m.assign(512 * 424, bath::DepthFrame::kNoReturn);
    std::vector<std::uint8_t> mask(512 * 424, 0);
    for (int v = 106; v < 318; ++v)
      for (int u = 128; u < 384; ++u) {
        frame->depth_m[v * 512 + u] = 1.0f + 0.2f * (v - 106) / 212.0f;
        if (u > 200 && u < 300 && v > 150 && v < 250) mask[v * 512 + u] = 1;
      }
    f.view.setRegionMask(mask, 512, 424);
    f.view.setFrame(frame);
    f.view.setLayerVisible(Layer::Cloud, false);
    f.view.resetView();
    QImage image = f.render();
    QCOMPARE(count(image, Hue::White), 0);
    QCOMPARE(count(image, Hue::Grey), 0);

    f.view.setLayerVisible(Layer::RegionBox, true);
    image = f.render();
    QVERIFY2(count(image, Hue::White) > 100, qPrintable(QString::number(count(image, Hue::White))));
    f.view.setLayerVisible(Layer::RegionBox, false);
    f.view.setLayerVisible(Layer::Frustum, true);
    f.view.resetView();  // the frustum is in the bounds now: the view backs off to show it
    image = f.render();
    QVERIFY2(count(image, Hue::Grey) > 100, qPrintable(QString::number(count(image, Hue::Grey))));
    QCOMPARE(count(image, Hue::White), 0);

    // The legend: light text in the bottom-left corner, only while its switch is on.
    const QRect corner(0, image.height() - 120, 330, 120);
    auto text = [](Hue h) { return h == Hue::White || h == Hue::Grey || h == Hue::Blue || h == Hue::LightBlue; };
    f.view.setLayerVisible(Layer::Frustum, false);
    f.view.setLayerVisible(Layer::RegionBox, true);
    const int before = countIn(f.render(), corner, text);
    f.view.setLayerVisible(Layer::Legend, true);
    image = f.render();
    saveArtifact(image, QStringLiteral("pose_arrows_legend.png"));
    const int with_legend = countIn(image, corner, text);
    QVERIFY2(with_legend > before + 50, qPrintable(QStringLiteral("%1 vs %2").arg(with_legend).arg(before)));
  }
};

QTEST_MAIN(PoseArrowsRenderTest)
#include "pose_arrows_render_test.moc"
