#include "engine/routine.h"

#include "engine/dmp_discrete.h"
#include "engine/navigation_controller.h"
#include "engine/path_library.h"
#include "engine/segmentation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace bath {
namespace {

// As the GUI learns a carer's drawing (widgets/routine_preview.cpp).
constexpr int kDrawnPathBasisFunctions = 40;
// A drawing of a minute at 60 points a second is 3600 points.
constexpr std::size_t kMaxDrawnPoints = 20000;

// A small JSON reader for the two routine formats: objects, arrays, strings, numbers, true, false
// and null. Nesting is limited so that hostile input cannot exhaust the stack.
struct JsonValue {
  enum class Type : int { Null = 0, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonValue> items;   // array elements, or object values (in file order)
  std::vector<std::string> keys;  // object keys, parallel to items

  const JsonValue* find(const std::string& key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &items[i];
    return nullptr;
  }
  bool isNumber() const { return type == Type::Number; }
  bool isString() const { return type == Type::String; }
  bool isArray() const { return type == Type::Array; }
  bool isObject() const { return type == Type::Object; }
};

class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : text_(text) {}

  // One top-level object and nothing after it.
  bool readObject(JsonValue* out, std::string* error) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != '{') return failAt("expected '{'", error);
    if (!readValue(out, 0, error)) return false;
    skipSpace();
    return pos_ == text_.size() || failAt("unexpected text after the object", error);
  }

 private:
  static constexpr int kMaxDepth = 16;

  bool readValue(JsonValue* out, int depth, std::string* error) {
    if (depth > kMaxDepth) return failAt("nested too deeply", error);
    skipSpace();
    if (pos_ >= text_.size()) return failAt("unexpected end of the text", error);
    const char c = text_[pos_];
    if (c == '{') return readObjectBody(out, depth, error);
    if (c == '[') return readArrayBody(out, depth, error);
    if (c == '"') {
      out->type = JsonValue::Type::String;
      return readString(&out->text) || failAt("unterminated string", error);
    }
    if (word("true")) {
      out->type = JsonValue::Type::Bool;
      out->boolean = true;
      return true;
    }
    if (word("false")) {
      out->type = JsonValue::Type::Bool;
      return true;
    }
    if (word("null")) return true;
    out->type = JsonValue::Type::Number;
    return readNumber(&out->number) || failAt("expected a value", error);
  }
  bool readObjectBody(JsonValue* out, int depth, std::string* error) {
    out->type = JsonValue::Type::Object;
    consume('{');
    skipSpace();
    if (consume('}')) return true;
    while (true) {
      skipSpace();
      std::string key;
      if (!readString(&key)) return failAt("expected a quoted key", error);
      if (out->find(key)) return failAt("\"" + key + "\" appears twice", error);
      skipSpace();
      if (!consume(':')) return failAt("expected ':' after \"" + key + "\"", error);
      JsonValue value;
      if (!readValue(&value, depth + 1, error)) return false;
      out->keys.push_back(std::move(key));
      out->items.push_back(std::move(value));
      skipSpace();
      if (consume(',')) continue;
      if (consume('}')) return true;
      return failAt("expected ',' or '}'", error);
    }
  }
  bool readArrayBody(JsonValue* out, int depth, std::string* error) {
    out->type = JsonValue::Type::Array;
    consume('[');
    skipSpace();
    if (consume(']')) return true;
    while (true) {
      JsonValue value;
      if (!readValue(&value, depth + 1, error)) return false;
      out->items.push_back(std::move(value));
      skipSpace();
      if (consume(',')) continue;
      if (consume(']')) return true;
      return failAt("expected ',' or ']'", error);
    }
  }
  bool word(const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (text_.compare(pos_, n, w) != 0) return false;
    pos_ += n;
    return true;
  }
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool readString(std::string* out) {
    if (!consume('"')) return false;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\' && pos_ < text_.size()) {
        const char e = text_[pos_++];
        c = e == 'n' ? '\n' : e == 't' ? '\t' : e;
      }
      out->push_back(c);
    }
    return consume('"');
  }
  bool readNumber(double* out) {
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    *out = std::strtod(begin, &end);
    if (end == begin) return false;
    pos_ += static_cast<std::size_t>(end - begin);
    return true;
  }
  bool failAt(const std::string& message, std::string* error) {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) line += text_[i] == '\n' ? 1 : 0;
    if (error) *error = "line " + std::to_string(line) + ": " + message;
    return false;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

