#include "widgets/routine_document.h"

#include <QCoreApplication>
#include <QLocale>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <cmath>

namespace bath {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("bath", text); }

QJsonArray pointsToJson(const QVector<QPointF>& points) {
  QJsonArray array;
  for (const QPointF& p : points) array.append(QJsonArray{p.x(), p.y()});
  return array;
}

bool inUnitSquare(const QPointF& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && p.x() >= 0.0 && p.x() <= 1.0 && p.y() >= 0.0 &&
         p.y() <= 1.0;
}

}  // namespace

QJsonObject routineToJson(const RoutineDocument& routine) {
  QJsonObject json;
  json[QStringLiteral("format")] = QStringLiteral("bathassist-routine");
  json[QStringLiteral("schema_version")] = RoutineDocument::kSchemaVersion;
  QJsonObject region;
  region[QStringLiteral("preset")] = routine.region_preset;
  if (!routine.region_rect.isEmpty()) {
    const QRect& r = routine.region_rect;
    region[QStringLiteral("rect")] = QJsonArray{r.left(), r.top(), r.right(), r.bottom()};
  }
  json[QStringLiteral("region")] = region;
  QJsonObject path;
  path[QStringLiteral("name")] = routine.path_name;
  if (!routine.path_params.isEmpty()) {
    QJsonObject params;
    for (auto it = routine.path_params.cbegin(); it != routine.path_params.cend(); ++it) params[it.key()] = it.value();
    path[QStringLiteral("params")] = params;
  }
  if (!routine.drawn_points.isEmpty()) {
    path[QStringLiteral("drawn_points")] = pointsToJson(routine.drawn_points);
    QJsonArray times;
    for (double t : routine.drawn_times_s) times.append(t);
    path[QStringLiteral("drawn_times_s")] = times;
  }
  json[QStringLiteral("path")] = path;
  QJsonArray areas;
  for (const SensitiveArea& a : routine.sensitive_areas) {
    areas.append(QJsonObject{{QStringLiteral("centre"), QJsonArray{a.centre.x(), a.centre.y()}},
                             {QStringLiteral("radius_x"), a.radius_x},
                             {QStringLiteral("radius_y"), a.radius_y},
                             {QStringLiteral("angle_rad"), a.angle_rad}});
  }
  json[QStringLiteral("sensitive_areas")] = areas;
  json[QStringLiteral("speed_cm_s")] = routine.speed_cm_s;
  json[QStringLiteral("repetitions")] = routine.repetitions;
  return json;
}

