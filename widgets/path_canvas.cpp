#include "widgets/path_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include <algorithm>
#include <cmath>

namespace bath {
namespace {

constexpr double kMinAreaRadius = 0.02;
constexpr double kMaxAreaRadius = 0.45;

QPainterPath polyline(const QVector<QPointF>& points, const std::function<QPointF(const QPointF&)>& map) {
  QPainterPath p;
  for (int i = 0; i < points.size(); ++i) {
    if (i == 0) p.moveTo(map(points[i]));
    else p.lineTo(map(points[i]));
  }
  return p;
}

}  // namespace

PathCanvas::PathCanvas(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("pathCanvas"));
  setAccessibleName(tr("Washing path"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  setMinimumSize(200, 200);
  setAttribute(Qt::WA_AcceptTouchEvents);  // a finger draws like the mouse (Qt synthesises mouse events)
}

void PathCanvas::setMode(Mode mode) {
  mode_ = mode;
  setCursor(mode == Mode::View ? Qt::ArrowCursor : Qt::CrossCursor);
  update();
}

void PathCanvas::setPath(const QVector<QPointF>& points) {
  path_ = points;
  update();
}

void PathCanvas::setPlanned(const QVector<QPointF>& points) {
  planned_ = points;
  update();
}

void PathCanvas::setSensitiveAreas(const QVector<SensitiveArea>& areas) {
  areas_ = areas;
  update();
}

QRectF PathCanvas::square() const {
  const double side = std::min(width(), height()) - 8.0;
  return {(width() - side) / 2.0, (height() - side) / 2.0, side, side};
}

QPointF PathCanvas::toCanonical(const QPointF& pixel) const {
  const QRectF s = square();
  return {std::clamp((pixel.x() - s.left()) / s.width(), 0.0, 1.0),
          std::clamp((pixel.y() - s.top()) / s.height(), 0.0, 1.0)};
}

QPointF PathCanvas::toPixel(const QPointF& canonical) const {
  const QRectF s = square();
  return {s.left() + canonical.x() * s.width(), s.top() + canonical.y() * s.height()};
}

void PathCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF s = square();
  p.fillRect(s, QColor(250, 250, 247));
  p.setPen(QPen(QColor(190, 190, 190), 1.0));
  for (int i = 1; i < 4; ++i) {
    p.drawLine(QPointF(s.left() + s.width() * i / 4, s.top()), QPointF(s.left() + s.width() * i / 4, s.bottom()));
    p.drawLine(QPointF(s.left(), s.top() + s.height() * i / 4), QPointF(s.right(), s.top() + s.height() * i / 4));
  }
  p.setPen(QPen(QColor(120, 120, 120), 2.0));
  p.drawRect(s);

  const auto map = [this](const QPointF& c) { return toPixel(c); };
  auto drawArea = [&](const SensitiveArea& a, const QColor& fill) {
    p.save();
    p.translate(toPixel(a.centre));
    p.rotate(a.angle_rad * 180.0 / M_PI);
    p.setPen(QPen(QColor(183, 28, 28), 2.0));
    p.setBrush(fill);
    p.drawEllipse(QPointF(0, 0), a.radius_x * s.width(), a.radius_y * s.height());
    p.restore();
  };
  for (const SensitiveArea& a : areas_) drawArea(a, QColor(229, 115, 115, 110));
  if (dragging_ && mode_ == Mode::AddArea) drawArea(pending_area_, QColor(229, 115, 115, 60));

  // While drawing, the chosen path steps back (faint) so the new stroke and the hint read clearly.
  if (!path_.isEmpty() && mode_ == Mode::Draw) {
    p.setPen(QPen(QColor(21, 101, 192, 50), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(polyline(path_, map));
  } else if (!path_.isEmpty()) {
    // The chosen path, thin and light when a planned motion is drawn over it.
    p.setPen(QPen(planned_.isEmpty() ? QColor(21, 101, 192) : QColor(144, 202, 249), planned_.isEmpty() ? 3.0 : 2.0,
                  planned_.isEmpty() ? Qt::SolidLine : Qt::DashLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(polyline(path_, map));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(46, 125, 50));
    p.drawEllipse(toPixel(path_.front()), 6, 6);  // where washing starts
  }
  if (!planned_.isEmpty()) {
    p.setPen(QPen(QColor(21, 101, 192), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.setBrush(Qt::NoBrush);
    p.drawPath(polyline(planned_, map));
  }
  if (!stroke_.isEmpty()) {
    p.setPen(QPen(QColor(255, 143, 0), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(polyline(stroke_, map));
  }
}

QString PathCanvas::hint(Mode mode) {
  switch (mode) {
    case Mode::Draw: return tr("Draw the washing motion with your finger or the mouse");
    case Mode::AddArea: return tr("Press on the sensitive area and drag to its size");
    case Mode::View: break;
  }
  return {};
}

void PathCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || mode_ == Mode::View) return;
  dragging_ = true;
  const QPointF c = toCanonical(event->position());
  if (mode_ == Mode::Draw) {
    stroke_ = {c};
    stroke_times_s_ = {0.0};
    stroke_clock_.start();
  } else {
    pending_area_ = SensitiveArea{c, kMinAreaRadius, kMinAreaRadius, 0.0};
  }
  update();
}

void PathCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return;
  const QPointF c = toCanonical(event->position());
  if (mode_ == Mode::Draw) {
    if ((c - stroke_.back()).manhattanLength() < 0.003) return;
    stroke_.append(c);
    stroke_times_s_.append(stroke_clock_.nsecsElapsed() * 1e-9);
  } else {
    const QPointF d = c - pending_area_.centre;
    if (event->modifiers() & Qt::ShiftModifier) {  // an elongated injury: an ellipse
      pending_area_.radius_x = std::clamp(std::abs(d.x()), kMinAreaRadius, kMaxAreaRadius);
      pending_area_.radius_y = std::clamp(std::abs(d.y()), kMinAreaRadius, kMaxAreaRadius);
    } else {
      const double r = std::clamp(std::hypot(d.x(), d.y()), kMinAreaRadius, kMaxAreaRadius);
      pending_area_.radius_x = pending_area_.radius_y = r;
    }
  }
  update();
}

void PathCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_ || event->button() != Qt::LeftButton) return;
  dragging_ = false;
  if (mode_ == Mode::Draw) {
    const QVector<QPointF> points = stroke_;
    const QVector<double> times = stroke_times_s_;
    stroke_.clear();
    stroke_times_s_.clear();
    update();
    if (points.size() >= 5) emit drawingFinished(points, times);
  } else {
    update();
    emit areaAdded(pending_area_);
  }
}

QPixmap pathThumbnail(const QVector<QPointF>& points, const QSize& size) {
  QPixmap pixmap(size);
  pixmap.fill(QColor(250, 250, 247));
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(190, 190, 190), 1.0));
  p.drawRect(QRectF(0.5, 0.5, size.width() - 1.0, size.height() - 1.0));
  const double m = 6.0;
  const auto map = [&](const QPointF& c) {
    return QPointF(m + c.x() * (size.width() - 2 * m), m + c.y() * (size.height() - 2 * m));
  };
  p.setPen(QPen(QColor(21, 101, 192), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.drawPath(polyline(points, map));
  return pixmap;
}

}  // namespace bath