// An optional number; absent leaves *out unchanged.
bool numberField(const JsonValue& object, const std::string& key, double* out, std::string* error) {
  const JsonValue* v = object.find(key);
  if (!v) return true;
  if (!v->isNumber() || !std::isfinite(v->number)) {
    *error = "\"" + key + "\" must be a finite number";
    return false;
  }
  *out = v->number;
  return true;
}

// An optional string; absent leaves *out unchanged.
bool stringField(const JsonValue& object, const std::string& key, std::string* out, std::string* error,
                 const char* what = "a string") {
  const JsonValue* v = object.find(key);
  if (!v) return true;
  if (!v->isString()) {
    *error = "\"" + key + "\" must be " + what;
    return false;
  }
  *out = v->text;
  return true;
}

bool onlyKnownKeys(const JsonValue& object, std::initializer_list<const char*> known, const std::string& where,
                   std::string* error) {
  for (const std::string& key : object.keys) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      *error = where + "unknown key \"" + key + "\"";
      return false;
    }
  }
  return true;
}

// [x, y] with finite numbers.
bool pointFrom(const JsonValue* v, Eigen::Vector2d* out) {
  if (!v || !v->isArray() || v->items.size() != 2 || !v->items[0].isNumber() || !v->items[1].isNumber()) return false;
  *out = Eigen::Vector2d(v->items[0].number, v->items[1].number);
  return out->allFinite();
}

bool insideUnitSquare(const Eigen::Vector2d& p) { return p.minCoeff() >= 0.0 && p.maxCoeff() <= 1.0; }

// Version 1 obstacle object: {"cx","cy","r"} is a disk, {"cx","cy","rx","ry","angle_rad"} an
// ellipse, either with an optional "margin"; canonical units.
bool obstacleFrom(const JsonValue& o, std::size_t index, Obstacle* out, std::string* error) {
  const std::string where = "\"obstacles\"[" + std::to_string(index) + "]";
  if (!o.isObject()) {
    *error = where + ": must be an object such as {\"cx\": 0.5, \"cy\": 0.5, \"r\": 0.1}";
    return false;
  }
  if (!onlyKnownKeys(o, {"cx", "cy", "r", "rx", "ry", "angle_rad", "margin"}, where + ": ", error)) return false;
  std::map<std::string, double> v;
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    if (!o.items[i].isNumber() || !std::isfinite(o.items[i].number)) {
      *error = where + ": \"" + o.keys[i] + "\" must be a finite number";
      return false;
    }
    v[o.keys[i]] = o.items[i].number;
  }
  const auto get = [&](const char* k) { return v.count(k) ? v.at(k) : 0.0; };
  if (!v.count("cx") || !v.count("cy")) {
    *error = where + ": \"cx\" and \"cy\" are required";
    return false;
  }
  const Eigen::Vector2d centre(get("cx"), get("cy"));
  if (v.count("r") && !v.count("rx") && !v.count("ry") && !v.count("angle_rad")) {
    *out = Obstacle::disk(centre, get("r"), get("margin"));
  } else if (!v.count("r") && v.count("rx") && v.count("ry")) {
    *out = Obstacle::ellipse(centre, get("rx"), get("ry"), get("angle_rad"), get("margin"));
  } else {
    *error = where + ": give \"r\" (a disk) or \"rx\" and \"ry\" (an ellipse)";
    return false;
  }
  if (const std::string why = out->validate(); !why.empty()) {
    *error = where + ": " + why;
    return false;
  }
  if (!insideUnitSquare(centre)) {
    *error = where + ": centre lies outside the canonical square [0,1]^2";
    return false;
  }
  return true;
}

