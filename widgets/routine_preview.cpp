#include "widgets/routine_preview.h"

#include "engine/dmp_discrete.h"
#include "engine/path_library.h"
#include "engine/path_timing.h"
#include "engine/routine_planner.h"

#include <cmath>
#include <QCoreApplication>

namespace bath {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

constexpr int kDmpBasisFunctions = 40;
constexpr double kPreviewStep_s = 0.02;
constexpr double kPreviewPass_s = 30.0;

}  // namespace

QVector<QPointF> toQPoints(const std::vector<Eigen::Vector2d>& points) {
  QVector<QPointF> out;
  out.reserve(static_cast<int>(points.size()));
  for (const auto& p : points) out.append(QPointF(p.x(), p.y()));
  return out;
}

std::optional<CanonicalPath> learnDrawnPath(const QVector<QPointF>& points, const QVector<double>& times_s,
                                            QString* error) {
  if (points.size() < 5 || points.size() != times_s.size()) {
    if (error) *error = tr("The drawing is too short to learn a washing motion from.");
    return std::nullopt;
  }
  std::vector<TimedPoint> demo;
  demo.reserve(static_cast<std::size_t>(points.size()));
  for (int i = 0; i < points.size(); ++i) {
    // Strictly increasing times: points drawn within the same clock tick are spread out a little.
    double t = std::isfinite(times_s[i]) ? times_s[i] : 0.0;
    if (!demo.empty() && t <= demo.back().t_s) t = demo.back().t_s + 1e-3;
    demo.push_back({t, Eigen::Vector2d(points[i].x(), points[i].y())});
  }
  std::string why;
  auto dmp = DiscreteDmp::learnFromDemonstration(demo, kDmpBasisFunctions, &why);
  if (!dmp) {
    if (error) *error = tr("The drawing could not be learned: %1").arg(QString::fromStdString(why));
    return std::nullopt;
  }
  dmp->reset();
  // Only the shape is kept, so the curve is replayed over a fixed 0.5 s (tau scales it exactly):
  // the cost does not grow with how long the drawing took (a file may claim hours).
  const double duration = demo.back().t_s - demo.front().t_s;
  constexpr double kReplay_s = 0.5;
  if (duration > 0.0 && std::isfinite(duration)) dmp->setTau(dmp->tau() * kReplay_s / duration);
  std::vector<Eigen::Vector2d> smooth;
  for (const TimedPoint& p : dmp->rollout(kReplay_s / 200.0, kReplay_s)) smooth.push_back(p.p.cwiseMax(0.0).cwiseMin(1.0));
  auto path = makeCustomPath("custom", smooth, &why);
  if (!path && error) *error = tr("The drawing could not be used: %1").arg(QString::fromStdString(why));
  return path;
}

std::optional<CanonicalPath> routinePath(const RoutineDocument& routine, QString* error) {
  if (routine.path_name == QLatin1String("custom")) {
    if (routine.drawn_points.isEmpty()) {
      if (error) *error = tr("Draw your own path first, or choose one of the paths.");
      return std::nullopt;
    }
    return learnDrawnPath(routine.drawn_points, routine.drawn_times_s, error);
  }
  std::string why;
  auto path = makeLibraryPath(routine.path_name.toStdString(), &why);
  if (!path && error) *error = tr("Unknown washing path: %1").arg(routine.path_name);
  return path;
}

std::vector<Obstacle> routineObstacles(const RoutineDocument& routine) {
  std::vector<Obstacle> out;
  for (const SensitiveArea& a : routine.sensitive_areas) {
    const Eigen::Vector2d c(a.centre.x(), a.centre.y());
    out.push_back(a.isDisk() ? Obstacle::disk(c, a.radius_x, kSensitiveAreaMargin)
                             : Obstacle::ellipse(c, a.radius_x, a.radius_y, a.angle_rad, kSensitiveAreaMargin));
  }
  return out;
}

QVector<QPointF> plannedMotion(const RoutineDocument& routine, const CanonicalPath& path, QString* error) {
  TimingSpec spec;
  spec.pace = PaceMode::DurationPerPass;
  spec.pass_duration_s = kPreviewPass_s;
  spec.repetitions = 1;
  std::string why;
  auto timing = PathTiming::create(path, spec, &why);
  if (!timing) {
    if (error) *error = QString::fromStdString(why);
    return {};
  }
  RoutinePlanner planner(*timing);
  if (!planner.setObstacles(routineObstacles(routine), &why)) {
    if (error) *error = tr("Two sensitive areas are too close together; remove one and draw them as one larger area.");
    return {};
  }
  QVector<QPointF> q;
  PlanSample s = planner.start();
  q.append(QPointF(s.q.x(), s.q.y()));
  const int max_steps = static_cast<int>((kPreviewPass_s + 15.0) / kPreviewStep_s);
  for (int i = 0; i < max_steps && !planner.finished(); ++i) {
    s = planner.step(kPreviewStep_s);
    q.append(QPointF(s.q.x(), s.q.y()));
  }
  return q;
}

}  // namespace bath
