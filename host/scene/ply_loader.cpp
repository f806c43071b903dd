// PLY (Turk 1994, as the Stanford scans use it): a text header, then the
// elements in header order, as ASCII or as packed binary (little or big
// endian). Only vertex positions (and normals) and face vertex lists are
// kept; every other element and property is read past. Sizes are checked
// against the file's length before anything is allocated, so an absurd
// count in a small file is an error, not an allocation.
#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "check.hpp"
#include "scene/file_kind.hpp"
#include "scene/mesh_append.hpp"
#include "scene/mesh_files.hpp"

namespace vkrt {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem) { throw Error(path + ": " + problem); }

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64 };

bool parse_type(const std::string& name, Type& t) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::I8},    {"int8", Type::I8},     {"uchar", Type::U8},   {"uint8", Type::U8},
      {"short", Type::I16},  {"int16", Type::I16},   {"ushort", Type::U16}, {"uint16", Type::U16},
      {"int", Type::I32},    {"int32", Type::I32},   {"uint", Type::U32},   {"uint32", Type::U32},
      {"float", Type::F32},  {"float32", Type::F32}, {"double", Type::F64}, {"float64", Type::F64}};
  for (const auto& [n, type] : names)
    if (name == n) {
      t = type;
      return true;
    }
  return false;
}

