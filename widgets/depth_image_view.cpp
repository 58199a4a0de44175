#include "widgets/depth_image_view.h"

#include "widgets/depth_colormap.h"

#include <QPainter>

namespace bath {

DepthImageView::DepthImageView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("depthImageView"));
  setAccessibleName(tr("Depth image"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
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

void DepthImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(31, 34, 39));
  if (image_.isNull()) {
    painter.setPen(QColor(220, 220, 220));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Waiting for the camera…"));
    return;
  }
  QSize target = image_.size().scaled(size(), Qt::KeepAspectRatio);
  const QRect dest(QPoint((width() - target.width()) / 2, (height() - target.height()) / 2), target);
  painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
  painter.drawImage(dest, image_);
}

}  // namespace bath
