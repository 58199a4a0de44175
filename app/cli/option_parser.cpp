// The one translation unit that includes CLI11 (~8 s to compile on its own): every sub-command's
// table is turned into a CLI::App here. CLI11 splits the words (--name VALUE, --name=VALUE, "--"),
// recognises the table's options, collects their values and lays out --help; the checks whose
// refusals must name the option in one line (unknown options with a suggestion, stray words,
// repeats, number syntax and ranges, choices, required options, contradictions) are done below on
// what it collected, so the message and its order are ours, not the library's.
#include "cli/options.h"

#include "common/closest_name.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <sstream>

namespace bath::cli {
namespace {

std::string join(const std::vector<std::string>& words, const std::string& sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

// What follows the option's name in --help and in the usage line: its value, "..." when it may be
// repeated.
std::string valueText(const OptionSpec& o) {
  if (o.kind == ValueKind::Flag) return "";
  std::string text = o.value_name.empty() ? join(o.choices, "|") : o.value_name;
  if (o.repeatable) text += " ...";
  return text;
}

std::string usageLine(const CommandSpec& spec) {
  std::string line = "Usage: bathassist-cli " + spec.name;
  for (const OptionSpec& o : spec.options)
    if (o.required && !o.positional) line += " --" + o.name + " " + valueText(o);
  line += " [OPTIONS]";
  for (const OptionSpec& o : spec.options)
    if (o.positional) line += " " + o.name;
  return line + "\n";
}

// CLI11's layout of the option list, with the usage line first and the description under it, so
// that help2man finds a synopsis, a paragraph and an "Options:" section.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(const CommandSpec& spec) : spec_(spec) { column_width(32); }
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode mode) const override {
    std::ostringstream out;
    out << usageLine(spec_);
    if (!spec_.description.empty()) out << spec_.description << (spec_.description.back() == '\n' ? "" : "\n");
    out << make_positionals(app) << make_groups(app, mode);
    if (!spec_.footer.empty()) out << "\n" << spec_.footer << (spec_.footer.back() == '\n' ? "" : "\n");
    return out.str();
  }

 private:
  const CommandSpec& spec_;
};

std::string optionHelp(const OptionSpec& o) {
  std::string help = o.help;
  if (o.required) help += " (required)";
  return help;
}

// Builds the CLI::App of a table; `given` receives each table option's CLI11 handle.
std::unique_ptr<CLI::App> makeApp(const CommandSpec& spec, std::vector<CLI::Option*>* given) {
  auto app = std::make_unique<CLI::App>(spec.summary, "bathassist-cli " + spec.name);
  app->formatter(std::make_shared<HelpFormatter>(spec));
  app->allow_extras(true);  // unknown words are reported by parseArguments, with a suggestion
  app->set_help_flag("-h,--help", "print this help and exit");
  for (const OptionSpec& o : spec.options) {
    CLI::Option* opt = nullptr;
    if (o.kind == ValueKind::Flag) {
      opt = app->add_flag("--" + o.name)->description(optionHelp(o));
      opt->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    } else {
      opt = app->add_option(o.positional ? o.name : "--" + o.name)->description(optionHelp(o));
      opt->expected(1)->allow_extra_args(false)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
      opt->option_text(valueText(o));
    }
    given->push_back(opt);
  }
  return app;
}

std::vector<std::string> optionNames(const CommandSpec& spec) {
  std::vector<std::string> names{"--help"};
  for (const OptionSpec& o : spec.options)
    if (!o.positional) names.push_back("--" + o.name);
  return names;
}

// The first refusal of one given value, or "".
std::string checkValue(const OptionSpec& o, const std::string& value) {
  const std::string shown = o.flagText() + " " + (value.find(' ') == std::string::npos ? value : "\"" + value + "\"");
  if (value.empty()) return o.flagText() + ": empty value (expected " + valueText(o) + ")";
  const std::string unit = o.unit.empty() ? "" : " " + o.unit;
  const std::string within = (o.range.hasLow() && o.range.hasHigh() ? "in " : "") + o.range.describe() + unit;
  switch (o.kind) {
    case ValueKind::Integer: {
      long long v = 0;
      if (!parseIntegerText(value, &v)) {
        double d = 0.0;
        return parseRealText(value, &d) && value.find_first_of(".eE") == std::string::npos
                   ? shown + ": out of range: must be " + within  // a whole number past long long
                   : shown + ": not a whole number (expected " + o.value_name + ")";
      }
      if (!o.range.contains(static_cast<double>(v))) return shown + ": out of range: must be " + within;
      return "";
    }
    case ValueKind::Real: {
      double v = 0.0;
      if (!parseRealText(value, &v)) return shown + ": not a number (expected " + o.value_name + ")";
      if (!o.range.contains(v)) return shown + ": out of range: must be " + within;
      return "";
    }
    case ValueKind::Choice: {
      if (std::find(o.choices.begin(), o.choices.end(), value) != o.choices.end()) return "";
      const std::string near = closestName(value, o.choices);
      return shown + ": not one of " + join(o.choices, ", ") + (near.empty() ? "" : "; did you mean " + near + "?");
    }
    case ValueKind::Text:
    case ValueKind::Flag:
      return "";
  }
  return "";
}

}  // namespace

