#include "widgets/stop_guard.h"

#include <QApplication>
#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QTouchEvent>
#include <QWidget>

namespace bath {
namespace {

bool isStopKey(const QEvent* event) {
  const auto* key = static_cast<const QKeyEvent*>(event);
  return key->key() == Qt::Key_Escape || key->key() == Qt::Key_Space;
}

}  // namespace

StopGuard::StopGuard(std::function<bool()> arm_can_move, std::function<void()> stop, QWidget* stop_button,
                     QObject* parent)
    : QObject(parent), arm_can_move_(std::move(arm_can_move)), stop_(std::move(stop)), stop_button_(stop_button) {
  qApp->installEventFilter(this);
}

StopGuard::~StopGuard() {
  if (qApp) qApp->removeEventFilter(this);
}

bool StopGuard::pressIsOnStop(QObject* watched, QEvent* event) const {
  QWidget* button = stop_button_.data();
  auto* widget = qobject_cast<QWidget*>(watched);
  // Events reach a window object first and then its widget: look at the widget's only. The button's
  // own press is the button's (its pressed() signal stops the arm).
  if (!button || !widget || widget == button || !button->isVisible()) return false;
  QPointF global;
  if (event->type() == QEvent::TouchBegin) {
    const auto* touch = static_cast<const QTouchEvent*>(event);
    if (touch->points().isEmpty()) return false;
    global = touch->points().first().globalPosition();
  } else {
    global = static_cast<const QMouseEvent*>(event)->globalPosition();
  }
  const QRect place(button->mapToGlobal(QPoint(0, 0)), button->size());
  if (!place.contains(global.toPoint())) return false;
  // Only a press meant for the main window, or one an open menu takes outside itself; never a
  // press on another window that happens to lie over the button.
  QWidget* window = widget->window();
  return window == button->window() || window->windowType() == Qt::Popup;
}

bool StopGuard::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::ShortcutOverride:
      // Claim the key so no shortcut (and no dialog's Esc) takes it; the key press comes next.
      if (isStopKey(event) && arm_can_move_()) {
        event->accept();
        return true;
      }
      break;
    case QEvent::KeyPress:
      if (isStopKey(event) && arm_can_move_()) {
        if (!static_cast<QKeyEvent*>(event)->isAutoRepeat()) ++stops_taken_;
        stop_();
        return true;
      }
      break;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::TouchBegin:
      if (pressIsOnStop(watched, event)) {
        ++stops_taken_;
        stop_();
        // The press goes on: an open menu closes, as the carer expects.
      }
      break;
    case QEvent::Show:
      // The event comes before the window is mapped, while its modality can still be changed.
      if (auto* widget = qobject_cast<QWidget*>(watched);
          widget && widget->isWindow() && widget->windowModality() != Qt::NonModal && arm_can_move_()) {
        widget->setWindowModality(Qt::NonModal);
        ++defused_;
      }
      break;
    default: break;
  }
  return QObject::eventFilter(watched, event);
}

}  // namespace bath
