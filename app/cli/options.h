// Option tables of bathassist-cli's sub-commands. Each command describes its options once, as data;
// the parser, --help, the bash completion and the tests are all made from that one table, so they
// cannot disagree. This header does not include CLI11: only option_parser.cpp does (CLI11 is a
// large header-only library and costs seconds per translation unit).
#pragma once

#include <limits>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace bath::cli {

using Args = std::vector<std::string>;

enum class ValueKind {
  Flag,     // no value: --rotate
  Text,     // any non-empty text: --out FILE
  Integer,  // a decimal whole number within the option's range
  Real,     // a finite decimal number within the option's range
  Choice,   // one of a fixed list of words
};

// What the bash completion offers after the option.
enum class CompleteKind { Nothing, Files, Directories, Words };

// A numeric range; either end may be missing or open.
struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;
  bool high_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range openClosed(double lo, double hi) { return {lo, hi, true, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  bool contains(double v) const {
    return (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
  }
  bool hasLow() const { return low > -std::numeric_limits<double>::infinity(); }
  bool hasHigh() const { return high < std::numeric_limits<double>::infinity(); }
  // "(0, 86400]", "at least 1", "above 0".
  std::string describe() const;
};

struct OptionSpec {
  std::string name;        // long name without the leading "--"; positionals: the value name
  ValueKind kind = ValueKind::Text;
  std::string value_name;  // "FILE", "S"; empty for a flag
  std::string help;        // may span lines ('\n'); defaults are stated here
  bool required = false;
  bool repeatable = false;  // otherwise a second occurrence is refused
  bool positional = false;  // a bare word (completion's FORMAT), not an --option
  Range range;              // Integer and Real
  std::string unit;         // shown after the range in a refusal: "s", "Hz"
  std::vector<std::string> choices;  // Choice
  CompleteKind complete = CompleteKind::Nothing;
  std::vector<std::string> words;    // CompleteKind::Words (a Choice completes its choices)

  std::string flagText() const { return positional ? name : "--" + name; }
};

// A sub-command: its table plus the words of its --help.
struct CommandSpec {
  std::string name;
  std::string summary;      // one line for `bathassist-cli --help`
  std::string description;  // the paragraph under the usage line
  std::string footer;       // after the options (formats, notes)
  std::vector<OptionSpec> options;
  // Pairs of options that contradict each other: giving both is refused.
  std::vector<std::pair<std::string, std::string>> exclusive;

  CommandSpec(std::string command, std::string one_line) : name(std::move(command)), summary(std::move(one_line)) {}

  // Builders: each adds one option; the modifiers below change the option added last.
  CommandSpec& flag(const std::string& option, const std::string& help);
  CommandSpec& text(const std::string& option, const std::string& value_name, const std::string& help);
  CommandSpec& integer(const std::string& option, const std::string& value_name, Range range, const std::string& help);
  CommandSpec& real(const std::string& option, const std::string& value_name, Range range, const std::string& help);
  CommandSpec& choice(const std::string& option, const std::string& value_name, std::vector<std::string> choices,
                      const std::string& help);
  CommandSpec& positional(const std::string& value_name, std::vector<std::string> choices, const std::string& help);
  CommandSpec& required();
  CommandSpec& repeatable();
  CommandSpec& unit(const std::string& unit_text);
  CommandSpec& files();
  CommandSpec& directories();
  CommandSpec& words(std::vector<std::string> completion_words);
  CommandSpec& notTogether(const std::string& a, const std::string& b);
  CommandSpec& describe(const std::string& text);
  CommandSpec& footnote(const std::string& text);

  const OptionSpec* find(const std::string& option) const;
};

// The arguments of one invocation, checked against its table. Asking for an option the table does
// not have, or as the wrong kind, is a programming error (std::logic_error), caught by the tests
// that run the command.
class ParsedArgs {
 public:
  ParsedArgs() = default;
  explicit ParsedArgs(const CommandSpec* spec) : spec_(spec) {}

  bool has(const std::string& option) const;
  bool flag(const std::string& option) const;
  std::string text(const std::string& option, const std::string& fallback = {}) const;
  double real(const std::string& option, double fallback) const;
  long long integer(const std::string& option, long long fallback) const;
  // Every value of a repeatable option, in the order given.
  std::vector<std::string> all(const std::string& option) const;

  void add(const std::string& option, std::string value) { values_[option].push_back(std::move(value)); }

 private:
  const OptionSpec& spec(const std::string& option, ValueKind kind) const;
  const CommandSpec* spec_ = nullptr;
  std::map<std::string, std::vector<std::string>> values_;
};

enum class ParseResult { Run, HelpShown, Refused };

// Parses `args` (the words after the command name) against `spec`. Run: *parsed holds the values.
// HelpShown: --help was printed to `out`. Refused: one line "bathassist-cli CMD: ..." went to `err`;
// the command must not run (nothing has been opened, sent or recorded yet).
ParseResult parseArguments(const CommandSpec& spec, const Args& args, ParsedArgs* parsed, std::ostream& out,
                           std::ostream& err);

// The --help text of a command (usage, description, options, footer).
std::string helpText(const CommandSpec& spec);

// Strict number syntax shared by the parser and ParsedArgs: the whole text must be a decimal number
// ("0x10", "1e3x", "nan", "inf" and "" are not); false on overflow too.
bool parseIntegerText(const std::string& text, long long* out);
bool parseRealText(const std::string& text, double* out);
// A bound as a person writes it: 86400, 0.005, 4294967295.
std::string numberText(double v);

}  // namespace bath::cli
