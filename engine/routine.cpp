#include "engine/routine.h"

#include "engine/navigation_controller.h"
#include "engine/path_library.h"
#include "engine/segmentation.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <variant>
#include <vector>

namespace bath {
namespace {

// An array of flat objects of numbers: the routine's obstacles.
using JsonObjectList = std::vector<std::map<std::string, double>>;
using JsonValue = std::variant<std::string, double, JsonObjectList>;

// A deliberately small reader for one JSON object of string and number values, plus arrays of flat
// objects of numbers (the obstacles): the routine format needs nothing more, and a precise error
// beats pulling in a JSON library for eight keys.
class FlatJsonReader {
 public:
  explicit FlatJsonReader(const std::string& text) : text_(text) {}

  bool read(std::map<std::string, JsonValue>* out, std::string* error) {
    skipSpace();
    if (!consume('{')) return failAt("expected '{'", error);
    skipSpace();
    if (consume('}')) return trailing(error);
    while (true) {
      skipSpace();
      std::string key;
      if (!readString(&key)) return failAt("expected a quoted key", error);
      skipSpace();
      if (!consume(':')) return failAt("expected ':' after \"" + key + "\"", error);
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == '"') {
        std::string value;
        if (!readString(&value)) return failAt("unterminated string for \"" + key + "\"", error);
        (*out)[key] = value;
      } else if (pos_ < text_.size() && text_[pos_] == '[') {
        JsonObjectList list;
        if (!readObjectList(key, &list, error)) return false;
        (*out)[key] = std::move(list);
      } else {
        double value = 0.0;
        if (!readNumber(&value)) return failAt("expected a string, a number or an array for \"" + key + "\"", error);
        (*out)[key] = value;
      }
      skipSpace();
      if (consume(',')) continue;
      if (consume('}')) return trailing(error);
      return failAt("expected ',' or '}'", error);
    }
  }