std::string helpText(const CommandSpec& spec) {
  std::vector<CLI::Option*> given;
  const auto app = makeApp(spec, &given);
  return app->help();
}

ParseResult parseArguments(const CommandSpec& spec, const Args& args, ParsedArgs* parsed, std::ostream& out,
                           std::ostream& err) {
  const std::string prefix = "bathassist-cli " + spec.name + ": ";
  auto refuse = [&](const std::string& message) {
    err << prefix << message << "\n";
    return ParseResult::Refused;
  };
  // What CLI11 accepts but a person cannot have meant: a value on a flag ("--rotate=no" would
  // silently rotate), "--name=" with nothing after it, and a valued option as the last word (its
  // own message would be "1 required S missing").
  for (std::size_t i = 0; i < args.size() && args[i] != "--"; ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) continue;
    const std::size_t eq = a.find('=');
    const OptionSpec* o = spec.find(a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2));
    if (!o || o->positional) continue;
    if (o->kind == ValueKind::Flag && eq != std::string::npos) return refuse(o->flagText() + " takes no value");
    if (eq + 1 == a.size()) return refuse(o->flagText() + ": empty value (expected " + valueText(*o) + ")");
    if (o->kind != ValueKind::Flag && eq == std::string::npos && i + 1 == args.size())
      return refuse(o->flagText() + " needs a value (" + valueText(*o) + ")");
  }

  std::vector<CLI::Option*> given;
  const auto app = makeApp(spec, &given);
  try {
    app->parse(std::vector<std::string>(args.rbegin(), args.rend()));
  } catch (const CLI::CallForHelp&) {
    out << app->help();
    return ParseResult::HelpShown;
  } catch (const CLI::ParseError& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    return refuse(what);
  }

  std::vector<std::string> extra = app->remaining();
  const bool after_separator = !extra.empty() && extra.front() == "--";
  if (after_separator) extra.erase(extra.begin());
  if (!extra.empty()) {
    const std::string& word = extra.front();
    if (!after_separator && word.size() > 1 && word[0] == '-') {
      const std::string name = word.substr(0, word.find('='));
      const std::string near = closestName(name, optionNames(spec));
      return refuse("unknown option " + name + (near.empty() ? "; see --help" : "; did you mean " + near + "?"));
    }
    return refuse("unexpected argument \"" + word + "\" (" + spec.name + " takes " +
                  (std::any_of(spec.options.begin(), spec.options.end(), [](const OptionSpec& o) { return o.positional; })
                       ? "one word and options"
                       : "only options") +
                  "; see --help)");
  }

  for (std::size_t k = 0; k < spec.options.size(); ++k) {
    const OptionSpec& o = spec.options[k];
    const std::size_t n = o.kind == ValueKind::Flag ? given[k]->count() : given[k]->results().size();
    if (n > 1 && !o.repeatable) return refuse(o.flagText() + " given " + std::to_string(n) + " times; it may be given once");
  }
  ParsedArgs result(&spec);
  for (std::size_t k = 0; k < spec.options.size(); ++k) {
    const OptionSpec& o = spec.options[k];
    if (o.kind == ValueKind::Flag) {
      if (given[k]->count() > 0) result.add(o.name, "");
      continue;
    }
    for (const std::string& value : given[k]->results()) {
      const std::string problem = checkValue(o, value);
      if (!problem.empty()) return refuse(problem);
      result.add(o.name, value);
    }
  }
  for (std::size_t k = 0; k < spec.options.size(); ++k) {
    const OptionSpec& o = spec.options[k];
    if (o.required && given[k]->count() == 0)
      return refuse((o.positional ? o.name : o.flagText() + " " + valueText(o)) + " is required (see --help)");
  }
  for (const auto& [a, b] : spec.exclusive) {
    if (result.has(a) && result.has(b)) return refuse("--" + a + " and --" + b + ": give one or the other, not both");
  }
  *parsed = std::move(result);
  return ParseResult::Run;
}

}  // namespace bath::cli