// The flat file of `bathassist-cli run --routine` (version 1).
bool routineFromV1(const JsonValue& json, Routine* routine, double* repetitions, std::string* error) {
  if (!onlyKnownKeys(json, {"path", "speed_m_s", "duration_s", "repetitions", "standoff_m", "region", "region_spec",
                            "obstacles"},
                     "", error))
    return false;
  const JsonValue* path = json.find("path");
  if (!path || !path->isString()) {
    *error = "\"path\" (a path library name) is required";
    return false;
  }
  auto r = routineForPath(path->text, error);
  if (!r) return false;
  *routine = std::move(*r);
  if (!numberField(json, "speed_m_s", &routine->speed_m_s, error) ||
      !numberField(json, "duration_s", &routine->duration_s, error) ||
      !numberField(json, "repetitions", repetitions, error) ||
      !numberField(json, "standoff_m", &routine->standoff_m, error) ||
      !stringField(json, "region", &routine->region, error))
    return false;
  std::string spec = routine->region_spec;
  if (!stringField(json, "region_spec", &spec, error, "a string such as \"preset:back\"")) return false;
  std::string spec_error;
  if (!parseRegionSpec(spec, &spec_error)) {
    *error = "\"region_spec\": " + spec_error;
    return false;
  }
  routine->region_spec = spec;
  if (const JsonValue* list = json.find("obstacles")) {
    if (!list->isArray()) {
      *error = "\"obstacles\" must be an array of {\"cx\", \"cy\", \"r\"} objects";
      return false;
    }
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      Obstacle obstacle;
      if (!obstacleFrom(list->items[i], i, &obstacle, error)) return false;
      routine->obstacles.push_back(obstacle);
    }
  }
  return true;
}

