// bathassist-cli: headless sub-commands for researchers and tests.
#include "cli/command.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace bath::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

bool optionValue(const Args& args, const std::string& name, std::string* value) {
  const std::string flag = "--" + name;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == flag && i + 1 < args.size()) {
      *value = args[i + 1];
      return true;
    }
    if (args[i].rfind(flag + "=", 0) == 0) {
      *value = args[i].substr(flag.size() + 1);
      return true;
    }
  }
  return false;
}

std::vector<std::string> optionValues(const Args& args, const std::string& name) {
  const std::string flag = "--" + name;
  std::vector<std::string> values;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == flag && i + 1 < args.size()) values.push_back(args[++i]);
    else if (args[i].rfind(flag + "=", 0) == 0) values.push_back(args[i].substr(flag.size() + 1));
  }
  return values;
}

bool hasFlag(const Args& args, const std::string& name) {
  return std::find(args.begin(), args.end(), "--" + name) != args.end();
}

bool parseDouble(const std::string& text, const std::string& what, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    std::cerr << "bathassist-cli: " << what << ": not a number: " << text << "\n";
    return false;
  }
  *out = v;
  return true;
}

bool parseInt(const std::string& text, const std::string& what, long* out) {
  long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
    std::cerr << "bathassist-cli: " << what << ": not a whole number: " << text << "\n";
    return false;
  }
  *out = v;
  return true;
}

int fail(const std::string& command, const std::string& message) {
  std::cerr << "bathassist-cli " << command << ": " << message << "\n";
  return 2;
}

}  // namespace bath::cli

namespace {

void printUsage(std::ostream& out) {
  auto commands = bath::cli::registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  out << "usage: bathassist-cli COMMAND [OPTIONS]\n\ncommands:\n";
  for (const auto& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 10 ? 10 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  out << "\n'bathassist-cli COMMAND --help' describes one command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "bathassist-cli " BATH_VERSION "\n";
    return 0;
  }
  for (const auto& c : bath::cli::registry()) {
    if (c.name == name) return c.run(bath::cli::Args(argv + 2, argv + argc));
  }
  std::cerr << "bathassist-cli: unknown command \"" << name << "\" (see bathassist-cli --help)\n";
  return 2;
}
