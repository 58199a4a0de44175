#include "widgets/plots_panel.h"

#include "devices/session_export.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QEvent>
#include <QFont>
#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLocale>
#include <QLineSeries>
#include <QPen>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bath {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kLiveStep_s = 0.04;     // live points are kept at 25 Hz
constexpr int kRedraw_ms = 100;          // at most ten redraws a second
constexpr std::size_t kMaxReplayPoints = 3000;  // per series; a longer session is thinned evenly
const double kNaN = std::nan("");

// The texts are set by PlotsPanel::retranslate().
QChart* makeChart(QValueAxis** x, QValueAxis** y) {
  auto* chart = new QChart();
  chart->setMargins(QMargins(4, 4, 4, 4));
  // No white frame around each chart: the dock's height goes to the plot areas.
  chart->layout()->setContentsMargins(0, 0, 0, 0);
  chart->setBackgroundRoundness(0);
  chart->legend()->setAlignment(Qt::AlignBottom);
  QFont small = chart->legend()->font();
  small.setPointSizeF(small.pointSizeF() * 0.8);
  chart->legend()->setFont(small);
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setLocalizeNumbers(true);  // decimal commas in German and Italian (the locale is set per redraw)
  QFont title = chart->titleFont();
  title.setBold(true);
  chart->setTitleFont(title);
  *x = new QValueAxis(chart);
  (*x)->setLabelFormat(QStringLiteral("%.0f"));
  // Ticks at round seconds, set with the range (fill()): never more than a 420 px chart can label.
  (*x)->setTickType(QValueAxis::TicksDynamic);
  *y = new QValueAxis(chart);
  (*y)->setLabelFormat(QStringLiteral("%.1f"));
  (*y)->setTickCount(5);
  for (QValueAxis* axis : {*x, *y}) axis->setTitleVisible(false);
  chart->addAxis(*x, Qt::AlignBottom);
  chart->addAxis(*y, Qt::AlignLeft);
  return chart;
}

QLineSeries* addSeries(QChart* chart, QValueAxis* x, QValueAxis* y, const QColor& colour, Qt::PenStyle style) {
  auto* s = new QLineSeries(chart);
  QPen pen(colour);
  pen.setWidthF(style == Qt::SolidLine ? 1.6 : 1.2);
  pen.setStyle(style);
  s->setPen(pen);
  s->setUseOpenGL(false);
  chart->addSeries(s);
  s->attachAxis(x);
  s->attachAxis(y);
  return s;
}