// The body region that sets the surface speed cap, for a GUI region preset ("left-upper-arm" -> "arm").
std::string regionOfPreset(const std::string& preset) {
  const auto ends = [&](const std::string& tail) {
    return preset.size() >= tail.size() && preset.compare(preset.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends("arm")) return "arm";
  if (ends("leg")) return "leg";
  return preset;
}

// The GUI's routine document (widgets/routine_document.cpp, schema version 2), or one step of a
// version 3 file (`step` true: also "name", "duration_s", "standoff_m", a region "spec" or "body").
bool routineFromV2(const JsonValue& json, Routine* routine, double* repetitions, std::string* error,
                   bool step = false) {
  if (step ? !onlyKnownKeys(json, {"name", "region", "path", "sensitive_areas", "speed_cm_s", "duration_s", "repetitions",
                                   "standoff_m"},
                            "", error)
           : !onlyKnownKeys(json, {"format", "schema_version", "region", "path", "sensitive_areas", "speed_cm_s",
                                   "repetitions"},
                            "", error))
    return false;
  if (step && (!stringField(json, "name", &routine->step_name, error) ||
               !numberField(json, "duration_s", &routine->duration_s, error) ||
               !numberField(json, "standoff_m", &routine->standoff_m, error)))
    return false;
  std::string preset = "back";
  std::string spec;
  std::string body;
  if (const JsonValue* region = json.find("region")) {
    const bool known = region->isObject() &&
                       (step ? onlyKnownKeys(*region, {"preset", "rect", "spec", "body"}, "\"region\": ", error)
                             : onlyKnownKeys(*region, {"preset", "rect"}, "\"region\": ", error));
    if (!known || !stringField(*region, "preset", &preset, error) || !stringField(*region, "spec", &spec, error) ||
        !stringField(*region, "body", &body, error)) {
      if (error->empty()) *error = "\"region\" must be an object such as {\"preset\": \"back\"}";
      return false;
    }
    if (!spec.empty() && (region->find("rect") || region->find("preset"))) {
      *error = "\"region\": give a \"spec\" or a \"preset\" (with an optional \"rect\"), not both";
      return false;
    }
    // A spec names its preset ("preset:left-upper-arm"), which sets the speed cap's body region.
    if (spec.rfind("preset:", 0) == 0) preset = spec.substr(7);
    if (const JsonValue* rect = region->find("rect")) {
      bool ok = rect->isArray() && rect->items.size() == 4;
      for (std::size_t i = 0; ok && i < 4; ++i)
        ok = rect->items[i].isNumber() && std::isfinite(rect->items[i].number) && std::abs(rect->items[i].number) < 1e6;
      if (!ok) {
        *error = "\"region\": \"rect\" must be four pixel numbers [left, top, right, bottom]";
        return false;
      }
      spec = "rect:";
      for (std::size_t i = 0; i < 4; ++i)
        spec += (i ? "," : "") + std::to_string(static_cast<long>(rect->items[i].number));
    }
  }
  // The limb presets are found by themselves (engine/segmentation_limbs.h).
  if (spec.empty() && preset != "back" && parseRegionSpec("preset:" + preset, nullptr)) spec = "preset:" + preset;
  if (spec.empty()) {
    if (preset != "back" && !step) {
      *error = "\"region\": the " + preset + " has no automatic segmentation; the file needs a \"rect\" (a box drawn in the GUI)";
      return false;
    }
    // A step may name any preset the segmentation knows (parseRegionSpec says which).
    spec = "preset:" + preset;
  }
  std::string spec_error;
  if (!parseRegionSpec(spec, &spec_error)) {
    *error = "\"region\": " + spec_error;
    return false;
  }
  const JsonValue* path = json.find("path");
  if (!path || !path->isObject()) {
    *error = "\"path\" must be an object such as {\"name\": \"sinusoid\"}";
    return false;
  }
  std::string name;
  if (!(step ? onlyKnownKeys(*path, {"name", "drawn_points", "drawn_times_s", "params"}, "\"path\": ", error)
             : onlyKnownKeys(*path, {"name", "drawn_points", "drawn_times_s"}, "\"path\": ", error)) ||
      !stringField(*path, "name", &name, error))
    return false;
  // A step may set the library path's parameters: {"name": "raster", "params": {"rows": 9}}.
  std::map<std::string, double> params;
  if (const JsonValue* p = path->find("params")) {
    bool ok = p->isObject();
    for (std::size_t i = 0; ok && i < p->keys.size(); ++i) {
      ok = p->items[i].isNumber() && std::isfinite(p->items[i].number);
      if (ok) params[p->keys[i]] = p->items[i].number;
    }
    if (!ok || name == "custom") {
      *error = "\"path\": \"params\" must be an object of numbers for a library path, such as {\"rows\": 9}";
      return false;
    }
  }
  if (name.empty()) {
    *error = "\"path\": \"name\" names no washing path";
    return false;
  }
  if (name == "custom") {
    const JsonValue* points = path->find("drawn_points");
    const JsonValue* times = path->find("drawn_times_s");
    if (!points || !times || !points->isArray() || !times->isArray() || points->items.size() != times->items.size()) {
      *error = "\"path\": a custom path needs \"drawn_points\" and \"drawn_times_s\" of the same length";
      return false;
    }
    if (points->items.size() > kMaxDrawnPoints) {
      *error = "\"path\": more than " + std::to_string(kMaxDrawnPoints) + " drawn points";
      return false;
    }
    std::vector<Eigen::Vector2d> drawn;
    std::vector<double> drawn_times;
    for (std::size_t i = 0; i < points->items.size(); ++i) {
      Eigen::Vector2d p;
      if (!pointFrom(&points->items[i], &p) || !insideUnitSquare(p)) {
        *error = "\"path\": drawn point " + std::to_string(i) + " is not a point [x, y] inside [0,1]^2";
        return false;
      }
      if (!times->items[i].isNumber() || !std::isfinite(times->items[i].number)) {
        *error = "\"path\": drawn time " + std::to_string(i) + " must be a finite number";
        return false;
      }
      drawn.push_back(p);
      drawn_times.push_back(times->items[i].number);
    }
    auto learned = learnDrawnPath(drawn, drawn_times, error);
    if (!learned) return false;
    routine->path = std::move(*learned);
    routine->path_name = name;
  } else {
    auto made = params.empty() ? makeLibraryPath(name, error) : makeLibraryPath(name, params, error);
    if (!made) {
      *error = "\"path\": " + *error;
      return false;
    }
    routine->path = std::move(*made);
    routine->path_name = name;
  }
  double speed_cm_s = 5.0;
  if (!numberField(json, "speed_cm_s", &speed_cm_s, error) || !numberField(json, "repetitions", repetitions, error))
    return false;
  if (!(speed_cm_s >= 1.0 && speed_cm_s <= 10.0)) {
    *error = "\"speed_cm_s\" must be from 1 to 10 cm/s";
    return false;
  }
  if (*repetitions < 1.0 || *repetitions > 20.0) {
    *error = "\"repetitions\" must be a whole number from 1 to 20";
    return false;
  }
  routine->speed_m_s = speed_cm_s / 100.0;
  routine->region = body.empty() ? regionOfPreset(preset) : body;
  routine->region_spec = spec;
  if (const JsonValue* areas = json.find("sensitive_areas")) {
    if (!areas->isArray()) {
      *error = "\"sensitive_areas\" must be an array";
      return false;
    }
    for (std::size_t i = 0; i < areas->items.size(); ++i) {
      const JsonValue& a = areas->items[i];
      const std::string where = "\"sensitive_areas\"[" + std::to_string(i) + "]: ";
      Eigen::Vector2d centre;
      double rx = std::nan(""), ry = std::nan(""), angle = 0.0;
      if (!a.isObject() || !onlyKnownKeys(a, {"centre", "radius_x", "radius_y", "angle_rad"}, where, error) ||
          !numberField(a, "radius_x", &rx, error) || !numberField(a, "angle_rad", &angle, error)) {
        if (error->empty()) *error = where + "must be an object";
        return false;
      }
      ry = rx;
      if (!numberField(a, "radius_y", &ry, error)) return false;
      if (!pointFrom(a.find("centre"), &centre) || !insideUnitSquare(centre) || !(rx > 0.0 && rx < 1.0) ||
          !(ry > 0.0 && ry < 1.0)) {
        *error = where + "needs a \"centre\" inside [0,1]^2 and radii between 0 and 1";
        return false;
      }
      routine->obstacles.push_back(rx == ry ? Obstacle::disk(centre, rx, Routine::kSensitiveAreaMargin)
                                            : Obstacle::ellipse(centre, rx, ry, angle, Routine::kSensitiveAreaMargin));
    }
  }
  return true;
}

}  // namespace