size_t type_size(Type t) {
  switch (t) {
    case Type::I8: case Type::U8: return 1;
    case Type::I16: case Type::U16: return 2;
    case Type::I32: case Type::U32: case Type::F32: return 4;
    case Type::F64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Type type = Type::F32;
  bool list = false;
  Type count_type = Type::U8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { Ascii, Little, Big };

// Reads values from the body, ASCII or binary, with the file name for errors.
class Body {
 public:
  Body(const std::string& path, const std::string& bytes, size_t start, Format format)
      : path_(path), bytes_(bytes), at_(start), format_(format) {}

  double read(Type t) {
    if (format_ == Format::Ascii) return read_ascii();
    size_t n = type_size(t);
    if (bytes_.size() - at_ < n) fail(path_, "the file ends inside its data (truncated)");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + at_, n);
    at_ += n;
    if ((format_ == Format::Big) != (std::endian::native == std::endian::big)) std::reverse(b, b + n);
    switch (t) {
      case Type::I8: return double(int8_t(b[0]));
      case Type::U8: return double(b[0]);
      case Type::I16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::U16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::I32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::U32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::F32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::F64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }
  size_t remaining() const { return bytes_.size() - at_; }

  // A list's item count: a whole number, at least 0, and no more items than
  // the rest of the file could hold (one byte each, or two characters).
  uint64_t count(Type t, const std::string& what) {
    double n = read(t);
    const double most = double(format_ == Format::Ascii ? remaining() / 2 + 1 : remaining());
    if (!(n >= 0.0) || n != std::floor(n) || n > most)
      fail(path_, what + " has a list of " + std::to_string(n) + " items, not a count the file can hold");
    return uint64_t(n);
  }

 private:
  double read_ascii() {
    while (at_ < bytes_.size() && std::isspace((unsigned char)bytes_[at_])) ++at_;
    if (at_ >= bytes_.size()) fail(path_, "the file ends inside its data (truncated)");
    size_t end = at_;
    while (end < bytes_.size() && !std::isspace((unsigned char)bytes_[end])) ++end;
    std::string word = bytes_.substr(at_, end - at_);
    at_ = end;
    char* stop = nullptr;
    double v = std::strtod(word.c_str(), &stop);
    if (*stop) fail(path_, "'" + word + "' in the data is not a number");
    return v;
  }

  const std::string& path_;
  const std::string& bytes_;
  size_t at_;
  Format format_;
};

}  // namespace

Scene load_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open the file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();

  // ---- header ----------------------------------------------------------------
  if (bytes.compare(0, 3, "ply") != 0 || bytes.size() < 4 || (bytes[3] != '\n' && bytes[3] != '\r'))
    fail(path, "not a PLY file: it does not start with 'ply'" + file_kind_hint(bytes));
  size_t header_end = std::string::npos;
  for (size_t pos = 0; (pos = bytes.find("end_header", pos)) != std::string::npos; ++pos)
    if (pos > 0 && (bytes[pos - 1] == '\n' || bytes[pos - 1] == '\r')) {
      header_end = pos;
      break;
    }
  if (header_end == std::string::npos) fail(path, "the PLY header has no end_header line");
  size_t body = bytes.find('\n', header_end);
  body = body == std::string::npos ? bytes.size() : body + 1;
  std::istringstream header(bytes.substr(0, header_end));
  Format format = Format::Ascii;
  bool has_format = false;
  std::vector<Element> elements;
  int line_no = 0;
  for (std::string line; std::getline(header, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    auto bad = [&](const std::string& why) { fail(path, "PLY header line " + std::to_string(line_no) + ": " + why); };
    if (key.empty() || key == "ply" || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string f, version;
      words >> f >> version;
      if (f == "ascii") format = Format::Ascii;
      else if (f == "binary_little_endian") format = Format::Little;
      else if (f == "binary_big_endian") format = Format::Big;
      else bad("unknown format '" + f + "' (ascii, binary_little_endian, binary_big_endian)");
      if (version != "1.0") bad("unsupported version '" + version + "' (1.0)");
      has_format = true;
    } else if (key == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      char* stop = nullptr;
      e.count = std::strtoull(count.c_str(), &stop, 10);
      if (e.name.empty() || count.empty() || *stop || count[0] == '-') bad("element needs a name and a count");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) bad("a property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        if (!parse_type(count_type, p.count_type) || !parse_type(item_type, p.type))
          bad("unknown list types '" + count_type + " " + item_type + "'");
        if (p.count_type == Type::F32 || p.count_type == Type::F64) bad("a list count must be an integer type");
        p.list = true;
      } else {
        words >> p.name;
        if (!parse_type(type, p.type)) bad("unknown property type '" + type + "'");
      }
      if (p.name.empty()) bad("a property needs a name");
      elements.back().properties.push_back(p);
    } else {
      bad("unknown keyword '" + key + "'");
    }
  }
  if (!has_format) fail(path, "the PLY header has no format line");

  // ---- body ------------------------------------------------------------------
  Scene scene;
  scene.source = path;
  scene.materials.push_back(mesh_file_default_material());
  std::vector<glm::dvec3> positions, normals;
  bool have_vertices = false;
  Body data(path, bytes, body, format);
  for (const Element& e : elements) {
    // Each element takes at least one byte (binary) or two characters (ASCII).
    size_t min_size = 0;
    for (const Property& p : e.properties) min_size += p.list ? type_size(p.count_type) : type_size(p.type);
    if (format == Format::Ascii) min_size = 2 * std::max<size_t>(e.properties.size(), 1);
    if (e.count > 0 && min_size > 0 && e.count > data.remaining() / min_size)
      fail(path, "element '" + e.name + "' claims " + std::to_string(e.count) +
                     " entries, more than the file's remaining " + std::to_string(data.remaining()) + " bytes hold");
    if (e.properties.empty()) {  // takes no bytes: nothing to read, whatever its count
      if (e.name == "vertex" || e.name == "face") fail(path, "element " + e.name + " has no properties");
      continue;
    }
    if (e.name == "vertex") {
      if (have_vertices) fail(path, "the file has more than one element vertex");
      int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1;
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const std::string& n = e.properties[i].name;
        if (e.properties[i].list) continue;
        int* slot = n == "x" ? &x : n == "y" ? &y : n == "z" ? &z : n == "nx" ? &nx : n == "ny" ? &ny : n == "nz" ? &nz : nullptr;
        if (slot) *slot = int(i);
      }
      if (x < 0 || y < 0 || z < 0) fail(path, "element vertex lacks a property x, y or z");
      const bool with_normals = nx >= 0 && ny >= 0 && nz >= 0;
      positions.resize(e.count);
      if (with_normals) normals.resize(e.count);
      std::vector<double> values(e.properties.size());
      for (uint64_t v = 0; v < e.count; ++v) {
        for (size_t i = 0; i < e.properties.size(); ++i) {
          const Property& p = e.properties[i];
          if (p.list) {
            uint64_t n = data.count(p.count_type, "vertex " + std::to_string(v));
            for (uint64_t k = 0; k < n; ++k) data.read(p.type);
          } else {
            values[i] = data.read(p.type);
          }
        }
        positions[v] = {values[size_t(x)], values[size_t(y)], values[size_t(z)]};
        if (with_normals) normals[v] = {values[size_t(nx)], values[size_t(ny)], values[size_t(nz)]};
      }
      have_vertices = true;
    } else if (e.name == "face") {
      if (!have_vertices) fail(path, "element face comes before element vertex");
      int list = -1;
      for (size_t i = 0; i < e.properties.size(); ++i)
        if (e.properties[i].list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
          list = int(i);
      if (list < 0) fail(path, "element face lacks a list property vertex_indices");
      std::vector<uint64_t> corners;
      for (uint64_t f = 0; f < e.count; ++f) {
        for (size_t i = 0; i < e.properties.size(); ++i) {
          const Property& p = e.properties[i];
          if (!p.list) {
            data.read(p.type);
            continue;
          }
          const uint64_t n = data.count(p.count_type, "face " + std::to_string(f));
          if (int(i) != list) {
            for (uint64_t k = 0; k < n; ++k) data.read(p.type);
            continue;
          }
          corners.resize(size_t(n));
          for (uint64_t k = 0; k < n; ++k) {
            double id = data.read(p.type);
            if (!(id >= 0) || id >= double(positions.size()) || id != std::floor(id))
              fail(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + ": the file has " +
                             std::to_string(positions.size()));
            corners[k] = uint64_t(id);
          }
        }
        if (corners.size() < 3) {
          ++scene.skipped_points_lines;
          continue;
        }
        for (size_t k = 1; k + 1 < corners.size(); ++k) {
          const uint64_t c[3] = {corners[0], corners[k], corners[k + 1]};
          if (!append_triangle(scene, positions[c[0]], positions[c[1]], positions[c[2]], 0)) continue;
          if (!normals.empty())
            for (uint64_t i : c) {
              double len = glm::length(normals[i]);
              scene.normals.push_back(len > 0.0 && std::isfinite(len) ? glm::vec3(normals[i] / len) : glm::vec3(0.0f));
            }
        }
      }
    } else {  // read past it
      for (uint64_t k = 0; k < e.count; ++k)
        for (const Property& p : e.properties) {
          if (!p.list) {
            data.read(p.type);
            continue;
          }
          const uint64_t n = data.count(p.count_type, "element '" + e.name + "'");
          for (uint64_t j = 0; j < n; ++j) data.read(p.type);
        }
    }
  }
  scene.mesh_instances = scene.triangle_count() > 0 ? 1 : 0;
  return scene;
}

}  // namespace vkrt