// A round tick interval (1, 2 or 5 times a power of ten) giving at most `max_ticks` intervals over `span`.
double niceInterval(double span, int max_ticks) {
  const double raw = std::max(span, 1e-9) / std::max(1, max_ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

// The unit is in every tick label ("10 s", "2.5°"), not in an axis title: a chart 420 px wide and
// 150 px tall has no room for a vertical title, and QtCharts cuts what does not fit.
void setTimeRange(QValueAxis* axis, double t0, double t1) {
  axis->setRange(t0, t1);
  const double step = niceInterval(t1 - t0, 4);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(step);
  axis->setLabelFormat(step < 1.0 ? QStringLiteral("%.1f s") : QStringLiteral("%.0f s"));
}

// Axis range of the finite values, padded; a flat or empty series still gets a readable span.
void fitY(QValueAxis* axis, double lo, double hi, double min_span, const QString& unit) {
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = min_span;
  }
  const double mid = 0.5 * (lo + hi);
  const double half = std::max(0.5 * (hi - lo) * 1.1, 0.5 * min_span);
  axis->setRange(mid - half, mid + half);
  // Four intervals: one decimal only where the span needs it.
  axis->setLabelFormat((2.0 * half / 4.0 < 2.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f")) + unit);
}

}  // namespace

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plotsPanel"));
  setMinimumWidth(420);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

  auto* top = new QHBoxLayout();
  mode_label_ = new QLabel(this);
  mode_label_->setObjectName(QStringLiteral("plotsMode"));
  top->addWidget(mode_label_, 1);
  live_button_ = new QPushButton(this);
  live_button_->setObjectName(QStringLiteral("plotsLiveButton"));
  connect(live_button_, &QPushButton::clicked, this, &PlotsPanel::showLive);
  top->addWidget(live_button_);
  layout->addLayout(top);
  // The line styles of the orientation chart (its legend names only the three angles).
  styles_label_ = new QLabel(this);
  styles_label_->setObjectName(QStringLiteral("plotsStyles"));
  styles_label_->setWordWrap(true);
  layout->addWidget(styles_label_);

  angles_ = makeChart(&angles_x_, &angles_y_);
  const QColor colours[3] = {QColor(0xc6, 0x28, 0x28), QColor(0x2e, 0x7d, 0x32), QColor(0x15, 0x65, 0xc0)};
  for (int k = 0; k < 3; ++k) {
    angle_series_[k] = addSeries(angles_, angles_x_, angles_y_, colours[k], Qt::SolidLine);
    angle_series_[3 + k] = addSeries(angles_, angles_x_, angles_y_, colours[k], Qt::DashLine);
    angle_series_[6 + k] = addSeries(angles_, angles_x_, angles_y_, colours[k].darker(150), Qt::DotLine);
    // The legend names the three angles; line styles are in the title.
    for (int j : {3 + k, 6 + k})
      for (QLegendMarker* m : angles_->legend()->markers(angle_series_[j])) m->setVisible(false);
  }
  distance_ = makeChart(&distance_x_, &distance_y_);
  distance_series_ = addSeries(distance_, distance_x_, distance_y_, QColor(0x6a, 0x1b, 0x9a), Qt::SolidLine);
  distance_->legend()->hide();  // one line: the title says what it is
  // The smaller charts label three ticks: five do not fit their height.
  distance_y_->setTickCount(3);
  timing_ = makeChart(&timing_x_, &timing_y_);
  cycle_series_ = addSeries(timing_, timing_x_, timing_y_, QColor(0x37, 0x47, 0x4f), Qt::SolidLine);
  latency_series_ = addSeries(timing_, timing_x_, timing_y_, QColor(0xef, 0x6c, 0x00), Qt::SolidLine);
  timing_y_->setTickCount(3);
  QChart* cursor_charts[2] = {angles_, distance_};
  QValueAxis* cursor_axes[2][2] = {{angles_x_, angles_y_}, {distance_x_, distance_y_}};
  for (int i = 0; i < 2; ++i) {
    cursors_[i] = addSeries(cursor_charts[i], cursor_axes[i][0], cursor_axes[i][1], Qt::black, Qt::SolidLine);
    for (QLegendMarker* m : cursor_charts[i]->legend()->markers(cursors_[i])) m->setVisible(false);
  }

  for (QChart* chart : {angles_, distance_, timing_}) {
    auto* view = new QChartView(chart, this);
    view->setRenderHint(QPainter::Antialiasing);
    // Small enough for both docks, tabbed, under a 1280×800 screen's title bar, menu and bottom bar.
    view->setMinimumHeight(chart == angles_ ? 160 : 120);
    layout->addWidget(view, chart == angles_ ? 4 : 3);
    if (chart == timing_) timing_view_ = view;
  }
  timing_note_ = new QLabel(this);
  timing_note_->setWordWrap(true);
  timing_note_->hide();
  layout->addWidget(timing_note_);

  auto* replay_row = new QHBoxLayout();
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("replaySlider"));
  connect(slider_, &QSlider::valueChanged, this, &PlotsPanel::onSlider);
  slider_label_ = new QLabel(this);
  slider_label_->setMinimumWidth(110);
  replay_row->addWidget(slider_, 1);
  replay_row->addWidget(slider_label_);
  layout->addLayout(replay_row);

  redraw_timer_ = new QTimer(this);
  redraw_timer_->setInterval(kRedraw_ms);
  connect(redraw_timer_, &QTimer::timeout, this, [this] {
    if (!replaying_ && live_dirty_) redraw();
  });
  redraw_timer_->start();
  retranslate();
  showLive();
}

void PlotsPanel::retranslate() {
  live_button_->setText(tr("Back to live"));
  // Short titles and units on every axis: a 420 px chart shows them whole in every language.
  angles_->setTitle(tr("Tool orientation"));
  styles_label_->setText(tr("Solid: reference. Dashed: ground truth. Dotted: executed."));
  const QString names[3] = {tr("roll"), tr("pitch"), tr("yaw")};
  for (int k = 0; k < 3; ++k) {
    angle_series_[k]->setName(names[k]);
    angle_series_[3 + k]->setName(tr("%1 truth").arg(names[k]));
    angle_series_[6 + k]->setName(tr("%1 executed").arg(names[k]));
  }
  distance_->setTitle(tr("Tool–skin distance"));
  distance_series_->setName(tr("distance"));
  timing_->setTitle(tr("Engine timing"));
  cycle_series_->setName(tr("cycle"));
  latency_series_->setName(tr("frame-to-pose"));
  for (QChart* chart : {angles_, distance_, timing_}) chart->setLocale(QLocale());
  timing_note_->setText(tr("This session was recorded by an older version that did not keep the engine timing."));
  slider_->setAccessibleName(tr("Replay time"));
  if (!replaying_) mode_label_->setText(liveText());
  else if (!session_.empty()) onSlider(slider_->value());  // the "%1 s of %2 s" label
}

