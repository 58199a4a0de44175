#include "devices/dds/ros2_type_hash.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

namespace bath {
namespace {

// type_description_interfaces/msg/FieldType ids. A fixed array adds 48, a bounded sequence 96,
// an unbounded sequence 144 to the element's id.
enum FieldTypeId : int {
  kNested = 1, kInt8 = 2, kUint8 = 3, kInt16 = 4, kUint16 = 5, kInt32 = 6, kUint32 = 7, kInt64 = 8, kUint64 = 9,
  kFloat = 10, kDouble = 11, kBoolean = 15, kString = 17,
};
constexpr int kArray = 48;
constexpr int kUnboundedSequence = 144;

struct Field {
  const char* name;
  int type_id;
  int capacity = 0;  // the length of a fixed array
  const char* nested = "";
};
struct Type {
  const char* name;
  std::vector<Field> fields;
};

const char* const kTime = "builtin_interfaces/msg/Time";
const char* const kDuration = "builtin_interfaces/msg/Duration";
const char* const kHeader = "std_msgs/msg/Header";
const char* const kColor = "std_msgs/msg/ColorRGBA";
const char* const kPoint = "geometry_msgs/msg/Point";
const char* const kQuaternion = "geometry_msgs/msg/Quaternion";
const char* const kPose = "geometry_msgs/msg/Pose";
const char* const kPoseStamped = "geometry_msgs/msg/PoseStamped";
const char* const kVector3 = "geometry_msgs/msg/Vector3";
const char* const kTransform = "geometry_msgs/msg/Transform";
const char* const kTransformStamped = "geometry_msgs/msg/TransformStamped";
const char* const kRoi = "sensor_msgs/msg/RegionOfInterest";
const char* const kCompressedImage = "sensor_msgs/msg/CompressedImage";
const char* const kUv = "visualization_msgs/msg/UVCoordinate";
const char* const kMeshFile = "visualization_msgs/msg/MeshFile";
const char* const kMarker = "visualization_msgs/msg/Marker";

std::vector<Type> commonTypes() {
  return {
      {kTime, {{"sec", kInt32}, {"nanosec", kUint32}}},
      {kDuration, {{"sec", kInt32}, {"nanosec", kUint32}}},
      {kHeader, {{"stamp", kNested, 0, kTime}, {"frame_id", kString}}},
      {"std_msgs/msg/String", {{"data", kString}}},
      {kColor, {{"r", kFloat}, {"g", kFloat}, {"b", kFloat}, {"a", kFloat}}},
      {kPoint, {{"x", kDouble}, {"y", kDouble}, {"z", kDouble}}},
      {kQuaternion, {{"x", kDouble}, {"y", kDouble}, {"z", kDouble}, {"w", kDouble}}},
      {kPose, {{"position", kNested, 0, kPoint}, {"orientation", kNested, 0, kQuaternion}}},
      {kPoseStamped, {{"header", kNested, 0, kHeader}, {"pose", kNested, 0, kPose}}},
      {"geometry_msgs/msg/PoseArray",
       {{"header", kNested, 0, kHeader}, {"poses", kNested + kUnboundedSequence, 0, kPose}}},
      {kVector3, {{"x", kDouble}, {"y", kDouble}, {"z", kDouble}}},
      {kTransform, {{"translation", kNested, 0, kVector3}, {"rotation", kNested, 0, kQuaternion}}},
      {kTransformStamped,
       {{"header", kNested, 0, kHeader}, {"child_frame_id", kString}, {"transform", kNested, 0, kTransform}}},
      {"nav_msgs/msg/Path",
       {{"header", kNested, 0, kHeader}, {"poses", kNested + kUnboundedSequence, 0, kPoseStamped}}},
      {"tf2_msgs/msg/TFMessage", {{"transforms", kNested + kUnboundedSequence, 0, kTransformStamped}}},
      {kRoi,
       {{"x_offset", kUint32}, {"y_offset", kUint32}, {"height", kUint32}, {"width", kUint32},
        {"do_rectify", kBoolean}}},
      {"sensor_msgs/msg/Image",
       {{"header", kNested, 0, kHeader},
        {"height", kUint32},
        {"width", kUint32},
        {"encoding", kString},
        {"is_bigendian", kUint8},
        {"step", kUint32},
        {"data", kUint8 + kUnboundedSequence}}},
      {"sensor_msgs/msg/CameraInfo",
       {{"header", kNested, 0, kHeader},
        {"height", kUint32},
        {"width", kUint32},
        {"distortion_model", kString},
        {"d", kDouble + kUnboundedSequence},
        {"k", kDouble + kArray, 9},
        {"r", kDouble + kArray, 9},
        {"p", kDouble + kArray, 12},
        {"binning_x", kUint32},
        {"binning_y", kUint32},
        {"roi", kNested, 0, kRoi}}},
      {kCompressedImage, {{"header", kNested, 0, kHeader}, {"format", kString}, {"data", kUint8 + kUnboundedSequence}}},
      {kUv, {{"u", kFloat}, {"v", kFloat}}},
      {kMeshFile, {{"filename", kString}, {"data", kUint8 + kUnboundedSequence}}},
  };
}

Type marker(Ros2Layout layout) {
  std::vector<Field> f = {{"header", kNested, 0, kHeader},      {"ns", kString},
                          {"id", kInt32},                       {"type", kInt32},
                          {"action", kInt32},                   {"pose", kNested, 0, kPose},
                          {"scale", kNested, 0, kVector3},      {"color", kNested, 0, kColor},
                          {"lifetime", kNested, 0, kDuration},  {"frame_locked", kBoolean},
                          {"points", kNested + kUnboundedSequence, 0, kPoint},
                          {"colors", kNested + kUnboundedSequence, 0, kColor}};
  if (layout == Ros2Layout::Jazzy) {
    f.push_back({"texture_resource", kString});
    f.push_back({"texture", kNested, 0, kCompressedImage});
    f.push_back({"uv_coordinates", kNested + kUnboundedSequence, 0, kUv});
  }
  f.push_back({"text", kString});
  f.push_back({"mesh_resource", kString});
  if (layout == Ros2Layout::Jazzy) f.push_back({"mesh_file", kNested, 0, kMeshFile});
  f.push_back({"mesh_use_embedded_materials", kBoolean});
  return {kMarker, f};
}

std::map<std::string, Type> registry(Ros2Layout layout) {
  std::map<std::string, Type> types;
  for (Type& t : commonTypes()) types.emplace(t.name, std::move(t));
  Type m = marker(layout);
  types.emplace(m.name, std::move(m));
  return types;
}

// JSON string literal as json.dumps(ensure_ascii=True) writes it; the names here are plain ASCII
// identifiers, so only the quotes and backslashes could need escaping.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string typeJson(const Type& t) {
  std::string out = "{\"type_name\": " + quoted(t.name) + ", \"fields\": [";
  for (std::size_t i = 0; i < t.fields.size(); ++i) {
    const Field& f = t.fields[i];
    if (i > 0) out += ", ";
    out += "{\"name\": " + quoted(f.name) + ", \"type\": {\"type_id\": " + std::to_string(f.type_id) +
           ", \"capacity\": " + std::to_string(f.capacity) + ", \"string_capacity\": 0, \"nested_type_name\": " +
           quoted(f.nested) + "}}";
  }
  return out + "]}";
}

bool collect(const std::map<std::string, Type>& types, const std::string& name, std::set<std::string>* seen) {
  const auto it = types.find(name);
  if (it == types.end()) return false;
  for (const Field& f : it->second.fields) {
    if (*f.nested == '\0' || seen->count(f.nested)) continue;
    seen->insert(f.nested);
    if (!collect(types, f.nested, seen)) return false;
  }
  return true;
}

// SHA-256 from FIPS 180-4.
constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5, 0xd807aa98,
    0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786,
    0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8,
    0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13,
    0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819,
    0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a,
    0x5b9cca4f, 0x682e6ff3, 0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
    0xc67178f2};

