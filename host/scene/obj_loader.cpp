// Wavefront OBJ with its MTL files (mesh_files.hpp), through tinyobjloader.
// The OBJ's own text is read here and the MTL files it names are checked
// against the folder policy and read here too, so that tinyobjloader never
// opens a file itself.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include <tiny_obj_loader.h>

#include "check.hpp"
#include "image/rgba8_decode.hpp"
#include "image/stb_guard.hpp"
#include "scene/file_kind.hpp"
#include "scene/gltf_uris.hpp"
#include "scene/mesh_append.hpp"
#include "scene/mesh_files.hpp"

namespace vkrt {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& problem) { throw Error(path + ": " + problem); }

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open " + what + ": " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Folder {
  fs::path canonical;  // the OBJ's folder
  bool allow_external = false;

  // The file `name` names relative to `base` (the OBJ's folder, or the
  // folder of the MTL file that names it), or an error naming the OBJ, what
  // it is and the name; it must lie inside the OBJ's folder.
  std::string resolve(const std::string& obj, const std::string& what, const std::string& name,
                      const fs::path& base) const {
    fs::path p(name);
    if (p.is_absolute() && !allow_external)
      fail(obj, what + " '" + name + "' is an absolute path (--allow-external-paths lets files leave the OBJ's folder)");
    fs::path full = p.is_absolute() ? p : base / p;
    if (!allow_external && !gltf::path_inside_folder(canonical, full))
      fail(obj, what + " '" + name + "' leaves the OBJ's folder (--allow-external-paths lets it)");
    return full.string();
  }
};

// The lines of `text` as tinyobjloader splits them: at \n, \r\n or a lone \r.
std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> out(1);
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') continue;
    if (c == '\n' || c == '\r') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// When `line` is the keyword followed by a space or tab (after leading
// whitespace), what follows it; else nullopt.
std::optional<std::string> after_keyword(const std::string& line, const char* keyword) {
  size_t start = line.find_first_not_of(" \t");
  size_t n = std::strlen(keyword);
  if (start == std::string::npos || line.compare(start, n, keyword) != 0 || start + n >= line.size() ||
      (line[start + n] != ' ' && line[start + n] != '\t'))
    return std::nullopt;
  return line.substr(start + n + 1);
}

// What the MTL files say beyond tinyobjloader's material_t: the folder each
// material's file is in (its textures are relative to it) and whether it
// gives Kd (tinyobjloader fills a missing Kd with 0 or 0.6; vkrt's default is
// white).
struct MtlFacts {
  std::map<std::string, fs::path> folder;
  std::map<std::string, bool> has_kd;
};

// Every `mtllib` file of the OBJ text, concatenated (tinyobjloader takes one
// MTL stream). A missing MTL file is a warning: the faces keep the default
// material.
std::string material_text(const std::string& obj_path, const std::string& obj, const Folder& folder, Scene& scene,
                          MtlFacts& facts) {
  std::string out;
  for (const std::string& line : text_lines(obj)) {
    std::optional<std::string> rest = after_keyword(line, "mtllib");
    if (!rest) continue;
    std::istringstream names(*rest);
    for (std::string name; names >> name;) {
      std::string path = folder.resolve(obj_path, "material library", name, folder.canonical);
      std::ifstream in(path, std::ios::binary);
      if (!in) {
        scene.warnings.push_back(obj_path + ": material library '" + name + "' cannot be read (" +
                                 std::strerror(errno) + "): its materials are white");
        continue;
      }
      std::ostringstream s;
      s << in.rdbuf();
      const std::string text = s.str();
      std::string current;
      for (const std::string& l : text_lines(text)) {
        if (auto n = after_keyword(l, "newmtl")) {
          std::istringstream w(*n);
          w >> current;
          facts.folder[current] = fs::path(path).parent_path();
          facts.has_kd[current] = false;
        } else if (after_keyword(l, "Kd") && !current.empty()) {
          facts.has_kd[current] = true;
        }
      }
      out += text + "\n";
    }
  }
  return out;
}

// Pr when above 0 (tinyobjloader gives 0 when it is absent), else from the
// Phong exponent Ns.
float roughness_of(const tinyobj::material_t& m) {
  if (m.roughness > 0.0f) return std::min(m.roughness, 1.0f);
  double ns = std::max(double(m.shininess), 0.0);
  double alpha = std::sqrt(2.0 / (ns + 2.0));
  return float(std::sqrt(alpha));
}

