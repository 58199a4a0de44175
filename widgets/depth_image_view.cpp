#include "widgets/depth_image_view.h"

#include "widgets/depth_colormap.h"

#include <QMouseEvent>
#include <QPainter>

namespace bath {
namespace {
constexpr int kMinBoxPixels = 8;  // a smaller drag is a click, not a box
}

DepthImageView::DepthImageView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("depthImageView"));
  setAccessibleName(tr("Depth image"));
  setToolTip(tr("Drag a box around the body area to wash"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setCursor(Qt::CrossCursor);
}

void DepthImageView::setFrame(const DepthFramePtr& frame) {
  if (!frame || !frame->intrinsics.plausible()) return;
  const int w = frame->width();
  const int h = frame->height();
  if (image_.width() != w || image_.height() != h) image_ = QImage(w, h, QImage::Format_RGB888);
  const DepthRange range = displayRange(*frame);
  for (int v = 0; v < h; ++v) {
    uchar* row = image_.scanLine(v);
    for (int u = 0; u < w; ++u) {
      const float z = frame->at(u, v);
      if (!std::isfinite(z) || z <= 0.0f) {
        row[3 * u + 0] = row[3 * u + 1] = row[3 * u + 2] = 24;  // no return: near black
        continue;
      }
      const auto c = depthColour(z, range);
      row[3 * u + 0] = c[0];
      row[3 * u + 1] = c[1];
      row[3 * u + 2] = c[2];
    }
  }
  ++frames_shown_;
  update();
}

void DepthImageView::setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height) {
  if (mask.empty() || width <= 0 || height <= 0 || mask.size() != static_cast<std::size_t>(width) * height) {
    region_overlay_ = QImage();
    update();
    return;
  }
  if (region_overlay_.width() != width || region_overlay_.height() != height)
    region_overlay_ = QImage(width, height, QImage::Format_ARGB32_Premultiplied);
  const QRgb inside = qPremultiply(qRgba(255, 255, 255, 90));
  for (int v = 0; v < height; ++v) {
    auto* row = reinterpret_cast<QRgb*>(region_overlay_.scanLine(v));
    const std::uint8_t* m = mask.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u) row[u] = m[u] ? inside : 0u;
  }
  update();
}

void DepthImageView::setPathOverlay(const QVector<QPointF>& uv, const QVector<bool>& valid) {
  path_uv_ = uv;
  path_valid_ = valid;
  update();
}

void DepthImageView::setTarget(const QPointF& uv) {
  target_uv_ = uv;
  update();
}

QRect DepthImageView::imageRect() const {
  const QSize source = image_.isNull() ? QSize(512, 424) : image_.size();
  const QSize target = source.scaled(size(), Qt::KeepAspectRatio);
  return {QPoint((width() - target.width()) / 2, (height() - target.height()) / 2), target};
}

QPointF DepthImageView::toImage(const QPointF& p) const {
  const QRect r = imageRect();
  const QSize source = image_.isNull() ? QSize(512, 424) : image_.size();
  return {(p.x() - r.left()) * source.width() / r.width(), (p.y() - r.top()) * source.height() / r.height()};
}

QPointF DepthImageView::toWidget(const QPointF& p) const {
  const QRect r = imageRect();
  const QSize source = image_.isNull() ? QSize(512, 424) : image_.size();
  return {r.left() + p.x() * r.width() / source.width(), r.top() + p.y() * r.height() / source.height()};
}

void DepthImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(31, 34, 39));
  if (image_.isNull()) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Waiting for the camera…"));
    return;
  }
  const QRect dest = imageRect();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
  painter.drawImage(dest, image_);
  if (!region_overlay_.isNull()) painter.drawImage(dest, region_overlay_);
  painter.setRenderHint(QPainter::Antialiasing, true);
  if (!region_box_.isEmpty()) {
    painter.setPen(QPen(QColor(255, 213, 79), 2.0, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRectF(toWidget(region_box_.topLeft()), toWidget(region_box_.bottomRight() + QPoint(1, 1))));
  }
  // The fitted path: white where the pose is trustworthy, red where it is not (holes, edges).
  for (int i = 1; i < path_uv_.size(); ++i) {
    const bool ok = i < path_valid_.size() && path_valid_[i] && path_valid_[i - 1];
    painter.setPen(QPen(ok ? QColor(255, 255, 255) : QColor(239, 83, 80), ok ? 2.0 : 3.5, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(toWidget(path_uv_[i - 1]), toWidget(path_uv_[i]));
  }
  if (target_uv_.x() >= 0.0) {
    painter.setPen(QPen(QColor(0, 0, 0), 2.0));
    painter.setBrush(QColor(102, 187, 106));
    painter.drawEllipse(toWidget(target_uv_), 7.0, 7.0);
  }
  if (dragging_) {
    painter.setPen(QPen(QColor(255, 213, 79), 2.0));
    painter.setBrush(QColor(255, 213, 79, 40));
    painter.drawRect(QRectF(drag_start_, drag_now_).normalized());
  }
}

void DepthImageView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || image_.isNull()) return;
  dragging_ = true;
  drag_start_ = drag_now_ = event->position();
  update();
}

void DepthImageView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_) return;
  drag_now_ = event->position();
  update();
}

void DepthImageView::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_ || event->button() != Qt::LeftButton) return;
  dragging_ = false;
  update();
  const QRectF widget_box = QRectF(drag_start_, event->position()).normalized();
  const QPointF a = toImage(widget_box.topLeft());
  const QPointF b = toImage(widget_box.bottomRight());
  const QRect bounds(QPoint(0, 0), image_.size());
  const QRect box = QRect(QPoint(static_cast<int>(a.x()), static_cast<int>(a.y())),
                          QPoint(static_cast<int>(b.x()), static_cast<int>(b.y())))
                        .intersected(bounds);
  if (box.width() < kMinBoxPixels || box.height() < kMinBoxPixels) return;
  emit regionBoxDrawn(box);
}

}  // namespace bath