namespace {

// One routine (or one step of a wash) in the layout of schema `version` (1: flat; 2 and the steps of 3).
std::optional<RoutineDocument> routineBody(const QJsonObject& json, int version, QString* error) {
  auto fail = [error](const QString& why) -> std::optional<RoutineDocument> {
    if (error) *error = why;
    return std::nullopt;
  };
  RoutineDocument r;
  if (version == 1) {
    // Version 1 is flat, with the speed in metres per second and no sensitive areas.
    r.path_name = json.value(QStringLiteral("path")).toString(r.path_name);
    r.region_preset = json.value(QStringLiteral("region")).toString(r.region_preset);
    if (json.contains(QStringLiteral("speed_m_s"))) r.speed_cm_s = json.value(QStringLiteral("speed_m_s")).toDouble() * 100.0;
    r.repetitions = json.value(QStringLiteral("repetitions")).toInt(r.repetitions);
  } else {
    const QJsonObject region = json.value(QStringLiteral("region")).toObject();
    r.region_preset = region.value(QStringLiteral("preset")).toString(r.region_preset);
    const QJsonArray rect = region.value(QStringLiteral("rect")).toArray();
    if (rect.size() == 4)
      r.region_rect = QRect(QPoint(rect[0].toInt(), rect[1].toInt()), QPoint(rect[2].toInt(), rect[3].toInt()));
    const QJsonObject path = json.value(QStringLiteral("path")).toObject();
    r.path_name = path.value(QStringLiteral("name")).toString(r.path_name);
    const QJsonObject params = path.value(QStringLiteral("params")).toObject();
    for (auto it = params.constBegin(); it != params.constEnd(); ++it) {
      if (!it.value().isDouble() || !std::isfinite(it.value().toDouble()))
        return fail(tr("The washing path's setting \"%1\" is not a number.").arg(it.key()));
      r.path_params.insert(it.key(), it.value().toDouble());
    }
    for (const QJsonValue& v : path.value(QStringLiteral("drawn_points")).toArray()) {
      const QJsonArray p = v.toArray();
      const QPointF point(p.at(0).toDouble(NAN), p.at(1).toDouble(NAN));
      if (p.size() != 2 || !inUnitSquare(point)) return fail(tr("The drawn path has a point outside the square."));
      r.drawn_points.append(point);
    }
    for (const QJsonValue& v : path.value(QStringLiteral("drawn_times_s")).toArray()) r.drawn_times_s.append(v.toDouble());
    if (r.drawn_times_s.size() != r.drawn_points.size()) return fail(tr("The drawn path's timing is incomplete."));
    for (const QJsonValue& v : json.value(QStringLiteral("sensitive_areas")).toArray()) {
      const QJsonObject o = v.toObject();
      const QJsonArray c = o.value(QStringLiteral("centre")).toArray();
      SensitiveArea a;
      a.centre = QPointF(c.at(0).toDouble(NAN), c.at(1).toDouble(NAN));
      a.radius_x = o.value(QStringLiteral("radius_x")).toDouble(NAN);
      a.radius_y = o.value(QStringLiteral("radius_y")).toDouble(a.radius_x);
      a.angle_rad = o.value(QStringLiteral("angle_rad")).toDouble(0.0);
      if (!inUnitSquare(a.centre) || !(a.radius_x > 0.0 && a.radius_x < 1.0) || !(a.radius_y > 0.0 && a.radius_y < 1.0) ||
          !std::isfinite(a.angle_rad))
        return fail(tr("A sensitive area in the file is not inside the square."));
      r.sensitive_areas.append(a);
    }
    r.speed_cm_s = json.value(QStringLiteral("speed_cm_s")).toDouble(r.speed_cm_s);
    r.repetitions = json.value(QStringLiteral("repetitions")).toInt(r.repetitions);
  }
  if (!(r.speed_cm_s >= RoutineDocument::kMinSpeed_cm_s && r.speed_cm_s <= RoutineDocument::kMaxSpeed_cm_s))
    return fail(tr("The speed in the file (%1 cm/s) is outside the safe range of %2 to %3 cm/s.")
                    .arg(QLocale().toString(r.speed_cm_s), QLocale().toString(RoutineDocument::kMinSpeed_cm_s),
                         QLocale().toString(RoutineDocument::kMaxSpeed_cm_s)));
  if (r.repetitions < 1 || r.repetitions > RoutineDocument::kMaxRepetitions)
    return fail(tr("The number of repetitions in the file (%1) must be between 1 and %2.")
                    .arg(r.repetitions)
                    .arg(RoutineDocument::kMaxRepetitions));
  if (r.path_name.isEmpty()) return fail(tr("The file names no washing path."));
  return r;
}

// The schema version of a routine file, 1 for the flat command-line file, or -1.
int schemaVersion(const QJsonObject& json) {
  int version = json.value(QStringLiteral("schema_version")).toInt(-1);
  // The command line's flat routine file (bathassist-cli run --routine) is version 1.
  if (version < 0 && json.value(QStringLiteral("path")).isString()) version = 1;
  return version;
}

QString newerText(int version) {
  return tr("This routine was saved by a newer version of Bath assistant (format %1; this version reads "
            "up to %2). Please update the program to open it.")
      .arg(version)
      .arg(WashDocument::kSchemaVersion);
}

}  // namespace

std::optional<RoutineDocument> routineFromJson(const QJsonObject& json, QString* error) {
  const int version = schemaVersion(json);
  if (version < 1) {
    if (error) *error = tr("This is not a washing routine file (no schema version).");
    return std::nullopt;
  }
  if (version > RoutineDocument::kSchemaVersion) {
    if (error) *error = newerText(version);
    return std::nullopt;
  }
  return routineBody(json, version, error);
}

