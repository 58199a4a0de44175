#include "engine/dmp_json.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

namespace bath {
namespace {

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string numberArray(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
  return s + "]";
}

const char* kindName(DmpKind k) {
  switch (k) {
    case DmpKind::Discrete: return "discrete";
    case DmpKind::Rhythmic: return "rhythmic";
    case DmpKind::Invalid: break;
  }
  return "invalid";
}

const char* scaleName(ForcingScale s) { return s == ForcingScale::GoalDistance ? "goal-distance" : "unscaled"; }

// The subset of JSON a routine file needs: objects, arrays, numbers, strings (with the standard escapes
// except \u), true/false/null.
struct Value {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  double num = 0.0;
  bool flag = false;
  std::string str;
  std::vector<Value> items;
  std::map<std::string, Value> fields;
};

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  bool parse(Value* out, std::string* error) {
    if (!value(out, 0)) {
      *error = error_;
      return false;
    }
    skip();
    if (pos_ != s_.size()) {
      *error = "unexpected text at offset " + std::to_string(pos_);
      return false;
    }
    return true;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool failAt(const std::string& what) {
    if (error_.empty()) error_ = what + " at offset " + std::to_string(pos_);
    return false;
  }
  bool consume(char c) {
    if (pos_ >= s_.size() || s_[pos_] != c) return false;
    ++pos_;
    return true;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }
  bool string(std::string* out) {
    if (pos_ >= s_.size() || s_[pos_] != '"') return failAt("expected a string");
    ++pos_;
    while (pos_ < s_.size() && s_[pos_] != '"') {
      char c = s_[pos_++];
      if (c == '\\') {
        if (pos_ >= s_.size()) break;
        const char e = s_[pos_++];
        switch (e) {
          case '"': case '\\': case '/': c = e; break;
          case 'n': c = '\n'; break;
          case 't': c = '\t'; break;
          case 'r': c = '\r'; break;
          case 'b': c = '\b'; break;
          case 'f': c = '\f'; break;
          default: return failAt("unsupported escape in string");
        }
      }
      out->push_back(c);
    }
    if (pos_ >= s_.size()) return failAt("unterminated string");
    ++pos_;
    return true;
  }
  bool value(Value* out, int depth) {
    if (depth > 32) return failAt("nesting too deep");
    skip();
    if (pos_ >= s_.size()) return failAt("unexpected end of text");
    const char c = s_[pos_];
    if (c == '{') {
      out->type = Value::Type::Object;
      ++pos_;
      skip();
      if (consume('}')) return true;
      for (;;) {
        skip();
        std::string key;
        if (!string(&key)) return false;
        skip();
        if (pos_ >= s_.size() || s_[pos_] != ':') return failAt("expected ':'");
        ++pos_;
        if (!value(&out->fields[key], depth + 1)) return false;
        skip();
        if (consume(',')) continue;
        if (consume('}')) return true;
        return failAt("expected ',' or '}'");
      }
    }
    if (c == '[') {
      out->type = Value::Type::Array;
      ++pos_;
      skip();
      if (consume(']')) return true;
      for (;;) {
        out->items.emplace_back();
        if (!value(&out->items.back(), depth + 1)) return false;
        skip();
        if (consume(',')) continue;
        if (consume(']')) return true;
        return failAt("expected ',' or ']'");
      }
    }
    if (c == '"') {
      out->type = Value::Type::String;
      return string(&out->str);
    }
    if (literal("true")) { out->type = Value::Type::Bool; out->flag = true; return true; }
    if (literal("false")) { out->type = Value::Type::Bool; return true; }
    if (literal("null")) return true;
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) return failAt("expected a value");
    out->type = Value::Type::Number;
    out->num = v;
    pos_ += static_cast<std::size_t>(end - begin);
    return true;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  std::string error_;
};

}  // namespace

std::string dmpToJson(const DmpParameters& p) {
  std::ostringstream o;
  o << "{\n"
    << "  \"format\": \"bathassist-dmp\",\n"
    << "  \"version\": 1,\n"
    << "  \"kind\": \"" << kindName(p.kind) << "\",\n"
    << "  \"alpha_z\": " << number(p.alpha_z) << ",\n"
    << "  \"beta_z\": " << number(p.beta_z) << ",\n"
    << "  \"alpha_x\": " << number(p.alpha_x) << ",\n"
    << "  \"tau_s\": " << number(p.tau_s) << ",\n"
    << "  \"start\": " << numberArray({p.start.x(), p.start.y()}) << ",\n"
    << "  \"goal\": " << numberArray({p.goal.x(), p.goal.y()}) << ",\n"
    << "  \"scaling\": [\"" << scaleName(p.scaling[0]) << "\", \"" << scaleName(p.scaling[1]) << "\"],\n"
    << "  \"centres\": " << numberArray(p.centres) << ",\n"
    << "  \"widths\": " << numberArray(p.widths) << ",\n"
    << "  \"weights_x\": " << numberArray(p.weights[0]) << ",\n"
    << "  \"weights_y\": " << numberArray(p.weights[1]) << "\n"
    << "}\n";
  return o.str();
}

std::optional<DmpParameters> dmpFromJson(const std::string& text, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<DmpParameters> {
    if (error) *error = "dmp json: " + why;
    return std::nullopt;
  };
  Value root;
  std::string perr;
  if (!Parser(text).parse(&root, &perr)) return fail(perr);
  if (root.type != Value::Type::Object) return fail("top level must be an object");
  const auto field = [&](const std::string& name, Value::Type type, const Value** out) {
    const auto it = root.fields.find(name);
    if (it == root.fields.end() || it->second.type != type) return false;
    *out = &it->second;
    return true;
  };
  const Value* v = nullptr;
  if (field("format", Value::Type::String, &v) && v->str != "bathassist-dmp") return fail("not a bathassist-dmp file");
  if (field("version", Value::Type::Number, &v) && v->num != 1.0) {
    return fail("unsupported version " + number(v->num));
  }
  DmpParameters p;
  if (!field("kind", Value::Type::String, &v)) return fail("missing string field \"kind\"");
  if (v->str == "discrete") p.kind = DmpKind::Discrete;
  else if (v->str == "rhythmic") p.kind = DmpKind::Rhythmic;
  else return fail("unknown kind \"" + v->str + "\"");
  for (const auto& [name, target] : std::initializer_list<std::pair<const char*, double*>>{
           {"alpha_z", &p.alpha_z}, {"beta_z", &p.beta_z}, {"alpha_x", &p.alpha_x}, {"tau_s", &p.tau_s}}) {
    if (!field(name, Value::Type::Number, &v)) return fail(std::string("missing number field \"") + name + "\"");
    if (!std::isfinite(v->num)) return fail(std::string("field \"") + name + "\" is not finite");
    *target = v->num;
  }
  if (!(p.tau_s > 0.0)) return fail("tau_s must be positive");
  const auto numbers = [&](const char* name, std::vector<double>* out) {
    if (!field(name, Value::Type::Array, &v)) return false;
    out->clear();
    for (const auto& item : v->items) {
      if (item.type != Value::Type::Number || !std::isfinite(item.num)) return false;
      out->push_back(item.num);
    }
    return true;
  };
  std::vector<double> pair;
  if (!numbers("start", &pair) || pair.size() != 2) return fail("field \"start\" must be two numbers");
  p.start = {pair[0], pair[1]};
  if (!numbers("goal", &pair) || pair.size() != 2) return fail("field \"goal\" must be two numbers");
  p.goal = {pair[0], pair[1]};
  if (!field("scaling", Value::Type::Array, &v) || v->items.size() != 2) {
    return fail("field \"scaling\" must be two strings");
  }
  for (int axis = 0; axis < 2; ++axis) {
    const Value& s = v->items[axis];
    if (s.type == Value::Type::String && s.str == "goal-distance") p.scaling[axis] = ForcingScale::GoalDistance;
    else if (s.type == Value::Type::String && s.str == "unscaled") p.scaling[axis] = ForcingScale::Unscaled;
    else return fail("field \"scaling\" must hold \"goal-distance\" or \"unscaled\"");
  }
  for (const auto& [name, target] : std::initializer_list<std::pair<const char*, std::vector<double>*>>{
           {"centres", &p.centres}, {"widths", &p.widths}, {"weights_x", &p.weights[0]}, {"weights_y", &p.weights[1]}}) {
    if (!numbers(name, target)) return fail(std::string("field \"") + name + "\" must be an array of finite numbers");
  }
  const std::size_t n = p.centres.size();
  if (n == 0) return fail("no basis functions");
  if (p.widths.size() != n || p.weights[0].size() != n || p.weights[1].size() != n) {
    return fail("centres, widths, weights_x and weights_y must have the same length (" + std::to_string(n) + ")");
  }
  return p;
}

}  // namespace bath
