// Turns the carer's routine document into the engine's path and obstacles, and previews in canonical
// space the motion the controller will make around the sensitive areas.
#pragma once

#include "engine/canonical_path.h"
#include "engine/obstacle.h"
#include "widgets/routine_document.h"

#include <QString>
#include <QVector>

#include <optional>
#include <vector>

namespace bath {

// Safety margin around every sensitive area, canonical units (about 2 cm on a 50 cm back).
inline constexpr double kSensitiveAreaMargin = 0.04;

// The washing path: a library path, or the carer's drawing learned as a movement primitive and replayed
// smoothly. nullopt and *error (for a person) when there is none.
std::optional<CanonicalPath> routinePath(const RoutineDocument& routine, QString* error);

// The carer's drawing smoothed by learning it as a discrete movement primitive.
std::optional<CanonicalPath> learnDrawnPath(const QVector<QPointF>& points, const QVector<double>& times_s,
                                            QString* error);

std::vector<Obstacle> routineObstacles(const RoutineDocument& routine);

// q(t) of the whole routine (one pass) planned around the sensitive areas, or empty with *error.
QVector<QPointF> plannedMotion(const RoutineDocument& routine, const CanonicalPath& path, QString* error);

QVector<QPointF> toQPoints(const std::vector<Eigen::Vector2d>& points);

}  // namespace bath
