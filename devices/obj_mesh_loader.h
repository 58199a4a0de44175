// Reads Wavefront OBJ meshes (the body meshes of the simulated back scene) into a TriangleMesh.
#pragma once

#include "devices/triangle_mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace bath {

struct ObjLoadOptions {
  // Multiplies every coordinate: 0.1 for MakeHuman's decimetres, 1 for metres.
  double scale_to_m = 1.0;
  // Faces in groups whose name starts with one of these are dropped (MakeHuman helper geometry).
  std::vector<std::string> skipped_group_prefixes = {"helper-", "joint-"};
};

// Polygons are split into triangle fans; vertices no kept face uses are removed.
// Returns nothing and a one-line *error naming the file on a missing or malformed file.
std::optional<TriangleMesh> loadObjMesh(const std::string& path, const ObjLoadOptions& options, std::string* error);

}  // namespace bath
