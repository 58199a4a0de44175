#include "devices/pcd_file.h"

#include "devices/frame_sequence.h"
#include "devices/lzf.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace bath {
namespace {

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';
  int count = 1;
};

struct PcdHeader {
  std::vector<PcdField> fields;
  int width = 0;
  int height = 0;
  std::size_t points = 0;
  std::string data;
};

double readValue(const std::uint8_t* p, const PcdField& f) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) { float v; std::memcpy(&v, p, 4); return v; }
      if (f.size == 8) { double v; std::memcpy(&v, p, 8); return v; }
      break;
    case 'U':
      if (f.size == 1) return *p;
      if (f.size == 2) { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      break;
    case 'I':
      if (f.size == 1) return static_cast<std::int8_t>(*p);
      if (f.size == 2) { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      if (f.size == 4) { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      break;
  }
  return std::nan("");
}

// Least-squares fit of u = f·(x/z) + c over the valid points, per image axis.
bool fitIntrinsics(const std::vector<Eigen::Vector3f>& points, int width, int height, Intrinsics* k) {
  Eigen::Matrix2d au = Eigen::Matrix2d::Zero(), av = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bu = Eigen::Vector2d::Zero(), bv = Eigen::Vector2d::Zero();
  std::size_t n = 0;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3f& p = points[static_cast<std::size_t>(v) * width + u];
      if (!(p.z() > 0.0f) || !p.allFinite()) continue;
      const double a = p.x() / p.z(), b = p.y() / p.z();
      au += Eigen::Matrix2d{{a * a, a}, {a, 1.0}};
      bu += Eigen::Vector2d(a * u, u);
      av += Eigen::Matrix2d{{b * b, b}, {b, 1.0}};
      bv += Eigen::Vector2d(b * v, v);
      ++n;
    }
  }
  if (n < 100) return false;
  const Eigen::Vector2d su = au.ldlt().solve(bu), sv = av.ldlt().solve(bv);
  // To a thousandth of a pixel: clouds of one camera then get identical intrinsics, not ones that
  // differ in the sixth decimal (which a recording would refuse as a change of camera).
  auto snap = [](double x) { return std::round(x * 1000.0) / 1000.0; };
  *k = {width, height, snap(su[0]), snap(sv[0]), snap(su[1]), snap(sv[1])};
  return k->plausible();
}

}  // namespace

std::shared_ptr<DepthFrame> readPcdDepth(const std::string& path, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open PCD file";
    return nullptr;
  }
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return parsePcdDepth(bytes.str(), path, error);
}