// map_Kd as an sRGB RGBA8 texture; -1 with a warning (an error when strict)
// when it cannot be read.
int32_t load_texture(const std::string& obj_path, const std::string& name, const Folder& folder,
                     const fs::path& base, const GltfLoadOptions& options, Scene& scene) {
  std::string path = folder.resolve(obj_path, "texture", name, base);
  std::error_code ec;
  Texture t;
  const std::vector<uint8_t> bytes = stb_file_bytes(path);
  const std::string problem_of_bytes = !fs::is_regular_file(path, ec) ? "no such file"
                                       : bytes.empty()                ? "cannot be read or is empty"
                                                                      : decode_rgba8(bytes.data(), bytes.size(), "", t.width, t.height, t.rgba8);
  if (!problem_of_bytes.empty()) {
    std::string problem = "texture '" + name + "' cannot be read or decoded (" + problem_of_bytes + ")";
    if (options.strict) fail(obj_path, problem);
    scene.warnings.push_back(obj_path + ": " + problem + ": its materials keep their Kd");
    return -1;
  }
  t.mag_filter = 9729;  // LINEAR
  t.min_filter = 9987;  // LINEAR_MIPMAP_LINEAR
  t.name = "map_Kd '" + name + "'";
  scene.textures.push_back(std::move(t));
  return int32_t(scene.textures.size() - 1);
}

Material convert(const std::string& obj_path, const tinyobj::material_t& m, const Folder& folder, const MtlFacts& facts,
                 const GltfLoadOptions& options, Scene& scene) {
  Material out = mesh_file_default_material();
  auto kd = facts.has_kd.find(m.name);
  if (kd != facts.has_kd.end() && kd->second) out.base_color = glm::vec4(m.diffuse[0], m.diffuse[1], m.diffuse[2], 1.0f);
  out.metallic = std::clamp(m.metallic, 0.0f, 1.0f);
  out.roughness = roughness_of(m);
  out.emissive = glm::max(glm::vec3(m.emission[0], m.emission[1], m.emission[2]), glm::vec3(0.0f));
  if (m.dissolve < 1.0f) {
    out.base_color.w = std::clamp(m.dissolve, 0.0f, 1.0f);
    out.alpha_mode = AlphaMode::Blend;
  }
  if (!m.diffuse_texname.empty())
  {
    auto base = facts.folder.find(m.name);
    out.base_color_texture.texture = load_texture(obj_path, m.diffuse_texname, folder,
                                                  base != facts.folder.end() ? base->second : folder.canonical,
                                                  options, scene);
  }
  return out;
}

// Vertices (0-based, in `v` line order) whose coordinates are NaN,
// infinite or huge as written: tinyobjloader reads "nan" and "inf" as 0, so
// the text is checked here, and their triangles are dropped as glTF's are.
std::vector<bool> unusable_vertices(const std::string& obj) {
  std::vector<bool> bad;
  for (const std::string& line : text_lines(obj)) {
    std::optional<std::string> rest = after_keyword(line, "v");
    if (!rest) continue;
    std::istringstream words(*rest);
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      std::string w;
      words >> w;
      char* end = nullptr;
      double x = std::strtod(w.c_str(), &end);
      ok = ok && !w.empty() && std::isfinite(x) && std::abs(x) < kHugeCoordinate;
    }
    bad.push_back(!ok);
  }
  return bad;
}

// Refuses bytes that are no OBJ text: binary data (a PNG renamed .obj), or
// text with statements no OBJ has and no face (a README renamed .obj). An
// OBJ with faces keeps statements it does not know (readers skip them).
void check_obj_text(const std::string& path, const std::string& obj) {
  if (looks_binary(obj) || !known_file_kind(obj).empty()) fail(path, "not an OBJ file" + file_kind_hint(obj));
  static const char* const KEYWORDS[] = {"v",     "vt",    "vn",   "vp",    "f",      "l",     "p",       "o",
                                         "g",     "s",     "usemtl", "mtllib", "cstype", "deg",  "bmat",    "step",
                                         "curv",  "curv2", "surf", "parm",  "trim",   "hole",  "scrv",    "sp",
                                         "end",   "con",   "mg",   "bevel", "c_interp", "d_interp", "lod", "maplib",
                                         "usemap", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh"};
  bool faces = false;
  size_t first_unknown = 0;
  std::string unknown_word;
  const std::vector<std::string> lines = text_lines(obj);
  for (size_t i = 0; i < lines.size(); ++i) {
    std::istringstream words(lines[i]);
    std::string word;
    if (!(words >> word) || word[0] == '#') continue;
    faces = faces || word == "f";
    if (!unknown_word.empty()) continue;
    bool known = false;
    for (const char* k : KEYWORDS) known = known || word == k;
    if (!known) {
      unknown_word = word.substr(0, 24);
      first_unknown = i + 1;
    }
  }
  if (!faces && !unknown_word.empty())
    fail(path, "not an OBJ file: line " + std::to_string(first_unknown) + " starts with '" + unknown_word +
                   "', which no OBJ statement does, and no line is a face ('f')");
}

glm::dvec3 vertex(const tinyobj::attrib_t& a, int i) {
  return {a.vertices[3 * size_t(i)], a.vertices[3 * size_t(i) + 1], a.vertices[3 * size_t(i) + 2]};
}

}  // namespace