std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

}  // namespace

std::string sha256Hex(const std::string& bytes) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string msg = bytes;
  const std::uint64_t bit_length = static_cast<std::uint64_t>(bytes.size()) * 8;
  msg += static_cast<char>(0x80);
  while (msg.size() % 64 != 56) msg += '\0';
  for (int i = 7; i >= 0; --i) msg += static_cast<char>((bit_length >> (8 * i)) & 0xff);
  for (std::size_t block = 0; block < msg.size(); block += 64) {
    std::array<std::uint32_t, 64> w{};
    for (int i = 0; i < 16; ++i) {
      const auto* p = reinterpret_cast<const unsigned char*>(msg.data() + block + 4 * static_cast<std::size_t>(i));
      w[static_cast<std::size_t>(i)] = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                                       (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
    }
    for (std::size_t i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (std::size_t i = 0; i < 64; ++i) {
      const std::uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kRound[i] + w[i];
      const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  std::string hex;
  char buf[9];
  for (std::uint32_t v : h) {
    std::snprintf(buf, sizeof buf, "%08x", v);
    hex += buf;
  }
  return hex;
}

Ros2Layout ros2LayoutFor(const char* ros_distro) {
  if (ros_distro == nullptr || *ros_distro == '\0') return Ros2Layout::Humble;
  for (const char* older : {"foxy", "galactic", "humble"})
    if (std::strcmp(ros_distro, older) == 0) return Ros2Layout::Humble;
  return Ros2Layout::Jazzy;
}

Ros2Layout ros2LayoutFromEnvironment() { return ros2LayoutFor(std::getenv("ROS_DISTRO")); }

std::string ros2TypeDescriptionJson(const std::string& type_name, Ros2Layout layout) {
  const std::map<std::string, Type> types = registry(layout);
  const auto it = types.find(type_name);
  if (it == types.end()) return {};
  std::set<std::string> referenced;  // sorted by name, as REP-2016 orders them
  if (!collect(types, type_name, &referenced)) return {};
  std::string out = "{\"type_description\": " + typeJson(it->second) + ", \"referenced_type_descriptions\": [";
  bool first = true;
  for (const std::string& name : referenced) {
    if (!first) out += ", ";
    first = false;
    out += typeJson(types.at(name));
  }
  return out + "]}";
}

std::string ros2TypeHash(const std::string& type_name, Ros2Layout layout) {
  const std::string json = ros2TypeDescriptionJson(type_name, layout);
  return json.empty() ? std::string() : "RIHS01_" + sha256Hex(json);
}

std::string ros2TypeHashUserData(const std::string& type_name, Ros2Layout layout) {
  const std::string hash = ros2TypeHash(type_name, layout);
  return hash.empty() ? std::string() : "typehash=" + hash + ";";
}

}  // namespace bath
