#include "devices/obj_mesh_loader.h"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bath {
namespace {

bool skipped(const std::string& group, const ObjLoadOptions& options) {
  for (const auto& prefix : options.skipped_group_prefixes)
    if (group.rfind(prefix, 0) == 0) return true;
  return false;
}

// "12", "12/3", "12/3/4", "12//4" -> 12 (1-based, negative = relative to the end).
bool parseIndex(const std::string& token, long vertex_count, long* index0) {
  long value = 0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  const char* slash = begin;
  while (slash != end && *slash != '/') ++slash;
  const auto [ptr, ec] = std::from_chars(begin, slash, value);
  if (ec != std::errc() || ptr != slash || value == 0) return false;
  const long i = value > 0 ? value - 1 : vertex_count + value;
  if (i < 0 || i >= vertex_count) return false;
  *index0 = i;
  return true;
}

}  // namespace

std::optional<TriangleMesh> loadObjMesh(const std::string& path, const ObjLoadOptions& options, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = path + ": cannot open mesh file";
    return std::nullopt;
  }
  std::vector<Eigen::Vector3f> all_vertices;
  std::vector<Eigen::Vector3i> faces;
  std::string line;
  std::string group;
  long line_number = 0;
  std::vector<long> polygon;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.size() < 2) continue;
    if (line[0] == 'v' && line[1] == ' ') {
      const char* p = line.c_str() + 2;
      char* end = nullptr;
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k) {
        v[k] = static_cast<float>(std::strtod(p, &end) * options.scale_to_m);
        if (end == p) {
          if (error) *error = path + ":" + std::to_string(line_number) + ": vertex needs three numbers";
          return std::nullopt;
        }
        p = end;
      }
      all_vertices.push_back(v);
    } else if ((line[0] == 'g' || line[0] == 'o') && line[1] == ' ') {
      group = line.substr(2);
      while (!group.empty() && (group.back() == '\r' || group.back() == ' ')) group.pop_back();
    } else if (line[0] == 'f' && line[1] == ' ') {
      if (skipped(group, options)) continue;
      std::istringstream tokens(line.substr(2));
      std::string token;
      polygon.clear();
      while (tokens >> token) {
        long i = 0;
        if (!parseIndex(token, static_cast<long>(all_vertices.size()), &i)) {
          if (error) *error = path + ":" + std::to_string(line_number) + ": bad face index \"" + token + "\"";
          return std::nullopt;
        }
        polygon.push_back(i);
      }
      if (polygon.size() < 3) {
        if (error) *error = path + ":" + std::to_string(line_number) + ": a face needs at least three vertices";
        return std::nullopt;
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
        faces.emplace_back(static_cast<int>(polygon[0]), static_cast<int>(polygon[k]), static_cast<int>(polygon[k + 1]));
    }
  }
  if (faces.empty()) {
    if (error) *error = path + ": no faces (outside skipped groups) in mesh file";
    return std::nullopt;
  }
  // Keep only the vertices the kept faces use, so bounds describe the skin alone.
  std::vector<int> remap(all_vertices.size(), -1);
  TriangleMesh mesh;
  for (auto& f : faces) {
    for (int k = 0; k < 3; ++k) {
      int& r = remap[static_cast<std::size_t>(f[k])];
      if (r < 0) {
        r = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(all_vertices[static_cast<std::size_t>(f[k])]);
      }
      f[k] = r;
    }
  }
  mesh.triangles = std::move(faces);
  return mesh;
}

}  // namespace bath
