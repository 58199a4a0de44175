// The 2-D view: the depth image in false colour, kept at its aspect ratio.
#pragma once

#include "engine/depth_frame.h"

#include <QImage>
#include <QWidget>

namespace bath {

class DepthImageView : public QWidget {
  Q_OBJECT
 public:
  explicit DepthImageView(QWidget* parent = nullptr);

  void setFrame(const DepthFramePtr& frame);
  std::uint64_t framesShown() const { return frames_shown_; }
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {512, 424}; }
  QSize minimumSizeHint() const override { return {256, 212}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  std::uint64_t frames_shown_ = 0;
};

}  // namespace bath