std::optional<CanonicalPath> learnDrawnPath(const std::vector<Eigen::Vector2d>& points,
                                            const std::vector<double>& times_s, std::string* error) {
  std::string why;
  if (points.size() < 5 || points.size() != times_s.size()) {
    if (error) *error = "the drawing is too short to learn a washing motion from";
    return std::nullopt;
  }
  // Only the shape is kept (the routine sets the speed), so the drawing is re-timed by arc length
  // before it is learned: a rest of the pen, or mouse events delivered late by a busy machine, would
  // otherwise crowd the basis functions into the pause and bend the rest of the curve. Points that
  // did not move (under 0.1 mm of the canonical square) are dropped. The learned curve is replayed
  // over a fixed 0.5 s, so the cost does not depend on the drawing (a file may claim hours).
  constexpr double kReplay_s = 0.5;
  constexpr double kMinStep = 1e-4;
  std::vector<TimedPoint> demo;
  demo.reserve(points.size());
  double length = 0.0;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    if (!demo.empty()) {
      const double step = (p - demo.back().p).norm();
      if (step < kMinStep) continue;
      length += step;
    }
    demo.push_back({length, p});
  }
  if (demo.size() < 5) {
    if (error) *error = "the drawing is too short to learn a washing motion from";
    return std::nullopt;
  }
  for (TimedPoint& p : demo) p.t_s *= kReplay_s / length;
  auto dmp = DiscreteDmp::learnFromDemonstration(demo, kDrawnPathBasisFunctions, &why);
  if (!dmp) {
    if (error) *error = "the drawing could not be learned: " + why;
    return std::nullopt;
  }
  dmp->reset();
  std::vector<Eigen::Vector2d> smooth;
  for (const TimedPoint& p : dmp->rollout(kReplay_s / 200.0, kReplay_s)) smooth.push_back(p.p.cwiseMax(0.0).cwiseMin(1.0));
  auto path = makeCustomPath("custom", smooth, &why);
  if (!path && error) *error = "the drawing could not be used: " + why;
  return path;
}