std::shared_ptr<DepthFrame> parsePcdDepth(const std::string& bytes, const std::string& path, std::string* error) {
  auto fail = [&](const std::string& why) -> std::shared_ptr<DepthFrame> {
    if (error) *error = path + ": " + why;
    return nullptr;
  };
  std::istringstream in(bytes);
  PcdHeader h;
  std::string line;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  std::vector<std::string> names;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "FIELDS") { std::string n; while (s >> n) names.push_back(n); }
    else if (key == "SIZE") { int v; while (s >> v) sizes.push_back(v); }
    else if (key == "TYPE") { char c; while (s >> c) types.push_back(c); }
    else if (key == "COUNT") { int v; while (s >> v) counts.push_back(v); }
    else if (key == "WIDTH") s >> h.width;
    else if (key == "HEIGHT") s >> h.height;
    else if (key == "POINTS") s >> h.points;
    else if (key == "DATA") { s >> h.data; break; }
  }
  if (h.data.empty()) return fail("not a PCD file (no DATA line)");
  if (names.empty() || sizes.size() != names.size() || types.size() != names.size())
    return fail("FIELDS, SIZE and TYPE lines do not match");
  if (counts.empty()) counts.assign(names.size(), 1);
  if (counts.size() != names.size()) return fail("COUNT line does not match FIELDS");
  if (h.width <= 0 || h.height <= 1) return fail("not an organized cloud (HEIGHT must be > 1)");
  if (h.points != static_cast<std::size_t>(h.width) * h.height) return fail("POINTS is not WIDTH x HEIGHT");
  if (h.width > 8192 || h.height > 8192) return fail("implausibly large cloud for a depth camera");
  std::size_t point_step = 0;
  std::size_t values_per_point = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (sizes[i] <= 0 || counts[i] <= 0) return fail("bad SIZE or COUNT");
    // Bounded so that point_step x POINTS cannot overflow (PCL's own fields are at most 8 bytes x a
    // few hundred, e.g. a 308-value feature histogram).
    if (sizes[i] > 8 || counts[i] > 65536) return fail("implausible SIZE or COUNT of field \"" + names[i] + "\"");
    values_per_point += static_cast<std::size_t>(counts[i]);
    h.fields.push_back({names[i], sizes[i], types[i], counts[i]});
    point_step += static_cast<std::size_t>(sizes[i]) * counts[i];
  }
  if (point_step > (std::size_t{1} << 20)) return fail("implausibly many fields per point");
  int fx = -1, fy = -1, fz = -1;
  std::vector<std::size_t> offset(h.fields.size());
  std::size_t acc = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    offset[i] = acc;
    acc += static_cast<std::size_t>(h.fields[i].size) * h.fields[i].count;
    if (h.fields[i].name == "x") fx = static_cast<int>(i);
    if (h.fields[i].name == "y") fy = static_cast<int>(i);
    if (h.fields[i].name == "z") fz = static_cast<int>(i);
  }
  if (fx < 0 || fy < 0 || fz < 0) return fail("needs x, y and z fields");
  const int xyz[3] = {fx, fy, fz};

  // Whether the data can be there at all is checked before the points are allocated: a header may
  // claim 8192 x 8192 points in a file of a few bytes.
  const auto data_start = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
  const std::size_t data_bytes = bytes.size() - std::min(bytes.size(), data_start);
  // ascii: at least one character and a separator per value (the very last needs no separator).
  if (h.data == "ascii" && (data_bytes + 1) / 2 / values_per_point < h.points)
    return fail("truncated: " + std::to_string(data_bytes) + " data bytes cannot hold " + std::to_string(h.points) + " points");
  if (h.data == "binary" && data_bytes / point_step < h.points)
    return fail("truncated: " + std::to_string(data_bytes) + " of " + std::to_string(point_step * h.points) + " data bytes");
  // LZF expands at most 88-fold (see lzfDecompress).
  if (h.data == "binary_compressed" && point_step * h.points / 88 > data_bytes)
    return fail("truncated: " + std::to_string(data_bytes) + " compressed bytes cannot hold " +
                std::to_string(point_step * h.points) + " data bytes");
  std::vector<Eigen::Vector3f> points(h.points);
  if (h.data == "ascii") {
    std::vector<double> values;
    for (std::size_t p = 0; p < h.points; ++p) {
      if (!std::getline(in, line)) return fail("truncated: " + std::to_string(p) + " of " + std::to_string(h.points) + " points");
      std::istringstream s(line);
      values.clear();
      std::string tok;
      while (s >> tok) values.push_back(std::strtod(tok.c_str(), nullptr));  // "nan" parses as NaN
      std::size_t col = 0;
      for (std::size_t i = 0; i < h.fields.size(); ++i) {
        for (int k = 0; k < 3; ++k)
          if (xyz[k] == static_cast<int>(i)) {
            if (col >= values.size()) return fail("line " + std::to_string(p + 1) + " of the data has too few values");
            points[p][k] = static_cast<float>(values[col]);
          }
        col += static_cast<std::size_t>(h.fields[i].count);
      }
    }
  } else if (h.data == "binary" || h.data == "binary_compressed") {
    std::vector<std::uint8_t> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::uint8_t> data;
    const std::size_t expected = point_step * h.points;
    if (h.data == "binary") {
      if (raw.size() < expected) return fail("truncated: " + std::to_string(raw.size()) + " of " + std::to_string(expected) + " data bytes");
      for (std::size_t p = 0; p < h.points; ++p)
        for (int k = 0; k < 3; ++k)
          points[p][k] = static_cast<float>(readValue(raw.data() + p * point_step + offset[static_cast<std::size_t>(xyz[k])], h.fields[static_cast<std::size_t>(xyz[k])]));
    } else {
      if (raw.size() < 8) return fail("truncated: no compressed block sizes");
      std::uint32_t compressed = 0, uncompressed = 0;
      std::memcpy(&compressed, raw.data(), 4);
      std::memcpy(&uncompressed, raw.data() + 4, 4);
      if (uncompressed != expected) return fail("compressed block holds " + std::to_string(uncompressed) + " bytes, the header needs " + std::to_string(expected));
      if (raw.size() - 8 < compressed) return fail("truncated: " + std::to_string(raw.size() - 8) + " of " + std::to_string(compressed) + " compressed bytes");
      if (!lzfDecompress(raw.data() + 8, compressed, uncompressed, &data)) return fail("corrupt LZF data");
      // Decompressed data is field by field (all x, then all y, ...), not point by point.
      for (int k = 0; k < 3; ++k) {
        const auto fi = static_cast<std::size_t>(xyz[k]);
        const PcdField& f = h.fields[fi];
        const std::size_t field_start = offset[fi] * h.points;
        const std::size_t step = static_cast<std::size_t>(f.size) * f.count;
        for (std::size_t p = 0; p < h.points; ++p) points[p][k] = static_cast<float>(readValue(data.data() + field_start + p * step, f));
      }
    }
  } else {
    return fail("unknown DATA encoding \"" + h.data + "\"");
  }

  auto frame = std::make_shared<DepthFrame>();
  frame->depth_m.resize(h.points);
  for (std::size_t p = 0; p < h.points; ++p) {
    const float z = points[p].z();
    frame->depth_m[p] = (std::isfinite(z) && z > 0.0f) ? z : DepthFrame::kNoReturn;
  }
  if (!checkHasDepth(*frame, path, error)) return nullptr;
  if (!fitIntrinsics(points, h.width, h.height, &frame->intrinsics))
    return fail("too few valid points to recover the camera intrinsics");
  return frame;
}

