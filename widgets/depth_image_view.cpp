#include "widgets/depth_image_view.h"

#include "widgets/depth_colormap.h"

#include <QMouseEvent>
#include <QPainter>

#include <cmath>
#include <cstring>

namespace bath {
namespace {
constexpr int kMinBoxPixels = 8;  // a smaller drag is a click, not a box
}

DepthImageView::DepthImageView(QWidget* parent) : QWidget(parent), repaint_(this, [this] { update(); }) {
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
  // RGB32: the format the raster engine scales fastest, written a word per pixel.
  if (image_.width() != w || image_.height() != h) image_ = QImage(w, h, QImage::Format_RGB32);
  const DepthColourTable colours(displayRange(*frame));
  constexpr QRgb kNoReturn = 0xff181818u;  // near black
  for (int v = 0; v < h; ++v) {
    auto* row = reinterpret_cast<QRgb*>(image_.scanLine(v));
    const float* depth = frame->depth_m.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const float z = depth[u];
      row[u] = std::isfinite(z) && z > 0.0f ? colours.packed(z) : kNoReturn;
    }
  }
  ++frames_shown_;
  composed_valid_ = false;
  repaint_.frameDrawn();
}

void DepthImageView::setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height) {
  if (mask.empty() || width <= 0 || height <= 0 || mask.size() != static_cast<std::size_t>(width) * height) {
    if (region_mask_.empty()) return;
    region_mask_.clear();
  } else {
    if (mask == region_mask_ && width == mask_width_) return;
    region_mask_ = mask;
  }
  mask_width_ = width;
  composed_valid_ = false;
  repaint_.overlayChanged();
}

void DepthImageView::setPathOverlay(const QVector<QPointF>& uv, const QVector<bool>& valid) {
  if (uv == path_uv_ && valid == path_valid_) return;
  path_uv_ = uv;
  path_valid_ = valid;
  repaint_.overlayChanged();
}

void DepthImageView::setTarget(const QPointF& uv) {
  // The engine's target arrives every tick, mostly unchanged while it is held or hidden.
  if (uv == target_uv_) return;
  target_uv_ = uv;
  repaint_.overlayChanged();
}

void DepthImageView::setRegionBox(const QRect& box) {
  if (box == region_box_) return;
  region_box_ = box;
  repaint_.overlayChanged();
}

const QImage& DepthImageView::composed() {
  if (composed_valid_) return composed_;
  // The region lightened into the image at its own resolution, so a paint scales one image, not two.
  // Rows are copied into the buffer kept from the last frame: no allocation per frame.
  if (composed_.size() != image_.size() || composed_.format() != image_.format())
    composed_ = QImage(image_.size(), image_.format());
  for (int v = 0; v < image_.height(); ++v)
    std::memcpy(composed_.scanLine(v), image_.constScanLine(v), static_cast<std::size_t>(image_.bytesPerLine()));
  const bool masked = region_mask_.size() == static_cast<std::size_t>(image_.width()) * image_.height() &&
                      mask_width_ == image_.width();
  if (masked) {
    for (int v = 0; v < composed_.height(); ++v) {
      auto* row = reinterpret_cast<QRgb*>(composed_.scanLine(v));
      const std::uint8_t* m = region_mask_.data() + static_cast<std::size_t>(v) * mask_width_;
      for (int u = 0; u < composed_.width(); ++u) {
        if (!m[u]) continue;
        // White at 90/255 over the pixel, as the overlay image used to be blended.
        const QRgb c = row[u];
        auto mix = [](int ch) { return ch + (255 - ch) * 90 / 255; };
        row[u] = qRgb(mix(qRed(c)), mix(qGreen(c)), mix(qBlue(c)));
      }
    }
  }
  composed_valid_ = true;
  return composed_;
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
  ++paint_count_;
  QPainter painter(this);
  painter.fillRect(rect(), QColor(31, 34, 39));
  if (image_.isNull()) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Waiting for the camera…"));
    return;
  }
  const QRect dest = imageRect();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
  painter.drawImage(dest, composed());
  painter.setRenderHint(QPainter::Antialiasing, true);
  if (!region_box_.isEmpty()) {
    painter.setPen(QPen(QColor(255, 213, 79), 2.0, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(QRectF(toWidget(region_box_.topLeft()), toWidget(region_box_.bottomRight() + QPoint(1, 1))));
  }
  // The fitted path: white where the pose is trustworthy, red where it is not (holes, edges). Each
  // run of segments of one kind is one polyline with round joins: it looks like the segments drawn
  // one by one with round caps, at a fraction of the stroking work.
  const QPen ok_pen(QColor(255, 255, 255), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  const QPen bad_pen(QColor(239, 83, 80), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  auto segmentOk = [this](int i) { return i < path_valid_.size() && path_valid_[i] && path_valid_[i - 1]; };
  polyline_.clear();
  for (int i = 1; i < path_uv_.size(); ++i) {
    const bool ok = segmentOk(i);
    if (polyline_.isEmpty()) polyline_.push_back(toWidget(path_uv_[i - 1]));
    polyline_.push_back(toWidget(path_uv_[i]));
    if (i + 1 == path_uv_.size() || segmentOk(i + 1) != ok) {
      painter.setPen(ok ? ok_pen : bad_pen);
      painter.drawPolyline(polyline_.constData(), static_cast<int>(polyline_.size()));
      polyline_.clear();
    }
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