std::optional<Routine> routineForPath(const std::string& path_name, std::string* error) {
  auto path = makeLibraryPath(path_name, error);
  if (!path) return std::nullopt;
  Routine routine;
  routine.path_name = path_name;
  routine.path = std::move(*path);
  return routine;
}

namespace {

// The checks every step passes, whatever its version; *why says what is wrong.
bool finishStep(Routine* routine, double repetitions, std::string* why) {
  // Overlapping obstacles would make the controller's obstacle product positive inside both.
  if (!routine->obstacles.empty() && !NavigationController().setObstacles(routine->obstacles, why)) {
    *why = "\"obstacles\": " + *why;
    return false;
  }
  if (routine->speed_m_s <= 0.0 || routine->speed_m_s > 1.0) *why = "\"speed_m_s\" must be in (0, 1]";
  else if (routine->duration_s < 0.0) *why = "\"duration_s\" must not be negative";
  else if (repetitions < 1.0 || repetitions > 1000.0 || repetitions != std::floor(repetitions))
    *why = "\"repetitions\" must be a whole number from 1 to 1000";
  else if (routine->standoff_m < 0.0 || routine->standoff_m > 1.0) *why = "\"standoff_m\" must be in [0, 1]";
  if (!why->empty()) return false;
  routine->repetitions = static_cast<int>(repetitions);
  return true;
}

// Schema version 3: {"format", "schema_version": 3, "transfer_distance_m", "steps": [...]}.
bool planFromV3(const JsonValue& json, WashPlan* plan, std::string* why) {
  if (!onlyKnownKeys(json, {"format", "schema_version", "transfer_distance_m", "steps"}, "", why) ||
      !numberField(json, "transfer_distance_m", &plan->transfer_distance_m, why))
    return false;
  const JsonValue* steps = json.find("steps");
  if (!steps || !steps->isArray() || steps->items.empty()) {
    *why = "\"steps\" must be a non-empty array of steps";
    return false;
  }
  if (steps->items.size() > WashPlan::kMaxSteps) {
    *why = "more than " + std::to_string(WashPlan::kMaxSteps) + " steps";
    return false;
  }
  for (std::size_t i = 0; i < steps->items.size(); ++i) {
    const JsonValue& item = steps->items[i];
    Routine step;
    double repetitions = 1.0;
    std::string step_why;
    const bool ok = item.isObject() ? routineFromV2(item, &step, &repetitions, &step_why, true) &&
                                          finishStep(&step, repetitions, &step_why)
                                    : (step_why = "must be an object such as {\"path\": {\"name\": \"raster\"}}", false);
    if (!ok) {
      const std::string* name = nullptr;
      if (item.isObject())
        if (const JsonValue* n = item.find("name"); n && n->isString() && !n->text.empty()) name = &n->text;
      *why = "step " + std::to_string(i + 1) + (name ? " (" + *name + ")" : std::string()) + ": " + step_why;
      return false;
    }
    plan->steps.push_back(std::move(step));
  }
  return true;
}

}  // namespace

WashPlan WashPlan::single(Routine routine) {
  WashPlan plan;
  plan.steps.push_back(std::move(routine));
  // A one-step plan never transfers; its distance only has to stay above the stand-off.
  plan.transfer_distance_m = std::max(kDefaultTransferDistance_m, plan.steps.front().standoff_m + 0.05);
  return plan;
}

