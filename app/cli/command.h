// Sub-command registry of bathassist-cli: every cmd_*.cpp registers one command at static-init time.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace bath::cli {

using Args = std::vector<std::string>;
// Returns the process exit code. Errors go to stderr as one line.
using CommandFn = std::function<int(const Args& args)>;

struct Command {
  std::string name;
  std::string summary;  // one line for `bathassist-cli --help`
  CommandFn run;
};

std::vector<Command>& registry();

struct Registrar {
  Registrar(std::string name, std::string summary, CommandFn fn) {
    registry().push_back({std::move(name), std::move(summary), std::move(fn)});
  }
};

// Small argument helpers shared by the sub-commands.
// Finds "--name VALUE" (or "--name=VALUE"); returns false when absent.
bool optionValue(const Args& args, const std::string& name, std::string* value);
// All values of a repeatable option.
std::vector<std::string> optionValues(const Args& args, const std::string& name);
bool hasFlag(const Args& args, const std::string& name);
// Parses a number; on failure prints "bathassist-cli: <what>: not a number: <text>" and returns false.
bool parseDouble(const std::string& text, const std::string& what, double* out);
bool parseInt(const std::string& text, const std::string& what, long* out);
// Prints "bathassist-cli <cmd>: <message>" to stderr and returns exit code 2.
int fail(const std::string& command, const std::string& message);

}  // namespace bath::cli
