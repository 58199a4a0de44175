// bathassist-cli: headless sub-commands for researchers and tests.
#include "cli/command.h"
#include "common/closest_name.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

namespace bath::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

int fail(const std::string& command, const std::string& message) {
  std::cerr << "bathassist-cli " << command << ": " << message << "\n";
  return 2;
}

}  // namespace bath::cli

namespace {

std::vector<bath::cli::Command> sortedCommands() {
  auto commands = bath::cli::registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return commands;
}

// The same layout as a command's --help (usage, paragraph, a titled list), for help2man.
void printUsage(std::ostream& out) {
  out << "Usage: bathassist-cli COMMAND [OPTIONS]\n"
         "Headless sub-commands of the assistive bath robot: plan and fit washing paths, stream a routine to\n"
         "an arm, record cameras, reproduce the paper's Table I and report recorded sessions.\n\nCommands:\n";
  for (const auto& c : sortedCommands()) {
    const std::string summary = c.spec().summary;
    out << "  " << c.name << std::string(c.name.size() < 12 ? 12 - c.name.size() : 1, ' ') << summary << "\n";
  }
  out << "\nOptions:\n"
         "  -h,--help   print this help and exit\n"
         "  --version   print the version and exit\n\n"
         "'bathassist-cli COMMAND --help' describes one command.\n";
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
  std::vector<std::string> names;
  for (const auto& c : sortedCommands()) {
    names.push_back(c.name);
    if (c.name != name) continue;
    try {
      const bath::cli::CommandSpec spec = c.spec();
      bath::cli::ParsedArgs args;
      switch (bath::cli::parseArguments(spec, bath::cli::Args(argv + 2, argv + argc), &args, std::cout, std::cerr)) {
        case bath::cli::ParseResult::HelpShown: return 0;
        case bath::cli::ParseResult::Refused: return 2;
        case bath::cli::ParseResult::Run: break;
      }
      return c.run(args);
    } catch (const std::logic_error& e) {
      // An option table and its command disagree: a bug, not bad input.
      std::cerr << "bathassist-cli " << name << ": internal error: " << e.what() << "\n";
      return 70;
    }
  }
  const std::string near = bath::closestName(name, names);
  std::cerr << "bathassist-cli: unknown command \"" << name << "\""
            << (near.empty() ? std::string("") : "; did you mean " + near + "?") << " (see bathassist-cli --help)\n";
  return 2;
}