std::string WashPlan::validate() const {
  if (steps.empty()) return "the routine has no steps";
  if (steps.size() > kMaxSteps) return "the routine has more than " + std::to_string(kMaxSteps) + " steps";
  if (!(transfer_distance_m > 0.0 && transfer_distance_m <= 1.0))
    return "the transfer distance must be in (0, 1] m";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].path.empty()) return describeStep(*this, i) + " has no path";
    if (steps.size() > 1 && !(transfer_distance_m > steps[i].standoff_m)) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "the transfer distance %.2f m is not above the stand-off %.2f m of %s: the tool would pass "
                    "nearer the body than the stand-off between steps",
                    transfer_distance_m, steps[i].standoff_m, describeStep(*this, i).c_str());
      return text;
    }
  }
  return {};
}

std::string describeStep(const WashPlan& plan, std::size_t index) {
  std::string text = "step " + std::to_string(index + 1);
  if (index < plan.steps.size() && !plan.steps[index].step_name.empty()) text += " (" + plan.steps[index].step_name + ")";
  return text;
}

std::optional<WashPlan> parseWashPlanJson(const std::string& text, const std::string& what, std::string* error) {
  JsonValue json;
  std::string why;
  const auto fail = [&]() -> std::optional<WashPlan> {
    if (error) *error = what + ": " + why;
    return std::nullopt;
  };
  if (!JsonReader(text).readObject(&json, &why)) return fail();
  // Versions 2 and 3 carry "schema_version"; the flat version 1 has none and a string "path".
  WashPlan plan;
  if (const JsonValue* version = json.find("schema_version")) {
    const int newest = WashPlan::kSchemaVersion;
    if (!version->isNumber() || (version->number != 2.0 && version->number != 3.0)) {
      why = version->isNumber() && version->number > newest
                ? "saved by a newer version of Bath assistant (schema version " +
                      std::to_string(static_cast<long long>(std::min(version->number, 1e9))) + "; this version reads up to " +
                      std::to_string(newest) + ")"
                : std::string("\"schema_version\" must be 2 or 3 (or absent for the flat format)");
      return fail();
    }
    std::string format;
    if (!stringField(json, "format", &format, &why)) return fail();
    if (format != "bathassist-routine") {
      why = "\"format\" must be \"bathassist-routine\"";
      return fail();
    }
    if (version->number == 3.0) {
      if (!planFromV3(json, &plan, &why)) return fail();
    } else {
      Routine routine;
      double repetitions = 1.0;
      if (!routineFromV2(json, &routine, &repetitions, &why) || !finishStep(&routine, repetitions, &why)) return fail();
      plan = WashPlan::single(std::move(routine));
    }
  } else {
    Routine routine;
    double repetitions = 1.0;
    if (!routineFromV1(json, &routine, &repetitions, &why) || !finishStep(&routine, repetitions, &why)) return fail();
    plan = WashPlan::single(std::move(routine));
  }
  why = plan.validate();
  if (!why.empty()) return fail();
  return plan;
}

namespace {

// The whole text of a routine file; nullopt and a one-line *error when it cannot be opened.
std::optional<std::string> readRoutineText(const std::string& file_path, std::string* error) {
  std::ifstream in(file_path);
  if (!in) {
    if (error) *error = file_path + ": cannot be opened";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<WashPlan> loadWashPlanFile(const std::string& file_path, std::string* error) {
  const auto text = readRoutineText(file_path, error);
  if (!text) return std::nullopt;
  return parseWashPlanJson(*text, file_path, error);
}

std::optional<Routine> parseRoutineJson(const std::string& text, const std::string& what, std::string* error) {
  auto plan = parseWashPlanJson(text, what, error);
  if (!plan) return std::nullopt;
  if (plan->steps.size() != 1) {
    if (error) *error = what + ": the routine has " + std::to_string(plan->steps.size()) + " steps; one was expected here";
    return std::nullopt;
  }
  return std::move(plan->steps.front());
}

std::optional<Routine> loadRoutineFile(const std::string& file_path, std::string* error) {
  const auto text = readRoutineText(file_path, error);
  if (!text) return std::nullopt;
  return parseRoutineJson(*text, file_path, error);
}

}  // namespace bath
