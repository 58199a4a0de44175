// The researcher's live plots (Qt Charts): roll, pitch and yaw of the reference pose against time
// (dashed: the ground truth, dotted: the executed pose, when known; the paper's figures 5-6), the
// tool-surface distance (figure 7), and the cycle time and frame-to-pose latency. Live, it shows a
// sliding window of the last 30 s, redrawn at most ten times a second; a replayed session shows its
// whole time span, with a time slider that moves the replayed pose.
#pragma once

#include "devices/session_recorder.h"
#include "engine/pose.h"

#include <QWidget>

#include <deque>
#include <optional>
#include <vector>

class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QPushButton;
class QSlider;
class QTimer;
class QValueAxis;

namespace bath {

class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PlotsPanel(QWidget* parent = nullptr);
  ~PlotsPanel() override;

  static constexpr double kWindow_s = 30.0;

  // Live cycles from the recorder, oldest first. Kept (bounded to the window) while replaying.
  void appendLive(const std::vector<RecordedCycle>& cycles);
  // Shows a recorded session's whole span and offers the time slider; `title` names it.
  void showSession(const QString& title, std::vector<SessionSample> samples);
  // Back to the live window.
  void showLive();
  bool replaying() const { return replaying_; }

  // Points currently drawn (for tests): the reference roll series, and all series summed.
  int referencePointCount() const;
  int totalPointCount() const;
  // The timing chart's points, and whether it is shown (a session of schema 1 has no timing).
  int timingPointCount() const;
  bool timingShown() const;
  QSlider* replaySlider() const { return slider_; }

 signals:
  // The pose at the slider's time (reference, then executed); nullopt where the sample has none.
  void replayPose(const std::optional<Pose>& reference, const std::optional<Pose>& executed);
  void replayingChanged(bool replaying);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();
  QString liveText() const;
  struct Point {
    double t_s;
    double roll_deg, pitch_deg, yaw_deg;          // reference; NaN = none
    double t_roll_deg, t_pitch_deg, t_yaw_deg;    // truth
    double e_roll_deg, e_pitch_deg, e_yaw_deg;    // executed
    double distance_cm;
    double cycle_ms, latency_ms;
  };
  static Point pointOf(const SessionSample& s, double t_s);
  void redraw();
  void fill(const std::deque<Point>& points, double t0, double t1);
  void onSlider(int value);

  QChart* angles_ = nullptr;
  QChart* distance_ = nullptr;
  QChart* timing_ = nullptr;
  QChartView* timing_view_ = nullptr;
  QValueAxis* angles_x_ = nullptr;
  QValueAxis* angles_y_ = nullptr;
  QValueAxis* distance_x_ = nullptr;
  QValueAxis* distance_y_ = nullptr;
  QValueAxis* timing_x_ = nullptr;
  QValueAxis* timing_y_ = nullptr;
  QLineSeries* angle_series_[9] = {};  // roll, pitch, yaw x reference, truth, executed
  QLineSeries* distance_series_ = nullptr;
  QLineSeries* cycle_series_ = nullptr;
  QLineSeries* latency_series_ = nullptr;
  QLineSeries* cursors_[2] = {};  // the slider's time in the angle and distance charts
  QLabel* mode_label_ = nullptr;
  QLabel* styles_label_ = nullptr;
  QLabel* timing_note_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* slider_label_ = nullptr;
  QPushButton* live_button_ = nullptr;
  QTimer* redraw_timer_ = nullptr;

  std::deque<Point> live_;
  double live_origin_s_ = -1.0;  // clock of the first live cycle: live time axis starts at 0
  double last_live_t_s_ = -1e9;  // time of the last kept live point (they are thinned to 25 Hz)
  bool live_dirty_ = false;

  bool replaying_ = false;
  std::vector<SessionSample> session_;
  std::deque<Point> replay_points_;
};

}  // namespace bath