QString PlotsPanel::liveText() const { return tr("Live: the last %1 seconds").arg(static_cast<int>(kWindow_s)); }

void PlotsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

PlotsPanel::~PlotsPanel() = default;

PlotsPanel::Point PlotsPanel::pointOf(const SessionSample& s, double t_s) {
  Point p{t_s, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, s.cycle_ms, s.latency_ms};
  const SampleAngles a = sampleAngles(s);
  if (a.reference) {
    p.roll_deg = a.reference->roll_rad * kDeg;
    p.pitch_deg = a.reference->pitch_rad * kDeg;
    p.yaw_deg = a.reference->yaw_rad * kDeg;
  }
  if (a.truth) {
    p.t_roll_deg = a.truth->roll_rad * kDeg;
    p.t_pitch_deg = a.truth->pitch_rad * kDeg;
    p.t_yaw_deg = a.truth->yaw_rad * kDeg;
  }
  if (a.executed) {
    p.e_roll_deg = a.executed->roll_rad * kDeg;
    p.e_pitch_deg = a.executed->pitch_rad * kDeg;
    p.e_yaw_deg = a.executed->yaw_rad * kDeg;
  }
  p.distance_cm = std::isfinite(s.distance_m) ? s.distance_m * 100.0 : kNaN;
  return p;
}

void PlotsPanel::appendLive(const std::vector<RecordedCycle>& cycles) {
  for (const RecordedCycle& c : cycles) {
    // The plots begin with the first wash: the idle arm's pose before it is no data to read.
    if (live_origin_s_ < 0.0 && !c.sample.reference) continue;
    if (live_origin_s_ < 0.0) live_origin_s_ = c.clock_s;
    const double t = c.clock_s - live_origin_s_;
    // Thin to 25 Hz, but keep every latency figure (it only exists on cycles with a new frame).
    if (t - last_live_t_s_ < kLiveStep_s && !std::isfinite(c.sample.latency_ms)) continue;
    last_live_t_s_ = t;
    live_.push_back(pointOf(c.sample, t));
    live_dirty_ = true;
  }
  if (!live_.empty()) {
    const double oldest = live_.back().t_s - kWindow_s;
    while (!live_.empty() && live_.front().t_s < oldest) live_.pop_front();
  }
}

void PlotsPanel::showLive() {
  replaying_ = false;
  session_.clear();
  replay_points_.clear();
  mode_label_->setText(liveText());
  live_button_->setVisible(false);
  slider_->setVisible(false);
  slider_label_->setVisible(false);
  timing_view_->setVisible(true);
  timing_note_->setVisible(false);
  for (QLineSeries* c : cursors_) c->clear();
  redraw();
  emit replayingChanged(false);
}

void PlotsPanel::showSession(const QString& title, std::vector<SessionSample> samples) {
  replaying_ = true;
  session_ = std::move(samples);
  replay_points_.clear();
  const std::size_t stride = std::max<std::size_t>(1, (session_.size() + kMaxReplayPoints - 1) / kMaxReplayPoints);
  // Thinned evenly, but a cycle with a frame-to-pose figure is kept: latency exists only on them.
  bool timed = false;
  std::size_t last_kept = 0;
  for (std::size_t i = 0; i < session_.size(); ++i) {
    const SessionSample& s = session_[i];
    timed = timed || std::isfinite(s.cycle_ms);
    const bool on_stride = i % stride == 0;
    if (!on_stride && !(std::isfinite(s.latency_ms) && i - last_kept >= stride / 2)) continue;
    replay_points_.push_back(pointOf(s, s.t_s));
    last_kept = i;
  }
  mode_label_->setText(title);
  live_button_->setVisible(true);
  slider_->setVisible(true);
  slider_label_->setVisible(true);
  timing_view_->setVisible(timed);
  timing_note_->setVisible(!timed);
  slider_->blockSignals(true);
  slider_->setRange(0, std::max(0, static_cast<int>(session_.size()) - 1));
  slider_->setValue(0);
  slider_->blockSignals(false);
  redraw();
  emit replayingChanged(true);
  onSlider(0);
}

