#include "widgets/routine_preview.h"

#include "engine/path_library.h"
#include "engine/path_timing.h"
#include "engine/routine.h"
#include "engine/routine_planner.h"

#include <QCoreApplication>

#include <map>
#include <string>

namespace bath {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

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
  // The engine learns it (the CLI reads the same drawings from routine files); only the words differ.
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(static_cast<std::size_t>(points.size()));
  for (const QPointF& p : points) pts.emplace_back(p.x(), p.y());
  const std::vector<double> ts(times_s.begin(), times_s.end());
  std::string why;
  auto path = bath::learnDrawnPath(pts, ts, &why);
  if (!path && error) {
    static const std::string learned = "the drawing could not be learned: ", used = "the drawing could not be used: ";
    if (why.rfind(learned, 0) == 0)
      *error = tr("The drawing could not be learned: %1").arg(QString::fromStdString(why.substr(learned.size())));
    else if (why.rfind(used, 0) == 0)
      *error = tr("The drawing could not be used: %1").arg(QString::fromStdString(why.substr(used.size())));
    else
      *error = tr("The drawing could not be learned: %1").arg(QString::fromStdString(why));
  }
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
  if (!routine.path_params.isEmpty()) {
    std::map<std::string, double> values;
    for (auto it = routine.path_params.cbegin(); it != routine.path_params.cend(); ++it) values[it.key().toStdString()] = it.value();
    auto path = makeLibraryPath(routine.path_name.toStdString(), values, &why);
    if (!path && error) *error = tr("The washing path's settings do not fit it: %1").arg(QString::fromStdString(why));
    return path;
  }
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
