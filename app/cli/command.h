// Sub-command registry of bathassist-cli: every cmd_*.cpp registers one command at static-init time,
// with its option table (options.h). main() parses the words against the table before the command
// runs, so a command only ever sees arguments that passed every check of its table.
#pragma once

#include "cli/options.h"
#include "engine/depth_frame.h"
#include "engine/obstacle.h"

#include <string>
#include <vector>

namespace bath {
class Camera;
}

namespace bath::cli {

// Returns the process exit code. Errors go to stderr as one line.
using CommandFn = int (*)(const ParsedArgs& args);
// Builds the command's table. A function rather than a value: tables may list data of other
// translation units (the path library), which is not ready during static initialisation.
using SpecFn = CommandSpec (*)();

struct Command {
  std::string name;
  SpecFn spec;
  CommandFn run;
};

std::vector<Command>& registry();

struct Registrar {
  Registrar(std::string name, SpecFn spec, CommandFn fn) { registry().push_back({std::move(name), spec, fn}); }
};

// Prints "bathassist-cli <cmd>: <message>" to stderr and returns exit code 2.
int fail(const std::string& command, const std::string& message);

// A disk "CX,CY,R[,MARGIN]" or an ellipse "CX,CY,A,B,ANGLE_DEG[,MARGIN]" in canonical units, as the
// --obstacle and --ellipse options of run and plan take them. False and *error (one line naming
// `option` and the text) when it is malformed or lies outside the canonical square.
bool parseDiskOption(const std::string& option, const std::string& text, Obstacle* out, std::string* error);
bool parseEllipseOption(const std::string& option, const std::string& text, Obstacle* out, std::string* error);

// Completion words: the fixed part of every camera spec ("sim:back", "seq:") and the library paths.
std::vector<std::string> cameraWords();
std::vector<std::string> pathWords();

// Collects up to `count` distinct frames from a live, simulated or recorded camera (started and
// stopped here); stops early at the source's end, and on an error or 10 s without a new frame with
// *error set.
std::vector<DepthFramePtr> grabFrames(Camera& camera, long count, std::string* error);

}  // namespace bath::cli