void PlotsPanel::onSlider(int value) {
  if (!replaying_ || session_.empty()) return;
  const SessionSample& s = session_[static_cast<std::size_t>(std::clamp(value, 0, static_cast<int>(session_.size()) - 1))];
  const QLocale locale;
  slider_label_->setText(tr("%1 s of %2 s").arg(locale.toString(s.t_s, 'f', 1), locale.toString(session_.back().t_s, 'f', 1)));
  QValueAxis* ys[2] = {angles_y_, distance_y_};
  for (int i = 0; i < 2; ++i) cursors_[i]->replace(QList<QPointF>{{s.t_s, ys[i]->min()}, {s.t_s, ys[i]->max()}});
  emit replayPose(s.reference, s.executed);
}

void PlotsPanel::redraw() {
  live_dirty_ = false;
  if (replaying_) {
    const double t0 = replay_points_.empty() ? 0.0 : replay_points_.front().t_s;
    const double t1 = replay_points_.empty() ? 1.0 : replay_points_.back().t_s;
    fill(replay_points_, t0, std::max(t1, t0 + 1.0));
  } else {
    const double t1 = live_.empty() ? kWindow_s : std::max(kWindow_s, live_.back().t_s);
    fill(live_, t1 - kWindow_s, t1);
  }
}

void PlotsPanel::fill(const std::deque<Point>& points, double t0, double t1) {
  QList<QPointF> angle[9], distance, cycle, latency;
  double a_lo = 1e300, a_hi = -1e300, d_lo = 1e300, d_hi = -1e300, m_hi = 0.0;
  for (const Point& p : points) {
    const double v[9] = {p.roll_deg,   p.pitch_deg,   p.yaw_deg,   p.t_roll_deg, p.t_pitch_deg,
                         p.t_yaw_deg,  p.e_roll_deg,  p.e_pitch_deg, p.e_yaw_deg};
    for (int k = 0; k < 9; ++k) {
      if (!std::isfinite(v[k])) continue;
      angle[k].append({p.t_s, v[k]});
      a_lo = std::min(a_lo, v[k]);
      a_hi = std::max(a_hi, v[k]);
    }
    if (std::isfinite(p.distance_cm)) {
      distance.append({p.t_s, p.distance_cm});
      d_lo = std::min(d_lo, p.distance_cm);
      d_hi = std::max(d_hi, p.distance_cm);
    }
    if (std::isfinite(p.cycle_ms)) {
      cycle.append({p.t_s, p.cycle_ms});
      m_hi = std::max(m_hi, p.cycle_ms);
    }
    if (std::isfinite(p.latency_ms)) {
      latency.append({p.t_s, p.latency_ms});
      m_hi = std::max(m_hi, p.latency_ms);
    }
  }
  for (int k = 0; k < 9; ++k) angle_series_[k]->replace(angle[k]);
  distance_series_->replace(distance);
  cycle_series_->replace(cycle);
  latency_series_->replace(latency);
  for (QValueAxis* x : {angles_x_, distance_x_, timing_x_}) setTimeRange(x, t0, t1);
  fitY(angles_y_, a_lo, a_hi, 5.0, QStringLiteral("°"));
  fitY(distance_y_, d_lo, d_hi, 1.0, QStringLiteral(" cm"));
  timing_y_->setRange(0.0, std::max(1.0, m_hi * 1.15));
  timing_y_->setLabelFormat((m_hi * 1.15 / 4.0 < 2.0 ? QStringLiteral("%.1f") : QStringLiteral("%.0f")) + QStringLiteral(" ms"));
}

int PlotsPanel::referencePointCount() const { return static_cast<int>(angle_series_[0]->count()); }

int PlotsPanel::timingPointCount() const { return cycle_series_->count() + latency_series_->count(); }

bool PlotsPanel::timingShown() const { return !timing_view_->isHidden(); }

int PlotsPanel::totalPointCount() const {
  int n = distance_series_->count() + cycle_series_->count() + latency_series_->count();
  for (QLineSeries* s : angle_series_) n += static_cast<int>(s->count());
  return n;
}

}  // namespace bath
