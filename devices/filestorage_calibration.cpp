#include "devices/filestorage_calibration.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

namespace bath {
namespace {

// One top-level entry of the file, as far as a calibration needs it.
struct Entry {
  std::string key;
  bool is_matrix = false;                     // type_id="opencv-matrix" / !!opencv-matrix
  bool nested = false;                        // a map or sequence we do not read
  std::string scalar;                         // the text of a plain value
  std::map<std::string, std::string> fields;  // rows, cols, dt, data of a matrix
};

// Thrown inside the two readers only; turned into the one-line error at the top.
struct ParseError {
  std::string message;
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool startsWith(const std::string& s, std::size_t at, const char* prefix) {
  return s.compare(at, std::char_traits<char>::length(prefix), prefix) == 0;
}

// A piece of the input for an error message: printable ASCII only, at most 24 characters.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size() && i < 24; ++i)
    out += (s[i] >= 0x20 && s[i] < 0x7f) ? s[i] : '?';
  if (s.size() > 24) out += "...";
  return out + "\"";
}

// ---- XML: <opencv_storage> with one element per key ----------------------------------------------

struct XmlElement {
  std::string name;
  std::string type_id;
  std::string text;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::size_t offset = 0;  // of its '<' in the text
};

int lineAt(const std::string& s, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < s.size(); ++i) line += s[i] == '\n';
  return line;
}

class XmlReader {
 public:
  explicit XmlReader(const std::string& s) : s_(s) {}

  std::unique_ptr<XmlElement> document() {
    skipMisc();
    if (p_ >= s_.size() || s_[p_] != '<') fail("expected the <opencv_storage> element");
    auto root = element(0);
    skipMisc();
    if (p_ < s_.size()) fail("text after </" + root->name + ">");
    return root;
  }

 private:
  static constexpr int kMaxDepth = 32;

  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError{std::to_string(lineAt(s_, p_)) + ": " + message};
  }

  void skipSpace() {
    while (p_ < s_.size() && isSpace(s_[p_])) ++p_;
  }

  void skipPast(const char* end, const char* what) {
    const std::size_t at = s_.find(end, p_);
    if (at == std::string::npos) fail(std::string("unterminated ") + what);
    p_ = at + std::char_traits<char>::length(end);
  }

  // Declarations, comments and a DOCTYPE between elements.
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith(s_, p_, "<?")) skipPast("?>", "<?...?> declaration");
      else if (startsWith(s_, p_, "<!--")) skipPast("-->", "comment");
      else if (startsWith(s_, p_, "<!")) skipPast(">", "<!...> declaration");
      else return;
    }
  }

  static bool isNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.' || c == ':';
  }

  std::string name() {
    const std::size_t b = p_;
    while (p_ < s_.size() && isNameChar(s_[p_])) ++p_;
    if (p_ == b) fail("expected an element or attribute name");
    return s_.substr(b, p_ - b);
  }

  // At '<' of a start tag; returns after its end tag.
  std::unique_ptr<XmlElement> element(int depth) {
    if (depth > kMaxDepth) fail("elements nested deeper than " + std::to_string(kMaxDepth));
    auto e = std::make_unique<XmlElement>();
    e->offset = p_;
    ++p_;  // '<'
    e->name = name();
    for (;;) {
      skipSpace();
      if (p_ >= s_.size()) fail("the file ends inside the tag <" + e->name + ">");
      if (startsWith(s_, p_, "/>")) {
        p_ += 2;
        return e;
      }
      if (s_[p_] == '>') {
        ++p_;
        break;
      }
      const std::string attribute = name();
      skipSpace();
      if (p_ >= s_.size() || s_[p_] != '=') fail("expected = after the attribute " + attribute);
      ++p_;
      skipSpace();
      if (p_ >= s_.size() || (s_[p_] != '"' && s_[p_] != '\'')) fail("expected a quoted value of " + attribute);
      const char quote = s_[p_++];
      const std::size_t end = s_.find(quote, p_);
      if (end == std::string::npos) fail("unterminated value of the attribute " + attribute);
      if (attribute == "type_id") e->type_id = s_.substr(p_, end - p_);
      p_ = end + 1;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', p_);
      if (lt == std::string::npos) {
        p_ = s_.size();
        fail("the file ends inside <" + e->name + ">");
      }
      e->text.append(s_, p_, lt - p_);
      p_ = lt;
      if (startsWith(s_, p_, "<!--")) {
        skipPast("-->", "comment");
      } else if (startsWith(s_, p_, "<![CDATA[")) {
        const std::size_t b = p_ + 9;
        skipPast("]]>", "CDATA section");
        e->text.append(s_, b, p_ - 3 - b);
      } else if (startsWith(s_, p_, "</")) {
        p_ += 2;
        const std::string closing = name();
        if (closing != e->name) fail("</" + closing + "> closes <" + e->name + ">");
        skipSpace();
        if (p_ >= s_.size() || s_[p_] != '>') fail("expected > after </" + closing);
        ++p_;
        return e;
      } else {
        e->children.push_back(element(depth + 1));
      }
    }
  }

  const std::string& s_;
  std::size_t p_ = 0;
};

