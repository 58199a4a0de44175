// The option tables' builders and the typed access to parsed values (no CLI11 here: see options.h).
#include "cli/options.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bath::cli {

bool parseIntegerText(const std::string& text, long long* out) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return false;
  *out = v;
  return true;
}

bool parseRealText(const std::string& text, double* out) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

std::string numberText(double v) {
  char buf[64];
  if (v == std::floor(v) && std::abs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string Range::describe() const {
  if (hasLow() && hasHigh())
    return std::string(low_open ? "(" : "[") + numberText(low) + ", " + numberText(high) + (high_open ? ")" : "]");
  if (hasLow()) return (low_open ? "above " : "at least ") + numberText(low);
  if (hasHigh()) return (high_open ? "below " : "at most ") + numberText(high);
  return "any number";
}

namespace {
OptionSpec makeOption(const std::string& name, ValueKind kind, const std::string& value_name, const std::string& help) {
  OptionSpec o;
  o.name = name;
  o.kind = kind;
  o.value_name = value_name;
  o.help = help;
  return o;
}

OptionSpec& last(std::vector<OptionSpec>& options, const char* what) {
  if (options.empty()) throw std::logic_error(std::string("option table: ") + what + " before any option");
  return options.back();
}
}  // namespace

CommandSpec& CommandSpec::flag(const std::string& option, const std::string& help) {
  options.push_back(makeOption(option, ValueKind::Flag, "", help));
  return *this;
}
CommandSpec& CommandSpec::text(const std::string& option, const std::string& value_name, const std::string& help) {
  options.push_back(makeOption(option, ValueKind::Text, value_name, help));
  return *this;
}
CommandSpec& CommandSpec::integer(const std::string& option, const std::string& value_name, Range r,
                                  const std::string& help) {
  options.push_back(makeOption(option, ValueKind::Integer, value_name, help));
  options.back().range = r;
  return *this;
}
CommandSpec& CommandSpec::real(const std::string& option, const std::string& value_name, Range r,
                               const std::string& help) {
  options.push_back(makeOption(option, ValueKind::Real, value_name, help));
  options.back().range = r;
  return *this;
}
CommandSpec& CommandSpec::choice(const std::string& option, const std::string& value_name,
                                 std::vector<std::string> choices, const std::string& help) {
  options.push_back(makeOption(option, ValueKind::Choice, value_name, help));
  options.back().choices = std::move(choices);
  options.back().complete = CompleteKind::Words;
  options.back().words = options.back().choices;
  return *this;
}
CommandSpec& CommandSpec::positional(const std::string& value_name, std::vector<std::string> choices,
                                     const std::string& help) {
  choice(value_name, value_name, std::move(choices), help);
  options.back().positional = true;
  options.back().required = true;
  return *this;
}
CommandSpec& CommandSpec::required() {
  last(options, "required()").required = true;
  return *this;
}
CommandSpec& CommandSpec::repeatable() {
  last(options, "repeatable()").repeatable = true;
  return *this;
}
CommandSpec& CommandSpec::unit(const std::string& unit_text) {
  last(options, "unit()").unit = unit_text;
  return *this;
}
CommandSpec& CommandSpec::files() {
  last(options, "files()").complete = CompleteKind::Files;
  return *this;
}
CommandSpec& CommandSpec::directories() {
  last(options, "directories()").complete = CompleteKind::Directories;
  return *this;
}
CommandSpec& CommandSpec::words(std::vector<std::string> completion_words) {
  OptionSpec& o = last(options, "words()");
  o.complete = CompleteKind::Words;
  o.words = std::move(completion_words);
  return *this;
}
CommandSpec& CommandSpec::notTogether(const std::string& a, const std::string& b) {
  if (!find(a) || !find(b)) throw std::logic_error("option table of " + name + ": notTogether names an unknown option");
  exclusive.emplace_back(a, b);
  return *this;
}
CommandSpec& CommandSpec::describe(const std::string& text) {
  description = text;
  return *this;
}
CommandSpec& CommandSpec::footnote(const std::string& text) {
  footer = text;
  return *this;
}

const OptionSpec* CommandSpec::find(const std::string& option) const {
  for (const OptionSpec& o : options)
    if (o.name == option) return &o;
  return nullptr;
}

const OptionSpec& ParsedArgs::spec(const std::string& option, ValueKind kind) const {
  const OptionSpec* o = spec_ ? spec_->find(option) : nullptr;
  if (!o) throw std::logic_error("option table has no --" + option);
  const bool textual = kind == ValueKind::Text && o->kind == ValueKind::Choice;
  if (o->kind != kind && !textual) throw std::logic_error("--" + option + " is read as the wrong kind of value");
  return *o;
}

bool ParsedArgs::has(const std::string& option) const {
  if (!spec_ || !spec_->find(option)) throw std::logic_error("option table has no --" + option);
  return values_.count(option) != 0;
}

bool ParsedArgs::flag(const std::string& option) const {
  spec(option, ValueKind::Flag);
  return values_.count(option) != 0;
}

std::string ParsedArgs::text(const std::string& option, const std::string& fallback) const {
  spec(option, ValueKind::Text);
  const auto it = values_.find(option);
  return it == values_.end() ? fallback : it->second.back();
}

double ParsedArgs::real(const std::string& option, double fallback) const {
  spec(option, ValueKind::Real);
  const auto it = values_.find(option);
  double v = fallback;
  if (it != values_.end() && !parseRealText(it->second.back(), &v))
    throw std::logic_error("--" + option + " was not checked");
  return v;
}

long long ParsedArgs::integer(const std::string& option, long long fallback) const {
  spec(option, ValueKind::Integer);
  const auto it = values_.find(option);
  long long v = fallback;
  if (it != values_.end() && !parseIntegerText(it->second.back(), &v))
    throw std::logic_error("--" + option + " was not checked");
  return v;
}

std::vector<std::string> ParsedArgs::all(const std::string& option) const {
  spec(option, ValueKind::Text);
  const auto it = values_.find(option);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

}  // namespace bath::cli