bool writePcdDepth(const std::string& path, const DepthFrame& frame, PcdEncoding encoding, std::string* error) {
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    if (error) *error = path + ": cannot create PCD file";
    return false;
  }
  const std::size_t n = frame.depth_m.size();
  std::vector<float> xyz(3 * n);
  const float nan = DepthFrame::kNoReturn;
  for (int v = 0; v < frame.height(); ++v)
    for (int u = 0; u < frame.width(); ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width() + u;
      const float z = frame.depth_m[i];
      if (std::isfinite(z)) {
        const Eigen::Vector3d p = frame.intrinsics.backProject(u, v, z);
        xyz[3 * i] = static_cast<float>(p.x());
        xyz[3 * i + 1] = static_cast<float>(p.y());
        xyz[3 * i + 2] = z;
      } else {
        xyz[3 * i] = xyz[3 * i + 1] = xyz[3 * i + 2] = nan;
      }
    }
  const char* names[] = {"ascii", "binary", "binary_compressed"};
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      << "WIDTH " << frame.width() << "\nHEIGHT " << frame.height() << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n
      << "\nDATA " << names[static_cast<int>(encoding)] << "\n";
  if (encoding == PcdEncoding::Ascii) {
    out.precision(9);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        const float value = xyz[3 * i + static_cast<std::size_t>(k)];
        if (std::isfinite(value)) out << value; else out << "nan";
        out << (k < 2 ? ' ' : '\n');
      }
    }
  } else if (encoding == PcdEncoding::Binary) {
    out.write(reinterpret_cast<const char*>(xyz.data()), static_cast<std::streamsize>(xyz.size() * sizeof(float)));
  } else {
    std::vector<float> soa(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < 3; ++k) soa[k * n + i] = xyz[3 * i + k];
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(soa.data());
    const std::vector<std::uint8_t> packed = lzfCompress(bytes, soa.size() * sizeof(float));
    const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()), static_cast<std::uint32_t>(soa.size() * sizeof(float))};
    out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
    out.write(reinterpret_cast<const char*>(packed.data()), static_cast<std::streamsize>(packed.size()));
  }
  if (!out) {
    if (error) *error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace bath