Scene load_obj(const std::string& path, const GltfLoadOptions& options) {
  Scene scene;
  scene.source = path;
  std::error_code ec;
  Folder folder{fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec), options.allow_external_paths};
  const std::string obj = read_text(path, "the file");
  check_obj_text(path, obj);
  MtlFacts facts;
  const std::string mtl = material_text(path, obj, folder, scene, facts);

  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // fans below, as for PLY and glTF's TRIANGLE_FAN
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(obj, mtl, config)) {
    std::string e = reader.Error();
    while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
    fail(path, "invalid OBJ: " + (e.empty() ? std::string("tinyobjloader refused it") : e));
  }
  const tinyobj::attrib_t& a = reader.GetAttrib();
  const auto& shapes = reader.GetShapes();
  const auto& materials = reader.GetMaterials();

  for (const auto& m : materials) scene.materials.push_back(convert(path, m, folder, facts, options, scene));
  const uint32_t default_material = uint32_t(scene.materials.size());
  bool default_used = false;
  const size_t vertex_count = a.vertices.size() / 3;
  const bool has_normals = !a.normals.empty();
  bool textured = false;
  for (const auto& m : scene.materials) textured |= m.base_color_texture.used();
  bool missing_uv_warned = false;
  std::vector<bool> unusable = unusable_vertices(obj);
  if (unusable.size() != vertex_count) {  // the text and tinyobjloader disagree on the vertices: do not guess
    scene.warnings.push_back(path + ": the vertex lines could not be checked for NaN and infinite coordinates");
    unusable.clear();
  }
  auto bad_vertex = [&](int i) { return size_t(i) < unusable.size() && unusable[size_t(i)]; };

  for (const auto& shape : shapes) {
    scene.skipped_points_lines += uint32_t(shape.lines.num_line_vertices.size() + shape.points.indices.size());
    const auto& mesh = shape.mesh;
    size_t first = 0;
    for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      const size_t n = mesh.num_face_vertices[f];
      const int mat_id = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      const uint32_t material = mat_id >= 0 && size_t(mat_id) < materials.size() ? uint32_t(mat_id) : default_material;
      for (size_t k = 0; k < n; ++k) {
        const tinyobj::index_t& idx = mesh.indices[first + k];
        if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= vertex_count)
          fail(path, "shape '" + shape.name + "' face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(idx.vertex_index + 1) + ": the file has " + std::to_string(vertex_count));
      }
      for (size_t k = 1; k + 1 < n; ++k) {
        const tinyobj::index_t c[3] = {mesh.indices[first], mesh.indices[first + k], mesh.indices[first + k + 1]};
        if (bad_vertex(c[0].vertex_index) || bad_vertex(c[1].vertex_index) || bad_vertex(c[2].vertex_index)) {
          ++scene.dropped_nonfinite;
          continue;
        }
        const glm::dvec3 p[3] = {vertex(a, c[0].vertex_index), vertex(a, c[1].vertex_index),
                                 vertex(a, c[2].vertex_index)};
        if (!append_triangle(scene, p[0], p[1], p[2], material)) continue;
        default_used |= material == default_material;
        if (has_normals) {
          for (const auto& i : c) {
            glm::vec3 nrm(0.0f);
            if (i.normal_index >= 0 && size_t(i.normal_index) < a.normals.size() / 3) {
              glm::dvec3 v(a.normals[3 * size_t(i.normal_index)], a.normals[3 * size_t(i.normal_index) + 1],
                           a.normals[3 * size_t(i.normal_index) + 2]);
              double len = glm::length(v);
              if (len > 0.0 && std::isfinite(len)) nrm = glm::vec3(v / len);
            }
            scene.normals.push_back(nrm);
          }
        }
        if (textured) {
          bool reads = material < materials.size() && scene.materials[material].base_color_texture.used();
          for (const auto& i : c) {
            glm::vec2 uv(0.0f);
            if (i.texcoord_index >= 0 && size_t(i.texcoord_index) < a.texcoords.size() / 2) {
              // OBJ's v runs up from the bottom row; glTF's (and vkrt's) down from the top.
              uv = glm::vec2(a.texcoords[2 * size_t(i.texcoord_index)], 1.0f - a.texcoords[2 * size_t(i.texcoord_index) + 1]);
            } else if (reads && !missing_uv_warned) {
              scene.warnings.push_back(path + ": shape '" + shape.name +
                                       "' has a textured material but faces without texture coordinates (vt)");
              missing_uv_warned = true;
            }
            scene.texcoords.push_back(uv);
          }
        }
      }
      if (n < 3) ++scene.skipped_points_lines;
      first += n;
    }
    ++scene.mesh_instances;
  }
  if (default_used || scene.materials.empty()) scene.materials.push_back(mesh_file_default_material());
  if (!reader.Warning().empty() && scene.triangle_count() == 0) {
    std::string w = reader.Warning();
    while (!w.empty() && (w.back() == '\n' || w.back() == '\r')) w.pop_back();
    scene.warnings.push_back(path + ": " + w);
  }
  return scene;
}

}  // namespace vkrt
