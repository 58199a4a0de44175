// The 2-D view: the depth image in false colour, kept at its aspect ratio, with the body region,
// the fitted path (invalid parts marked) and the current target drawn over it. Dragging a box on it
// chooses the body region.
#pragma once

#include "engine/depth_frame.h"
#include "widgets/frame_paced_repaint.h"

#include <QImage>
#include <QWidget>

namespace bath {

class DepthImageView : public QWidget {
  Q_OBJECT
 public:
  explicit DepthImageView(QWidget* parent = nullptr);

  void setFrame(const DepthFramePtr& frame);
  std::uint64_t framesShown() const { return frames_shown_; }
  // Times the view was painted (a frame, an overlay or the target moving).
  std::uint64_t paintCount() const { return paint_count_; }
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {512, 424}; }
  QSize minimumSizeHint() const override { return {200, 166}; }

  // Region pixels (row-major, non-zero = in region) of an image of the frame's size; empty clears.
  void setRegionMask(const std::vector<std::uint8_t>& mask, int width, int height);
  // The fitted path in image coordinates; `valid` marks where a trustworthy pose exists.
  void setPathOverlay(const QVector<QPointF>& uv, const QVector<bool>& valid);
  // The current target in image coordinates; a negative point hides it.
  void setTarget(const QPointF& uv);
  void setRegionBox(const QRect& box);

  // Widget position <-> image pixel.
  QPointF toImage(const QPointF& widget_pos) const;
  QPointF toWidget(const QPointF& image_pos) const;

 signals:
  // The carer dragged a box: the region is to be looked for inside it (image pixels).
  void regionBoxDrawn(const QRect& image_rect);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  QRect imageRect() const;
  // The frame with the region lightened in, rebuilt only after the frame or the mask changed.
  const QImage& composed();

  QImage image_;
  std::vector<std::uint8_t> region_mask_;
  int mask_width_ = 0;
  QImage composed_;
  bool composed_valid_ = false;
  QVector<QPointF> path_uv_;
  QVector<bool> path_valid_;
  QVector<QPointF> polyline_;  // scratch for paintEvent, kept so a paint does not allocate
  QPointF target_uv_{-1.0, -1.0};
  QRect region_box_;
  bool dragging_ = false;
  QPointF drag_start_;
  QPointF drag_now_;
  std::uint64_t frames_shown_ = 0;
  std::uint64_t paint_count_ = 0;
  FramePacedRepaint repaint_;  // overlay changes drawn with the next frame
};

}  // namespace bath