 private:
  // [ {"k": number, ...}, ... ]
  bool readObjectList(const std::string& key, JsonObjectList* out, std::string* error) {
    consume('[');
    skipSpace();
    if (consume(']')) return true;
    while (true) {
      skipSpace();
      if (!consume('{')) return failAt("expected '{' in the array \"" + key + "\"", error);
      std::map<std::string, double> object;
      skipSpace();
      if (!consume('}')) {
        while (true) {
          skipSpace();
          std::string field;
          if (!readString(&field)) return failAt("expected a quoted key in \"" + key + "\"", error);
          skipSpace();
          if (!consume(':')) return failAt("expected ':' after \"" + field + "\" in \"" + key + "\"", error);
          skipSpace();
          double value = 0.0;
          if (!readNumber(&value)) return failAt("\"" + field + "\" in \"" + key + "\" must be a number", error);
          object[field] = value;
          skipSpace();
          if (consume(',')) continue;
          if (consume('}')) break;
          return failAt("expected ',' or '}' in \"" + key + "\"", error);
        }
      }
      out->push_back(std::move(object));
      skipSpace();
      if (consume(',')) continue;
      if (consume(']')) return true;
      return failAt("expected ',' or ']' in \"" + key + "\"", error);
    }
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
  bool trailing(std::string* error) {
    skipSpace();
    return pos_ == text_.size() || failAt("unexpected text after the object", error);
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

bool numberField(const std::map<std::string, JsonValue>& fields, const std::string& key, double* out,
                 std::string* error) {
  const auto it = fields.find(key);
  if (it == fields.end()) return true;
  if (!std::holds_alternative<double>(it->second) || !std::isfinite(std::get<double>(it->second))) {
    *error = "\"" + key + "\" must be a finite number";
    return false;
  }
  *out = std::get<double>(it->second);
  return true;
}

// One obstacle object: {"cx","cy","r"} is a disk, {"cx","cy","rx","ry","angle_rad"} an ellipse,
// either with an optional "margin"; canonical units.
bool obstacleFrom(const std::map<std::string, double>& o, std::size_t index, Obstacle* out, std::string* error) {
  const std::string where = "\"obstacles\"[" + std::to_string(index) + "]";
  for (const auto& [k, v] : o) {
    if (k != "cx" && k != "cy" && k != "r" && k != "rx" && k != "ry" && k != "angle_rad" && k != "margin") {
      *error = where + ": unknown key \"" + k + "\"";
      return false;
    }
    if (!std::isfinite(v)) {
      *error = where + ": \"" + k + "\" must be a finite number";
      return false;
    }
  }
  const auto get = [&](const char* k) { return o.count(k) ? o.at(k) : 0.0; };
  if (!o.count("cx") || !o.count("cy")) {
    *error = where + ": \"cx\" and \"cy\" are required";
    return false;
  }
  const Eigen::Vector2d centre(get("cx"), get("cy"));
  if (o.count("r") && !o.count("rx") && !o.count("ry") && !o.count("angle_rad")) {
    *out = Obstacle::disk(centre, get("r"), get("margin"));
  } else if (!o.count("r") && o.count("rx") && o.count("ry")) {
    *out = Obstacle::ellipse(centre, get("rx"), get("ry"), get("angle_rad"), get("margin"));
  } else {
    *error = where + ": give \"r\" (a disk) or \"rx\" and \"ry\" (an ellipse)";
    return false;
  }
  if (const std::string why = out->validate(); !why.empty()) {
    *error = where + ": " + why;
    return false;
  }
  if (centre.minCoeff() < 0.0 || centre.maxCoeff() > 1.0) {
    *error = where + ": centre lies outside the canonical square [0,1]^2";
    return false;
  }
  return true;
}

}  // namespace

std::optional<Routine> routineForPath(const std::string& path_name, std::string* error) {
  auto path = makeLibraryPath(path_name, error);
  if (!path) return std::nullopt;
  Routine routine;
  routine.path_name = path_name;
  routine.path = std::move(*path);
  return routine;
}

std::optional<Routine> parseRoutineJson(const std::string& text, const std::string& what, std::string* error) {
  std::map<std::string, JsonValue> fields;
  std::string why;
  if (!FlatJsonReader(text).read(&fields, &why)) {
    if (error) *error = what + ": " + why;
    return std::nullopt;
  }
  static const char* const kKnown[] = {"path",       "speed_m_s", "duration_s",  "repetitions",
                                       "standoff_m", "region",    "region_spec", "obstacles"};
  for (const auto& [key, value] : fields) {
    bool known = false;
    for (const char* k : kKnown) known = known || key == k;
    if (!known) {
      if (error) *error = what + ": unknown key \"" + key + "\"";
      return std::nullopt;
    }
  }
  const auto path_it = fields.find("path");
  if (path_it == fields.end() || !std::holds_alternative<std::string>(path_it->second)) {
    if (error) *error = what + ": \"path\" (a path library name) is required";
    return std::nullopt;
  }
  auto routine = routineForPath(std::get<std::string>(path_it->second), &why);
  if (!routine) {
    if (error) *error = what + ": " + why;
    return std::nullopt;
  }
  double repetitions = 1.0;
  if (!numberField(fields, "speed_m_s", &routine->speed_m_s, &why) ||
      !numberField(fields, "duration_s", &routine->duration_s, &why) ||
      !numberField(fields, "repetitions", &repetitions, &why) ||
      !numberField(fields, "standoff_m", &routine->standoff_m, &why)) {
    if (error) *error = what + ": " + why;
    return std::nullopt;
  }
  if (const auto it = fields.find("region"); it != fields.end()) {
    if (!std::holds_alternative<std::string>(it->second)) {
      if (error) *error = what + ": \"region\" must be a string";
      return std::nullopt;
    }
    routine->region = std::get<std::string>(it->second);
  }
  if (const auto it = fields.find("region_spec"); it != fields.end()) {
    if (!std::holds_alternative<std::string>(it->second)) {
      if (error) *error = what + ": \"region_spec\" must be a string such as \"preset:back\"";
      return std::nullopt;
    }
    std::string spec_error;
    if (!parseRegionSpec(std::get<std::string>(it->second), &spec_error)) {
      if (error) *error = what + ": \"region_spec\": " + spec_error;
      return std::nullopt;
    }
    routine->region_spec = std::get<std::string>(it->second);
  }
  if (const auto it = fields.find("obstacles"); it != fields.end()) {
    if (!std::holds_alternative<JsonObjectList>(it->second)) {
      if (error) *error = what + ": \"obstacles\" must be an array of {\"cx\", \"cy\", \"r\"} objects";
      return std::nullopt;
    }
    const auto& list = std::get<JsonObjectList>(it->second);
    for (std::size_t i = 0; i < list.size(); ++i) {
      Obstacle obstacle;
      if (!obstacleFrom(list[i], i, &obstacle, &why)) {
        if (error) *error = what + ": " + why;
        return std::nullopt;
      }
      routine->obstacles.push_back(obstacle);
    }
    // Overlapping obstacles would make the controller's obstacle product positive inside both.
    if (!NavigationController().setObstacles(routine->obstacles, &why)) {
      if (error) *error = what + ": \"obstacles\": " + why;
      return std::nullopt;
    }
  }
  if (routine->speed_m_s <= 0.0 || routine->speed_m_s > 1.0) why = "\"speed_m_s\" must be in (0, 1]";
  else if (routine->duration_s < 0.0) why = "\"duration_s\" must not be negative";
  else if (repetitions < 1.0 || repetitions > 1000.0 || repetitions != std::floor(repetitions))
    why = "\"repetitions\" must be a whole number from 1 to 1000";
  else if (routine->standoff_m < 0.0 || routine->standoff_m > 1.0) why = "\"standoff_m\" must be in [0, 1]";
  if (!why.empty()) {
    if (error) *error = what + ": " + why;
    return std::nullopt;
  }
  routine->repetitions = static_cast<int>(repetitions);
  return routine;
}

std::optional<Routine> loadRoutineFile(const std::string& file_path, std::string* error) {
  std::ifstream in(file_path);
  if (!in) {
    if (error) *error = file_path + ": cannot be opened";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseRoutineJson(text.str(), file_path, error);
}

}  // namespace bath