std::vector<Entry> readXml(const std::string& text) {
  XmlReader reader(text);
  const auto root = reader.document();
  if (root->name != "opencv_storage")
    throw ParseError{std::to_string(lineAt(text, root->offset)) + ": the root element is <" + root->name +
                     ">, expected <opencv_storage>"};
  std::vector<Entry> entries;
  for (const auto& child : root->children) {
    Entry e;
    e.key = child->name;
    e.is_matrix = child->type_id == "opencv-matrix";
    if (e.is_matrix) {
      for (const auto& field : child->children) e.fields.emplace(field->name, field->text);
    } else if (!child->children.empty()) {
      e.nested = true;
    } else {
      e.scalar = trim(child->text);
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

// ---- YAML: "%YAML:1.0", then "key: value" lines; a matrix is "key: !!opencv-matrix" ---------------

// How many flow brackets ([ and {) a piece of a line opens (negative: closes), outside quotes.
int bracketDelta(const std::string& s) {
  int delta = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++delta;
    } else if (c == ']' || c == '}') {
      --delta;
    }
  }
  return delta;
}

// Drops a comment: '#' at the start or after a blank, outside quotes.
std::string withoutComment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string unquote(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
    return v.substr(1, v.size() - 2);
  return v;
}

std::vector<Entry> readYaml(const std::string& text) {
  std::vector<Entry> entries;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  int open = 0;                 // brackets still open from earlier lines
  std::string* cont = nullptr;  // where the rest of an open flow value goes
  std::string ignored;
  int field_indent = -1;        // indentation of the current matrix's fields
  auto fail = [&line_no](const std::string& message) { throw ParseError{std::to_string(line_no) + ": " + message}; };
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = withoutComment(raw);
    if (open > 0) {
      *cont += ' ' + line;
      open += bracketDelta(line);
      if (open < 0) fail("unbalanced ] or }");
      continue;
    }
    const std::string body = trim(line);
    if (body.empty()) continue;
    std::size_t indent = 0;
    while (indent < line.size() && (line[indent] == ' ' || line[indent] == '\t')) {
      if (line[indent] == '\t') fail("a tab in the indentation");
      ++indent;
    }
    if (indent == 0 && line[0] == '%') {
      if (!entries.empty()) fail("a % directive after the first key");
      continue;
    }
    if (indent == 0 && (startsWith(body, 0, "---") || startsWith(body, 0, "..."))) continue;
    if (indent > 0 && entries.empty()) fail("an indented line before the first key");
    if (indent > 0 && !entries.back().is_matrix) {
      // Inside a map or sequence we do not read: only keep track of its brackets.
      entries.back().nested = true;
      open = bracketDelta(body);
      cont = &ignored;
      ignored.clear();
      continue;
    }
    if (indent == 0 && body[0] == '-') fail("a sequence at the top level, expected \"key: value\"");
    // key: value (the key plain or quoted)
    std::size_t colon;
    std::string key;
    if (body[0] == '"' || body[0] == '\'') {
      const std::size_t close = body.find(body[0], 1);
      if (close == std::string::npos) fail("unterminated quoted key");
      key = body.substr(1, close - 1);
      colon = body.find(':', close);
    } else {
      colon = body.find(':');
      while (colon != std::string::npos && colon + 1 < body.size() && body[colon + 1] != ' ')
        colon = body.find(':', colon + 1);
      if (colon != std::string::npos) key = trim(body.substr(0, colon));
    }
    if (colon == std::string::npos || key.empty()) fail("expected \"key: value\", got " + quoted(body));
    const std::string value = trim(body.substr(colon + 1));
    if (indent == 0) {
      Entry e;
      e.key = key;
      field_indent = -1;
      if (startsWith(value, 0, "!!opencv-matrix")) {
        e.is_matrix = true;
        // A flow map after the tag is not read: the fields are expected on the following lines.
        if (!trim(value.substr(15)).empty()) e.nested = true;
      } else if (startsWith(value, 0, "!!")) {
        e.nested = true;
      } else if (value.empty()) {
        e.nested = true;  // a block map or sequence follows
      } else {
        e.scalar = unquote(value);
        open = bracketDelta(value);
        if (open != 0) e.nested = true;
        cont = &ignored;
      }
      entries.push_back(std::move(e));
      if (open < 0) fail("unbalanced ] or }");
      continue;
    }
    // A field of the current matrix.
    Entry& m = entries.back();
    if (field_indent < 0) field_indent = static_cast<int>(indent);
    if (static_cast<int>(indent) != field_indent) fail("unexpected indentation inside the opencv-matrix " + m.key);
    auto [it, inserted] = m.fields.emplace(key, value);
    if (!inserted) fail("the field " + quoted(key) + " appears twice in " + m.key);
    open = bracketDelta(value);
    if (open < 0) fail("unbalanced ] or }");
    cont = &it->second;
  }
  if (open > 0) fail("the file ends inside a [ ] or { } list");
  // data: [ a, b, ... ] -> the values inside the brackets.
  for (auto& e : entries) {
    auto it = e.fields.find("data");
    if (it == e.fields.end()) continue;
    const std::string d = trim(it->second);
    if (d.size() >= 2 && d.front() == '[' && d.back() == ']') it->second = d.substr(1, d.size() - 2);
  }
  return entries;
}

