// Overlay repaints that ride along with the camera's frames: while frames arrive, a change of an
// overlay (target, path, arm pose) is drawn with the next frame's repaint instead of in a repaint of
// its own between two frames, so each view draws once per camera frame; with no live frames (paused,
// ended, no camera) it is drawn within one frame period anyway.
#pragma once

#include <QObject>
#include <QTimer>

#include <chrono>
#include <functional>
#include <utility>

namespace bath {

class FramePacedRepaint {
 public:
  // `repaint` asks the view to draw (QWidget::update or the GL widget's update); `owner` parents the timer.
  FramePacedRepaint(QObject* owner, std::function<void()> repaint) : repaint_(std::move(repaint)) {
    timer_ = new QTimer(owner);
    timer_->setSingleShot(true);
    timer_->setTimerType(Qt::PreciseTimer);
    QObject::connect(timer_, &QTimer::timeout, owner, [this] { repaint_(); });
  }
  // A camera frame is being drawn: it takes every pending overlay change with it.
  void frameDrawn() {
    last_frame_ = Clock::now();
    have_frame_ = true;
    timer_->stop();
    repaint_();
  }
  // An overlay changed: drawn with the next frame, or after kMaxWait when none comes.
  void overlayChanged() {
    if (!have_frame_ || Clock::now() - last_frame_ > kLive) {
      repaint_();
      return;
    }
    if (!timer_->isActive()) timer_->start(static_cast<int>(kMaxWait.count()));
  }
  // Something the user did (a layer switch, a drag): drawn at once.
  void now() {
    timer_->stop();
    repaint_();
  }

 private:
  using Clock = std::chrono::steady_clock;
  // Frames count as arriving when the last came less than this ago (a 10 Hz camera still counts).
  static constexpr std::chrono::milliseconds kLive{150};
  // The longest an overlay change waits for a frame: a little more than one 30 Hz frame period.
  static constexpr std::chrono::milliseconds kMaxWait{40};
  std::function<void()> repaint_;
  QTimer* timer_ = nullptr;
  Clock::time_point last_frame_{};
  bool have_frame_ = false;
};

}  // namespace bath