QJsonObject washToJson(const WashDocument& wash) {
  QJsonObject json;
  json[QStringLiteral("format")] = QStringLiteral("bathassist-routine");
  json[QStringLiteral("schema_version")] = WashDocument::kSchemaVersion;
  json[QStringLiteral("transfer_distance_m")] = wash.transfer_distance_m;
  QJsonArray steps;
  for (const RoutineDocument& step : wash.steps) {
    QJsonObject body = routineToJson(step);
    body.remove(QStringLiteral("format"));
    body.remove(QStringLiteral("schema_version"));
    steps.append(body);
  }
  json[QStringLiteral("steps")] = steps;
  return json;
}

std::optional<WashDocument> washFromJson(const QJsonObject& json, QString* error) {
  const int version = schemaVersion(json);
  if (version > WashDocument::kSchemaVersion) {
    if (error) *error = newerText(version);
    return std::nullopt;
  }
  WashDocument wash;
  if (version < WashDocument::kSchemaVersion) {
    auto one = routineFromJson(json, error);
    if (!one) return std::nullopt;
    wash.steps = {*one};
    return wash;
  }
  const QJsonArray steps = json.value(QStringLiteral("steps")).toArray();
  if (steps.isEmpty() || steps.size() > WashDocument::kMaxSteps) {
    if (error) *error = tr("The file has no washing steps, or more than %1.").arg(WashDocument::kMaxSteps);
    return std::nullopt;
  }
  wash.transfer_distance_m = json.value(QStringLiteral("transfer_distance_m")).toDouble(wash.transfer_distance_m);
  if (!(wash.transfer_distance_m > 0.0 && wash.transfer_distance_m <= 1.0)) {
    if (error) *error = tr("The distance from the skin between steps must be more than 0 and at most 1 m.");
    return std::nullopt;
  }
  wash.steps.clear();
  for (int i = 0; i < steps.size(); ++i) {
    QString why;
    auto step = steps[i].isObject() ? routineBody(steps[i].toObject(), 2, &why) : std::nullopt;
    if (!step) {
      if (error) *error = tr("Step %1: %2").arg(i + 1).arg(why.isEmpty() ? tr("not a washing step.") : why);
      return std::nullopt;
    }
    wash.steps.append(*step);
  }
  return wash;
}

namespace {

bool saveJson(const QJsonObject& json, const QString& path, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = tr("Could not save to %1: %2").arg(path, file.errorString());
    return false;
  }
  const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    if (error) *error = tr("Could not save to %1: %2").arg(path, file.errorString());
    file.cancelWriting();
    return false;
  }
  return true;
}

std::optional<QJsonObject> loadJson(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    if (error) *error = tr("Could not open %1: %2").arg(path, file.errorString());
    return std::nullopt;
  }
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
  if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
    if (error) *error = tr("%1 is not a readable routine file (%2).").arg(path, parse.errorString());
    return std::nullopt;
  }
  return doc.object();
}

}  // namespace

bool saveRoutineFile(const RoutineDocument& routine, const QString& path, QString* error) {
  return saveJson(routineToJson(routine), path, error);
}

bool saveWashFile(const WashDocument& wash, const QString& path, QString* error) {
  return saveJson(washToJson(wash), path, error);
}

std::optional<RoutineDocument> loadRoutineFile(const QString& path, QString* error) {
  const auto json = loadJson(path, error);
  if (!json) return std::nullopt;
  QString why;
  auto routine = routineFromJson(*json, &why);
  if (!routine && error) *error = tr("%1: %2").arg(path, why);
  return routine;
}

std::optional<WashDocument> loadWashFile(const QString& path, QString* error) {
  const auto json = loadJson(path, error);
  if (!json) return std::nullopt;
  QString why;
  auto wash = washFromJson(*json, &why);
  if (!wash && error) *error = tr("%1: %2").arg(path, why);
  return wash;
}

}  // namespace bath