// ---- interpreting the entries ------------------------------------------------------------------

// A finite number, or nothing.
std::optional<double> number(const std::string& token) {
  double v = 0.0;
  const char* b = token.data();
  const char* e = b + token.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> smallInt(const std::string& text) {
  const std::string t = trim(text);
  int v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty()) return std::nullopt;
  return v;
}

std::vector<std::string> tokens(const std::string& s, std::size_t at_most) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size() && out.size() < at_most) {
    while (i < s.size() && (isSpace(s[i]) || s[i] == ',')) ++i;
    const std::size_t b = i;
    while (i < s.size() && !isSpace(s[i]) && s[i] != ',') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

// The nine values of a 3x3 opencv-matrix entry, row by row.
std::vector<double> matrixValues(const Entry& m) {
  const std::string name = "the intrinsic matrix \"" + m.key + "\"";
  auto field = [&m](const char* f) -> const std::string* {
    const auto it = m.fields.find(f);
    return it == m.fields.end() ? nullptr : &it->second;
  };
  const std::string* rows = field("rows");
  const std::string* cols = field("cols");
  if (!m.is_matrix || m.nested || !rows || !cols || smallInt(*rows) != 3 || smallInt(*cols) != 3)
    throw ParseError{name + " is not a 3x3 opencv-matrix"};
  const std::string* dt_field = field("dt");
  std::string dt = dt_field ? trim(*dt_field) : std::string();
  if (dt.size() == 2 && dt[0] == '1') dt.erase(0, 1);
  if (dt.size() != 1 || std::string("ucwsifd").find(dt[0]) == std::string::npos)
    throw ParseError{name + " has element type " + quoted(dt) + ", expected one of u c w s i f d"};
  const std::string* data = field("data");
  const auto values = tokens(data ? *data : std::string(), 10);
  if (values.size() != 9)
    throw ParseError{name + " has " + (values.size() > 9 ? std::string("more than 9") : std::to_string(values.size())) +
                     " values, expected 9"};
  std::vector<double> out;
  for (const auto& t : values) {
    const auto v = number(t);
    if (!v) throw ParseError{name + ": " + quoted(t) + " is not a finite number"};
    if (dt[0] == 'f') out.push_back(static_cast<float>(*v));
    else if (dt[0] != 'd' && std::floor(*v) != *v) throw ParseError{name + ": " + quoted(t) + " is not a whole number"};
    else out.push_back(*v);
  }
  return out;
}

const Entry* find(const std::vector<Entry>& entries, const std::string& key) {
  for (const auto& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

}  // namespace

bool parseFileStorageCalibration(const std::string& text, const std::string& what, int width, int height,
                                 Intrinsics* k, double* depth_scale, std::string* error) {
  auto refuse = [&](const std::string& message) {
    if (error) *error = what + ":" + (message[0] >= '0' && message[0] <= '9' ? "" : " ") + message;
    return false;
  };
  if (text.size() > kMaxCalibrationBytes) return refuse("calibration file larger than 1 MiB");
  // A UTF-8 byte order mark, then (after blank lines) the format's first character.
  const std::string body = startsWith(text, 0, "\xEF\xBB\xBF") ? text.substr(3) : text;
  std::size_t start = 0;
  while (start < body.size() && isSpace(body[start])) ++start;
  std::vector<Entry> entries;
  try {
    if (startsWith(body, start, "%YAML")) entries = readYaml(body);
    else if (startsWith(body, start, "<")) entries = readXml(body);
    else return refuse("not an OpenCV FileStorage calibration (expected XML <opencv_storage> or %YAML:1.0)");
  } catch (const ParseError& e) {
    return refuse(e.message);
  }
  const Entry* m = nullptr;
  for (const char* key : kCalibrationMatrixKeys)
    if ((m = find(entries, key))) break;
  if (!m) return refuse("no intrinsic matrix (camera_matrix, K or intrinsic)");
  std::vector<double> v;
  try {
    v = matrixValues(*m);
  } catch (const ParseError& e) {
    return refuse(e.message);
  }
  double scale = 0.001;
  if (const Entry* s = find(entries, "depth_scale")) {
    const auto parsed = s->is_matrix || s->nested ? std::nullopt : number(s->scalar);
    if (!parsed || !(*parsed > 0.0)) return refuse("depth_scale is not a positive number");
    scale = *parsed;
  }
  const Intrinsics parsed_k{width, height, v[0], v[4], v[2], v[5]};
  if (!parsed_k.plausible()) return refuse("implausible intrinsic matrix");
  *k = parsed_k;
  *depth_scale = scale;
  return true;
}

bool readFileStorageCalibration(const std::string& path, int width, int height, Intrinsics* k, double* depth_scale,
                                std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = path + ": cannot open calibration file";
    return false;
  }
  // One byte more than allowed is enough to tell that the file is too large.
  std::string text(kMaxCalibrationBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parseFileStorageCalibration(text, path, width, height, k, depth_scale, error);
}

}  // namespace bath
