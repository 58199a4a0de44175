// StopGuard: the carer's Stop, wherever the focus is and whatever window is open.
//
// Installed on the application, it sees every input event before any widget does:
// - Esc and Space stop the arm from any window (a file dialog, the session browser, a docked
//   chart, a text field) while the arm can move, in one key press: the key is taken, so it neither
//   closes the dialog first nor types a space into a file name.
// - A press on the STOP button's place on the screen stops the arm even while a menu is open
//   (the open menu would otherwise take the click only to close itself).
// - While the arm can move, no window may become modal: a modal window makes Qt drop every click
//   on the main window, STOP included. Dialogs of the app are non-modal by design (widgets/dialogs.h);
//   the guard also turns any other dialog (Qt's own "overwrite?" box, say) non-modal as it is shown.
// The guard calls the stop action directly (Engine::stop() is an atomic latch); what it shows is
// left to the window. The screen's watchdog (SafetyConfig::operator_timeout_s) covers the case
// where the GUI thread itself stops answering.
#pragma once

#include <QObject>
#include <QPointer>

#include <functional>

class QWidget;

namespace bath {

class StopGuard : public QObject {
  Q_OBJECT
 public:
  // `arm_can_move` says whether the arm is moving or may move by itself (a fault that clears
  // resumes the wash); `stop` latches the halt. `stop_button` is the big STOP button.
  StopGuard(std::function<bool()> arm_can_move, std::function<void()> stop, QWidget* stop_button,
            QObject* parent = nullptr);
  ~StopGuard() override;

  void setStopButton(QWidget* stop_button) { stop_button_ = stop_button; }
  // How many times the guard itself stopped the arm (key or press), for tests and the log.
  int stopsTaken() const { return stops_taken_; }
  // Windows the guard made non-modal because they were shown modal while the arm could move.
  int modalWindowsDefused() const { return defused_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool pressIsOnStop(QObject* watched, QEvent* event) const;

  std::function<bool()> arm_can_move_;
  std::function<void()> stop_;
  QPointer<QWidget> stop_button_;
  int stops_taken_ = 0;
  int defused_ = 0;
};

}  // namespace bath
