// The library of washing paths in canonical space, by name.
#pragma once

#include "engine/canonical_path.h"

#include <optional>
#include <string>
#include <vector>

namespace bath {

struct PathInfo {
  std::string name;
  std::string summary;  // one line, names the parameters
};

// Every library path name with a one-line description.
std::vector<PathInfo> libraryPaths();

// Builds a library path with its default parameters; nullopt and *error set for an unknown name.
std::optional<CanonicalPath> makeLibraryPath(const std::string& name, std::string* error);

}  // namespace bath
