// A carer's washing routine as the GUI edits it: region, path, sensitive areas, speed, repetitions.
// Saved as JSON with a schema version; older versions are migrated, newer ones refused.
#pragma once

#include <QJsonObject>
#include <QPointF>
#include <QMap>
#include <QRect>
#include <QString>
#include <QVector>

#include <optional>

namespace bath {

// An injured or sensitive area in canonical space [0,1]^2, to be kept away from.
struct SensitiveArea {
  QPointF centre;
  double radius_x = 0.1;  // a disk has radius_x == radius_y
  double radius_y = 0.1;
  double angle_rad = 0.0;  // rotation of an ellipse's x radius from the canonical x axis

  bool isDisk() const { return radius_x == radius_y; }
  bool operator==(const SensitiveArea&) const = default;
};

struct RoutineDocument {
  static constexpr int kSchemaVersion = 2;
  static constexpr double kMinSpeed_cm_s = 1.0;
  static constexpr double kMaxSpeed_cm_s = 10.0;  // the engine's surface-speed cap is 10 cm/s
  static constexpr int kMaxRepetitions = 20;

  QString region_preset = QStringLiteral("back");  // back, left-upper-arm, …, custom
  QRect region_rect;                               // image rectangle chosen by the carer; empty = automatic
  QString path_name = QStringLiteral("sinusoid");  // a library path, or "custom" for a drawing
  // The library path's parameters from the file ("rows", "margin", ...; `plan --help` lists them):
  // kept and saved as read, cleared when the carer chooses another path. Empty = the defaults.
  QMap<QString, double> path_params;
  QVector<QPointF> drawn_points;                   // canonical points of a carer's drawing
  QVector<double> drawn_times_s;                   // when each drawn point was made
  QVector<SensitiveArea> sensitive_areas;
  double speed_cm_s = 5.0;
  int repetitions = 1;

  bool operator==(const RoutineDocument&) const = default;
};

// A whole wash as the GUI edits it: the steps in order (each a RoutineDocument) and how far from
// the skin the tool moves between them. Saved as schema version 3 (docs/routine-file.md); a file
// of version 1 or 2 opens as one step.
struct WashDocument {
  static constexpr int kSchemaVersion = 3;
  static constexpr int kMaxSteps = 32;  // WashPlan::kMaxSteps
  static constexpr double kDefaultTransferDistance_m = 0.30;

  QVector<RoutineDocument> steps{RoutineDocument{}};
  double transfer_distance_m = kDefaultTransferDistance_m;

  bool operator==(const WashDocument&) const = default;
};

QJsonObject washToJson(const WashDocument& wash);
// Reads any schema version up to WashDocument::kSchemaVersion; a problem in a step names it.
std::optional<WashDocument> washFromJson(const QJsonObject& json, QString* error);
bool saveWashFile(const WashDocument& wash, const QString& path, QString* error);
std::optional<WashDocument> loadWashFile(const QString& path, QString* error);

QJsonObject routineToJson(const RoutineDocument& routine);
// Reads any schema version up to kSchemaVersion; *error says why not, for a person.
std::optional<RoutineDocument> routineFromJson(const QJsonObject& json, QString* error);

// Writes atomically (QSaveFile): a failed save leaves the previous file untouched.
bool saveRoutineFile(const RoutineDocument& routine, const QString& path, QString* error);
std::optional<RoutineDocument> loadRoutineFile(const QString& path, QString* error);

}  // namespace bath
