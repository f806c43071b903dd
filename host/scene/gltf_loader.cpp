// glTF 2.0 loading: tinygltf parses the file, then the default scene's node
// trees are walked depth first into world-space triangles (scene.hpp
// documents the order). glTF 2.0 §3.5 "Scenes" (nodes, hierarchy,
// transformations), §3.10 "Cameras".
//
// The tinygltf and stb_image implementations are compiled here, once (stb_image's
// allocations bounded: image/image_limits.hpp).
// stb_image_write is not: host/image/png.cpp owns it.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE_WRITE
// stb_image allocates through the limit of image/image_limits.hpp.
#include "image/image_limits.hpp"
#define STBI_MALLOC(bytes) ::vkrt::stbi_limited_malloc(bytes)
#define STBI_REALLOC(p, bytes) ::vkrt::stbi_limited_realloc(p, bytes)
#define STBI_FREE(p) ::vkrt::stbi_limited_free(p)
#include "scene/gltf_loader.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <climits>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <tuple>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "io/output_path.hpp"
#include "scene/gltf_accessor.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_internal.hpp"
#include "scene/gltf_uris.hpp"
#include "scene/instances.hpp"

namespace vkrt {
namespace gltf {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(path + ": " + what);
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "cannot read the file: it is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, std::string("cannot read the file: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  if (f.bad()) fail(path, "cannot read the file: read error");
  return bytes;
}

// tinygltf's messages end in newlines, may hold several lines, and quote
// whole data: URIs; this makes them one line of sensible length.
std::string one_line(std::string s) {
  for (size_t at = 0; (at = s.find(";base64,", at)) != std::string::npos;) {
    at += 8;
    size_t end = at;
    while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '+' ||
                              s[end] == '/' || s[end] == '='))
      ++end;
    if (end - at > 16) s.replace(at + 16, end - at - 16, "...");
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (size_t at; (at = s.find('\n')) != std::string::npos;) s.replace(at, 1, "; ");
  if (s.size() > 2000) s = s.substr(0, 2000) + "...";
  return s.empty() ? "unknown error" : s;
}

// Keeps a URI image's encoded bytes: images are decoded later, and only those
// a drawn material uses (gltf_textures.cpp). A bufferView image's
// bytes are left alone: tinygltf passes them without checking the view
// against its buffer, so gltf_textures.cpp reads them with checks.
bool keep_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void*) {
  if (image->bufferView < 0 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

uint32_t u32_at(const std::string& bytes, uint64_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;  // glTF is little-endian, as is every host vkrt builds on (gltf_accessor.cpp)
}

// A chunk type for messages: its four characters when printable, else hex.
std::string chunk_type(uint32_t type) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = char(type >> (8 * i));
    if (!std::isprint(static_cast<unsigned char>(c))) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", type);
      return hex;
    }
    s += c;
  }
  return "'" + s + "'";
}

// glTF 2.0 §4.4 "Binary glTF Layout", checked before tinygltf reads it (it
// takes a BIN chunk that runs up to 8 bytes past the end, and no version):
// a 12-byte header (magic, version 2, the file's length), then chunks of
// (length, type, data), each inside the file: the first JSON, the second,
// if any, BIN.
void check_glb(const std::string& bytes, const std::string& name) {
  const uint64_t size = bytes.size();
  if (size < 12)
    fail(name, "truncated binary glTF: " + std::to_string(size) + " bytes, less than its 12-byte header");
  if (const uint32_t version = u32_at(bytes, 4); version != 2)
    fail(name, "binary glTF version " + std::to_string(version) + ", expected 2");
  const uint64_t length = u32_at(bytes, 8);
  if (length > size)
    fail(name, "truncated binary glTF: its header says " + std::to_string(length) + " bytes, the file has " +
                   std::to_string(size));
  if (length < size)
    fail(name, "binary glTF: its header says " + std::to_string(length) + " bytes, but the file has " +
                   std::to_string(size));
  if (length == 12) fail(name, "truncated binary glTF: no JSON chunk after its 12-byte header");
  uint64_t at = 12;
  for (int index = 0; at < length; ++index) {
    if (length - at < 8)
      fail(name, "truncated binary glTF: chunk " + std::to_string(index) + "'s 8-byte header at byte " +
                     std::to_string(at) + " is cut off by the end at byte " + std::to_string(length));
    const uint64_t chunk = u32_at(bytes, at);
    const uint32_t type = u32_at(bytes, at + 4);
    const char* kind = index == 0 ? "JSON" : "BIN";
    if (index == 0 && type != 0x4E4F534Au)
      fail(name, "binary glTF: its first chunk is of type " + chunk_type(type) + ", expected 'JSON'");
    if (index == 1 && type != 0x004E4942u)
      fail(name, "binary glTF: its second chunk is of type " + chunk_type(type) + ", expected 'BIN'");
    if (index == 0 && chunk == 0) fail(name, "binary glTF: its JSON chunk is empty");
    if (index >= 2) break;  // further chunks: not read
    if (chunk > length - at - 8)
      fail(name, std::string("truncated binary glTF: its ") + kind + " chunk of " + std::to_string(chunk) +
                     " bytes at byte " + std::to_string(at + 8) + " ends at byte " + std::to_string(at + 8 + chunk) +
                     ", beyond the file's " + std::to_string(length) + " bytes");
    if (index == 1 && chunk % 4 != 0)
      fail(name, "binary glTF: its BIN chunk's length " + std::to_string(chunk) + " is not a multiple of 4");
    at += 8 + chunk;
  }
}

// glTF 2.0 §3.2 "Asset": asset.version's major version must be 2 (a glTF
// 1.0 file would be misread).
void check_asset(const nlohmann::json& doc, const std::string& name) {
  if (doc.is_null() || doc.is_discarded()) return;  // not JSON: tinygltf's parse error says where
  if (!doc.is_object()) fail(name, "its JSON is not an object (a glTF file is one JSON object)");
  if (!doc.contains("asset") || !doc["asset"].is_object() || !doc["asset"].contains("version") ||
      !doc["asset"]["version"].is_string())
    fail(name, "no asset.version: not a glTF 2.0 file (glTF 2.0 §3.2: asset.version is required)");
  const std::string version = doc["asset"]["version"].get<std::string>();
  if (version.rfind("2.", 0) != 0)
    fail(name, "glTF version '" + version.substr(0, 40) + "': vkrt reads glTF 2.x");
}

// tinygltf converts JSON values (extras, extensions) recursively: a file
// nested deeper than this is refused before, so that it cannot overflow the
// stack. The walk here keeps its own stack.
constexpr size_t kMaxJsonDepth = 256;

void check_depth(const nlohmann::json& doc, const std::string& name) {
  std::vector<std::pair<const nlohmann::json*, size_t>> stack = {{&doc, 1}};
  while (!stack.empty()) {
    const auto [value, depth] = stack.back();
    stack.pop_back();
    if (!value->is_structured()) continue;
    if (depth > kMaxJsonDepth)
      fail(name, "its JSON is nested more than " + std::to_string(kMaxJsonDepth) +
                     " levels deep (vkrt reads at most " + std::to_string(kMaxJsonDepth) + ")");
    for (const auto& child : *value) stack.push_back({&child, depth + 1});
  }
}

// tinygltf keeps a sparse count in an int: one beyond it would be reported
// wrapped (-2147483648), so the file's own number is checked here.
void check_sparse_counts(const nlohmann::json& doc, const std::string& name) {
  if (!doc.is_object() || !doc.contains("accessors") || !doc["accessors"].is_array()) return;
  const nlohmann::json& accessors = doc["accessors"];
  for (size_t i = 0; i < accessors.size(); ++i) {
    const nlohmann::json& a = accessors[i];
    if (!a.is_object() || !a.contains("sparse") || !a["sparse"].is_object() || !a["sparse"].contains("count")) continue;
    const nlohmann::json& sparse = a["sparse"]["count"];
    if (!sparse.is_number_unsigned() || !a.contains("count") || !a["count"].is_number_unsigned()) continue;
    const uint64_t n = sparse.get<uint64_t>(), count = a["count"].get<uint64_t>();
    if (n > count || n > uint64_t(INT32_MAX))
      fail(name, "accessor " + std::to_string(i) + " has a sparse count of " + std::to_string(n) +
                     ", expected 1 to its " + std::to_string(count) + " elements");
  }
}

// .glb is recognised by its magic (glTF 2.0 §4.4 "Binary glTF Layout"), so
// binary bytes load whatever the name; the policy's folder is where external
// URIs must stay. Before tinygltf reads anything, the URIs and the required
// extensions are checked on the JSON (gltf_uris.hpp).
tinygltf::Model parse(const std::string& bytes, const std::string& name, const UriPolicy& policy, Scene& scene) {
  if (bytes.empty()) fail(name, "the file is empty");
  if (bytes.size() > UINT32_MAX) fail(name, "the file is larger than 4 GiB");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (binary) check_glb(bytes, name);
  const nlohmann::json doc = document_json(bytes);
  check_depth(doc, name);
  check_asset(doc, name);
  check_sparse_counts(doc, name);
  scene.ignored_extensions = check_extensions(doc, name);
  check_uris(doc, name, policy);
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_encoded, nullptr);
  loader.SetFsCallbacks(confined_file_callbacks(&policy));
  const std::string base = policy.folder.string();
  tinygltf::Model model;
  std::string err, warn;
  const auto size = static_cast<unsigned int>(bytes.size());
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()), size, base)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, base);
  if (!ok) fail(name, std::string(binary ? "invalid binary glTF: " : "invalid glTF: ") + one_line(err));
  return model;
}

// A .glb without the magic is an error, not JSON to try.
void check_extension(const std::string& path, const std::string& bytes) {
  std::string ext = lowercase_extension(path);
  if (ext == ".glb" && !bytes.empty() && (bytes.size() < 4 || bytes.compare(0, 4, "glTF") != 0))
    fail(path, "not a binary glTF file: it lacks the 'glTF' magic");
}

// The scene's root nodes: the default scene's (or scene 0's) node list; in a
// file without scenes, every node that is no node's child, in order.
std::vector<int> root_nodes(const Source& src) {
  const auto& m = src.model;
  if (!m.scenes.empty() || m.defaultScene >= 0) {
    const int s = std::max(m.defaultScene, 0);
    if (size_t(s) >= m.scenes.size())
      src.fail("the default scene " + std::to_string(s) + " does not exist: the file has " +
               std::to_string(m.scenes.size()) + " scenes");
    return m.scenes[size_t(s)].nodes;
  }
  std::vector<bool> is_child(m.nodes.size(), false);
  for (const auto& n : m.nodes)
    for (int c : n.children)
      if (c >= 0 && size_t(c) < m.nodes.size()) is_child[size_t(c)] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (!is_child[i]) roots.push_back(int(i));
  return roots;
}

void check_size(const Source& src, int node, const char* what, size_t got, size_t expected) {
  if (got != 0 && got != expected)
    src.fail("node " + std::to_string(node) + " has a " + what + " of " + std::to_string(got) +
             " numbers, expected " + std::to_string(expected));
}

// §3.5.3 "Transformations": a column-major matrix, or T * R * S.
glm::dmat4 local_transform(const Source& src, int index) {
  const auto& n = src.model.nodes[size_t(index)];
  check_size(src, index, "matrix", n.matrix.size(), 16);
  check_size(src, index, "translation", n.translation.size(), 3);
  check_size(src, index, "rotation", n.rotation.size(), 4);
  check_size(src, index, "scale", n.scale.size(), 3);
  if (!n.matrix.empty()) return glm::make_mat4(n.matrix.data());
  glm::dmat4 m(1.0);
  if (!n.translation.empty()) m = glm::translate(m, glm::make_vec3(n.translation.data()));
  if (!n.rotation.empty()) {
    const auto& q = n.rotation;  // glTF stores (x, y, z, w); glm::dquat takes w first
    m *= glm::mat4_cast(glm::dquat(q[3], q[0], q[1], q[2]));
  }
  if (!n.scale.empty()) m = glm::scale(m, glm::make_vec3(n.scale.data()));
  return m;
}

bool usable(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0.0 && std::isfinite(len);
}

// §3.10: a camera looks down its node's -Z with +Y up.
void take_camera(const Source& src, int node, const glm::dmat4& world, Scene& scene) {
  const auto& m = src.model;
  const int c = m.nodes[size_t(node)].camera;
  if (size_t(c) >= m.cameras.size())
    src.fail("node " + std::to_string(node) + " refers to missing camera " + std::to_string(c) +
             ": the file has " + std::to_string(m.cameras.size()) + " cameras");
  if (m.cameras[size_t(c)].type != "perspective") return;  // orthographic: ignored (and said)
  const double yfov = m.cameras[size_t(c)].perspective.yfov;
  if (!(yfov > 0.0 && yfov < glm::pi<double>()))
    src.fail("camera " + std::to_string(c) + " has yfov " + std::to_string(yfov) +
             ", outside (0, pi)");
  const glm::dmat3 linear(world);
  const glm::dvec3 position(world[3]), forward = linear * glm::dvec3(0.0, 0.0, -1.0);
  const glm::dvec3 up = linear * glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 f = glm::normalize(forward), u = up - glm::dot(up, f) * f;
  if (!usable(forward) || !usable(u) || !std::isfinite(glm::length(position)))
    src.fail("node " + std::to_string(node) + " (camera " + std::to_string(c) +
             ") has a degenerate or non-finite transform");
  std::string name = m.cameras[size_t(c)].name.empty() ? m.nodes[size_t(node)].name : m.cameras[size_t(c)].name;
  scene.cameras.push_back({Camera{glm::vec3(position), glm::vec3(f), glm::vec3(glm::normalize(u)), float(yfov)}, name});
}

// A mesh as a node places it: the walk's output, emitted once the
// materials are known.
struct Instance {
  int node;
  int mesh;
  glm::dmat4 world;
  int skin = -1;  // the node's skin (§3.7.3): its joints pose the mesh, `world` unused
  glm::dmat4 instancing{1.0};  // EXT_mesh_gpu_instancing's T * R * S: world = the node's global transform times it
};

void check_unreached(const Source& src, const std::vector<bool>& seen);

// EXT_mesh_gpu_instancing: the node's mesh drawn once per instance, at the
// node's world transform times the instance's T * R * S (the attributes
// TRANSLATION, ROTATION and SCALE, each optional, all of one count; VEC3
// FLOAT, and VEC4 FLOAT or normalized integers for ROTATION). vkrt
// flattens the instances into the triangle list; the count times the
// mesh's triangles is checked against the scene limit before anything is
// read. Without the extension, the node's one instance.
void add_instances(const Source& src, int index, int mesh, const glm::dmat4& world, std::vector<Instance>& out) {
  const auto& node = src.model.nodes[size_t(index)];
  const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
  if (node.skin >= 0 && size_t(node.skin) >= src.model.skins.size())
    src.fail("node " + std::to_string(index) + " refers to missing skin " + std::to_string(node.skin) +
             ": the file has " + std::to_string(src.model.skins.size()) + " skins");
  if (ext == node.extensions.end()) {
    out.push_back({index, mesh, world, node.skin});
    return;
  }
  if (node.skin >= 0)
    src.fail("node " + std::to_string(index) + " has both a skin and EXT_mesh_gpu_instancing, which vkrt does not "
             "combine (a skin ignores its node's transform)");
  const std::string what = "node " + std::to_string(index) + name_suffix(node.name) + "'s EXT_mesh_gpu_instancing";
  // An absent or empty attributes object reads as one without any of the three.
  static const tinygltf::Value none;
  const tinygltf::Value& attributes = ext->second.Has("attributes") ? ext->second.Get("attributes") : none;
  size_t count = 0;
  bool any = false;
  auto accessor_of = [&](const char* name) {
    if (!attributes.IsObject() || !attributes.Has(name)) return -1;
    const tinygltf::Value& v = attributes.Get(name);
    if (!v.IsNumber() || v.GetNumberAsInt() < 0 || size_t(v.GetNumberAsInt()) >= src.model.accessors.size())
      src.fail(what + " " + name + " refers to a missing accessor: the file has " +
               std::to_string(src.model.accessors.size()) + " accessors");
    const size_t n = src.model.accessors[size_t(v.GetNumberAsInt())].count;
    if (any && n != count)
      src.fail(what + " " + name + " has " + std::to_string(n) + " instances, another attribute " +
               std::to_string(count));
    count = n;
    any = true;
    return v.GetNumberAsInt();
  };
  const int t = accessor_of("TRANSLATION"), r = accessor_of("ROTATION"), s = accessor_of("SCALE");
  if (!any) src.fail(what + " has none of TRANSLATION, ROTATION and SCALE in its attributes");
  const uint64_t triangles = mesh_triangles(src, mesh);
  if (count > kMaxSceneTriangles || (count > 0 && triangles > kMaxSceneTriangles / count))
    src.fail(what + " draws " + std::to_string(count) + " instances of " + std::to_string(triangles) +
             " triangles, more than vkrt's limit of " + std::to_string(kMaxSceneTriangles) + " (2^28) triangles");
  const std::vector<glm::vec3> translation = t >= 0 ? read_vec3(src, t, Semantic::AnimVec3, what + " TRANSLATION")
                                                    : std::vector<glm::vec3>(count, glm::vec3(0.0f));
  const std::vector<glm::vec4> rotation = r >= 0 ? read_vec4(src, r, Semantic::AnimRotation, what + " ROTATION")
                                                 : std::vector<glm::vec4>(count, glm::vec4(0, 0, 0, 1));
  const std::vector<glm::vec3> scale = s >= 0 ? read_vec3(src, s, Semantic::AnimVec3, what + " SCALE")
                                              : std::vector<glm::vec3>(count, glm::vec3(1.0f));
  for (size_t i = 0; i < count; ++i) {
    const glm::dvec4 q = glm::dvec4(rotation[i]);
    const double len = glm::length(q);
    if (!(len > 0.0) || !std::isfinite(len)) src.fail(what + " ROTATION " + std::to_string(i) + " is not a rotation");
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(translation[i]));
    m *= glm::mat4_cast(glm::dquat(q.w / len, q.x / len, q.y / len, q.z / len));
    m = glm::scale(m, glm::dvec3(scale[i]));
    out.push_back({index, mesh, world * m, -1, m});
  }
}

// Depth first over the node trees, a node before its children, with an
// explicit stack (deep hierarchies must not overflow the call stack). The
// hierarchy must be disjoint trees (§3.5.2), so a node reached twice (a
// cycle, or a shared child) is an error rather than an endless walk.
// Cameras and lights are taken on the way; meshes are returned in order.
std::vector<Instance> walk(const Source& src, const std::vector<Light>& lights, Scene& scene) {
  const auto& m = src.model;
  struct Visit {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Visit> stack;
  std::vector<Instance> instances;
  std::vector<bool> seen(m.nodes.size(), false);
  auto push = [&](int n, const glm::dmat4& parent, const std::string& from) {
    if (n < 0 || size_t(n) >= m.nodes.size())
      src.fail(from + " refers to missing node " + std::to_string(n) + ": the file has " +
               std::to_string(m.nodes.size()) + " nodes");
    if (seen[size_t(n)])
      src.fail("node " + std::to_string(n) + " is reached twice (again from " + from +
               "): the node hierarchy must be disjoint trees");
    seen[size_t(n)] = true;
    stack.push_back({n, parent});
  };
  const std::vector<int> roots = root_nodes(src);
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) push(*it, glm::dmat4(1.0), "the scene");
  while (!stack.empty()) {
    const Visit v = stack.back();
    stack.pop_back();
    const auto& node = m.nodes[size_t(v.node)];
    const glm::dmat4 world = v.parent * local_transform(src, v.node);
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= m.meshes.size())
        src.fail("node " + std::to_string(v.node) + " refers to missing mesh " +
                 std::to_string(node.mesh) + ": the file has " + std::to_string(m.meshes.size()) +
                 " meshes");
      add_instances(src, v.node, node.mesh, world, instances);
    }
    if (node.camera >= 0) take_camera(src, v.node, world, scene);
    instance_light(src, v.node, world, lights, scene);
    const std::string from = "node " + std::to_string(v.node);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) push(*it, world, from);
  }
  check_unreached(src, seen);
  return instances;
}

// Every node's global transform (§3.5.3: its parents' transforms times its
// own), after the walk has checked that the nodes are disjoint trees.
std::vector<glm::dmat4> node_globals(const Source& src) {
  const size_t n = src.model.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i)
    for (int c : src.model.nodes[i].children) parent[size_t(c)] = int(i);
  std::vector<glm::dmat4> global(n);
  std::vector<bool> done(n, false);
  std::vector<size_t> chain;
  for (size_t start = 0; start < n; ++start) {
    for (size_t v = start; !done[v]; v = size_t(parent[v])) {  // up to a done node or a root
      chain.push_back(v);
      if (parent[v] < 0) break;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int p = parent[*it];
      global[*it] = (p < 0 ? glm::dmat4(1.0) : global[size_t(p)]) * local_transform(src, int(*it));
      done[*it] = true;
    }
    chain.clear();
  }
  return global;
}

// The skins the instances use, posed (§3.7.3.1): joint matrix k = the
// global transform of joints[k] times inverseBindMatrices[k] (the
// identity without them). Indexed by skin; unused skins stay empty.
std::vector<SkinPose> skin_poses(const Source& src, const std::vector<Instance>& instances) {
  std::vector<SkinPose> poses(src.model.skins.size());
  std::vector<glm::dmat4> global;
  for (const Instance& in : instances) {
    if (in.skin < 0 || poses[size_t(in.skin)].skin >= 0) continue;
    if (global.empty()) global = node_globals(src);
    const auto& skin = src.model.skins[size_t(in.skin)];
    const std::string what = "skin " + std::to_string(in.skin) + name_suffix(skin.name);
    if (skin.joints.empty()) src.fail(what + " has no joints");
    std::vector<glm::mat4> inverse_bind;
    if (skin.inverseBindMatrices >= 0) {
      inverse_bind = read_mat4(src, skin.inverseBindMatrices, "inverseBindMatrices of " + what);
      // §5.28 (skin.inverseBindMatrices): at least one matrix per joint.
      if (inverse_bind.size() < skin.joints.size())
        src.fail("accessor " + std::to_string(skin.inverseBindMatrices) + " (inverseBindMatrices of " + what +
                 ") has " + std::to_string(inverse_bind.size()) + " matrices for " +
                 std::to_string(skin.joints.size()) + " joints (it needs at least one per joint)");
    }
    SkinPose& pose = poses[size_t(in.skin)];
    pose.skin = in.skin;
    for (size_t k = 0; k < skin.joints.size(); ++k) {
      const int j = skin.joints[k];
      if (j < 0 || size_t(j) >= src.model.nodes.size())
        src.fail(what + " joint " + std::to_string(k) + " is missing node " + std::to_string(j) + ": the file has " +
                 std::to_string(src.model.nodes.size()) + " nodes");
      pose.joints.push_back(global[size_t(j)] *
                            (inverse_bind.empty() ? glm::dmat4(1.0) : glm::dmat4(inverse_bind[k])));
    }
  }
  return poses;
}

// The nodes the walk did not reach must be trees too (§3.5.2: "the node
// hierarchy MUST be a set of disjoint strict trees"): a cycle that no root
// leads into (a file without scenes whose nodes are all children) or a
// node with two parents among them is refused. Parent links are followed
// iteratively, each node once.
void check_unreached(const Source& src, const std::vector<bool>& seen) {
  const auto& m = src.model;
  const size_t n = m.nodes.size();
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i) {
    if (seen[i]) continue;
    for (int c : m.nodes[i].children) {
      if (c < 0 || size_t(c) >= n)
        src.fail("node " + std::to_string(i) + " refers to missing node " + std::to_string(c) + ": the file has " +
                 std::to_string(n) + " nodes");
      if (seen[size_t(c)])
        src.fail("node " + std::to_string(c) + " of the scene is also the child of node " + std::to_string(i) +
                 ", which is not in it: the node hierarchy must be disjoint trees");
      if (parent[size_t(c)] >= 0)
        src.fail("node " + std::to_string(c) + " is the child of node " + std::to_string(parent[size_t(c)]) +
                 " and of node " + std::to_string(i) + ": the node hierarchy must be disjoint trees");
      parent[size_t(c)] = int(i);
    }
  }
  std::vector<uint8_t> state(n, 0);  // 0: not yet, 1: on the chain being followed, 2: done
  for (size_t start = 0; start < n; ++start) {
    if (seen[start] || state[start] != 0) continue;
    std::vector<size_t> chain;
    for (size_t v = start;;) {
      if (state[v] == 1) {  // back on the chain: the nodes from v on are a cycle
        std::vector<size_t> cycle(std::find(chain.begin(), chain.end(), v), chain.end());
        cycle.push_back(v);
        std::reverse(cycle.begin(), cycle.end());  // parent links reversed: parent -> child
        std::string path;
        for (size_t k = 0; k < cycle.size() && k < 9; ++k) path += (k ? " -> node " : "node ") + std::to_string(cycle[k]);
        if (cycle.size() > 9) path += " -> ...";
        src.fail("node " + std::to_string(cycle.front()) + " is in a cycle (" + path +
                 "): the node hierarchy must be disjoint trees");
      }
      if (state[v] == 2) break;
      state[v] = 1;
      chain.push_back(v);
      if (parent[v] < 0) break;
      v = size_t(parent[v]);
    }
    for (size_t v : chain) state[v] = 2;
  }
}

// The materials the drawn primitives use: the file's by index, then the
// default material (added here, after the file's) for primitives without one.
std::vector<bool> used_materials(const Source& src, const std::vector<Instance>& instances, Builder& out) {
  const size_t n = src.model.materials.size();
  std::vector<bool> used(n + 1, false);
  for (const Instance& in : instances)
    for (const auto& p : src.model.meshes[size_t(in.mesh)].primitives) {
      if (!drawn(p)) continue;
      if (p.material < 0) used[n] = true;
      else if (size_t(p.material) < n) used[size_t(p.material)] = true;  // else: an error when emitted
    }
  if (used.back()) out.default_material = int32_t(src.model.materials.size());
  return used;
}

// What the triangles must carry (scene.hpp), from the drawn primitives'
// attributes and the used materials' textures (those that decoded).
Needs needs_of(const Source& src, const std::vector<Instance>& instances, const std::vector<bool>& used,
               const Scene& scene) {
  Needs n;
  for (const Instance& in : instances)
    for (const auto& p : src.model.meshes[size_t(in.mesh)].primitives) {
      if (!drawn(p)) continue;
      n.normals = n.normals || p.attributes.count("NORMAL") != 0;
      n.colors = n.colors || p.attributes.count("COLOR_0") != 0;
    }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    if (!used[i]) continue;
    const Material& m = scene.materials[i];
    for (const TextureRef* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                &m.occlusion_texture, &m.emissive_texture}) {
      if (!r->used()) continue;
      (r->texcoord == 0 ? n.texcoords0 : n.texcoords1) = true;
    }
    n.tangents = n.tangents || m.normal_texture.used();
  }
  return n;
}

// §3.7.2.2: node.weights, else mesh.weights (else none: all zero).
MorphWeights weights_of(const Source& src, const Instance& in) {
  const auto& node = src.model.nodes[size_t(in.node)];
  if (!node.weights.empty()) return {node.weights, "node " + std::to_string(in.node)};
  return {src.model.meshes[size_t(in.mesh)].weights, "mesh " + std::to_string(in.mesh)};
}

std::string count(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// What the file has that vkrt does not apply, one line each (the material
// and texture extensions are added by load_materials).
void ignored_features(const Source& src, const Builder& out, Scene& scene) {
  const auto& m = src.model;
  if (!out.unapplied_target_meshes.empty())
    scene.ignored_features.push_back(
        count(out.unapplied_target_meshes.size(), "mesh has", "meshes have") +
        " TEXCOORD or COLOR morph targets with a weight: drawn without those (POSITION, NORMAL and "
        "TANGENT targets are applied with the default weights)");
  if (!m.animations.empty())
    scene.ignored_features.push_back(count(m.animations.size(), "animation", "animations") +
                                     ": not played; the scene is shown as its nodes are");
  size_t ortho = 0;
  for (const auto& c : m.cameras) ortho += c.type == "orthographic";
  if (ortho != 0)
    scene.ignored_features.push_back(count(ortho, "orthographic camera", "orthographic cameras") +
                                     ": not used (vkrt takes the first perspective camera)");
}

// Instances multiply a mesh's triangles beyond what the file's bytes hold
// (a 2^17-triangle mesh on 4096 nodes is 2^29 triangles from 400 KB): the
// total is checked against kMaxSceneTriangles before any is made.
void check_triangle_count(const Source& src, const std::vector<Instance>& instances) {
  std::vector<uint64_t> per_mesh(src.model.meshes.size(), UINT64_MAX);
  unsigned __int128 total = 0;
  for (const Instance& in : instances) {
    uint64_t& n = per_mesh[size_t(in.mesh)];
    if (n == UINT64_MAX) n = mesh_triangles(src, in.mesh);
    total += n;
  }
  if (total > kMaxSceneTriangles)
    src.fail("the scene would have " + std::to_string(uint64_t(std::min<unsigned __int128>(total, UINT64_MAX))) +
             " triangles (" + std::to_string(instances.size()) + " mesh instances), more than vkrt's limit of " +
             std::to_string(kMaxSceneTriangles) + " (2^28)");
}

// Whether the file's animations can move its instances only: it has one,
// and no instance is skinned or has morph targets (Deformation::rigid).
bool animates_rigidly(const Source& src, const std::vector<Instance>& instances) {
  if (src.model.animations.empty()) return false;
  for (const Instance& in : instances) {
    const auto& prims = src.model.meshes[size_t(in.mesh)].primitives;
    if (in.skin >= 0 || (!prims.empty() && !prims[0].targets.empty())) return false;
  }
  return true;
}

// Scene::instances: each distinct mesh (a glTF mesh with the morph weights
// an instance gives it) appended once in its own space, by the rule that
// flattened the scene, and one MeshInstance per glTF instance. Kept (Auto)
// when some mesh is drawn more than once or, for a load that keeps the
// deformation (the commands that play the animation: vkrt view, bench
// --animation), the file animates its instances rigidly (animates_rigidly:
// the top level plays it); always (TwoLevel); and only
// when it flattens to the
// very triangles the scene has (none dropped in the world that its mesh
// keeps: instance_problem); else the scene stays one level, said in
// ignored_features.
void keep_instances(const Source& src, const std::vector<Instance>& instances, const std::vector<SkinPose>& skins,
                    const Builder& flat, InstancesMode mode, Scene& scene) {
  if (instances.empty()) return;
  // The distinct meshes, keyed by the weights' bits (a NaN weight is a key
  // too); a skinned instance is a mesh of its own, posed in world space.
  std::map<std::tuple<int, int, std::vector<uint64_t>>, uint32_t> distinct;
  std::vector<uint32_t> mesh_of(instances.size());
  std::vector<size_t> first_use;
  for (size_t i = 0; i < instances.size(); ++i) {
    std::vector<uint64_t> bits;
    for (double w : weights_of(src, instances[i]).values) bits.push_back(std::bit_cast<uint64_t>(w));
    const int skinned_node = instances[i].skin >= 0 ? instances[i].node : -1;
    const auto [it, added] =
        distinct.try_emplace({instances[i].mesh, skinned_node, std::move(bits)}, uint32_t(first_use.size()));
    if (added) first_use.push_back(i);
    mesh_of[i] = it->second;
  }
  const bool plays_rigidly = src.options.deformation && animates_rigidly(src, instances);
  if (mode == InstancesMode::Auto && first_use.size() == instances.size() && !plays_rigidly)
    return;  // no mesh drawn twice, nothing to play by the top level
  auto geometry = std::make_shared<InstancedGeometry>();
  Scene mesh;  // each distinct mesh in its own space, in turn
  mesh.materials = scene.materials;
  for (size_t i : first_use) {
    Builder b{mesh};
    b.needs = flat.needs;
    b.default_material = flat.default_material;
    const Instance& in = instances[i];
    append_mesh(src, in.mesh, glm::dmat4(1.0), weights_of(src, in), in.skin >= 0 ? &skins[size_t(in.skin)] : nullptr,
                b);
    geometry->meshes.push_back(std::move(mesh.positions));
    mesh.positions.clear();
  }
  // Their attributes, in their own space, concatenated in mesh order.
  geometry->attributes = {std::move(mesh.material_ids), std::move(mesh.normals),    std::move(mesh.tangents),
                          std::move(mesh.texcoords),    std::move(mesh.texcoords1), std::move(mesh.colors)};
  for (size_t i = 0; i < instances.size(); ++i)
    geometry->instances.push_back({mesh_of[i], instances[i].skin >= 0 ? glm::dmat4(1.0) : instances[i].world, 0});
  geometry->number_primitives();
  std::vector<Bounds> boxes(geometry->meshes.size());
  for (size_t m = 0; m < boxes.size(); ++m)
    for (const glm::vec3& p : geometry->meshes[m]) boxes[m].grow(p);
  for (size_t i = 0; i < geometry->instances.size(); ++i) {
    const MeshInstance& in = geometry->instances[i];
    if (std::string problem = instance_problem(boxes[in.mesh], in.object_to_world); !problem.empty()) {
      scene.ignored_features.push_back("two levels: mesh instance " + std::to_string(i) + " (node " +
                                       std::to_string(instances[i].node) + ") " + problem +
                                       "; the scene is traced flattened");
      return;
    }
  }
  if (geometry->triangle_count() != uint64_t(scene.triangle_count())) {  // not seen: instance_problem prevents it
    scene.ignored_features.push_back("two levels: the instances flatten to " +
                                     std::to_string(geometry->triangle_count()) + " triangles, the scene has " +
                                     std::to_string(scene.triangle_count()) + "; the scene is traced flattened");
    return;
  }
  scene.instances = std::move(geometry);
}

// What Deformation::pose_at needs to pose the scene again: the file (its
// nodes as the file gives them kept aside), and per instance where its
// matrices and weights go.
struct Animator {
  tinygltf::Model model;
  std::vector<tinygltf::Node> file_nodes;
  std::string path;
  GltfLoadOptions options;
  bool quantized = false;
  bool animated = false;  // the file has an animation to play
  struct Bound {
    Instance instance;
    DeformBinding binding;
  };
  std::vector<Bound> instances;
  std::vector<uint32_t> skin_base;  // per skin, its first matrix slot (UINT32_MAX: unused)
  uint32_t matrix_count = 0, weight_count = 0;

  DeformPose pose(double t) {
    model.nodes = file_nodes;
    const Source src{model, path, options, quantized};
    if (animated) pose_animation(src, options.animation, t, model);
    const std::vector<glm::dmat4> global = node_globals(src);
    DeformPose p;
    p.time = t;
    p.matrices.assign(matrix_count, glm::dmat4(1.0));
    p.weights.assign(weight_count, 0.0);
    std::vector<Instance> skinned;
    for (const Bound& b : instances) {
      const Instance& in = b.instance;
      if (in.skin < 0) p.matrices[b.binding.matrix_base] = global[size_t(in.node)] * in.instancing;
      else skinned.push_back(in);
      const std::vector<double> w = weights_of(src, in).values;
      for (uint32_t k = 0; k < b.binding.weight_count && k < w.size(); ++k) p.weights[b.binding.weight_base + k] = w[k];
    }
    const std::vector<SkinPose> skins = skin_poses(src, skinned);
    for (size_t s = 0; s < skins.size(); ++s)
      for (size_t k = 0; k < skins[s].joints.size(); ++k) p.matrices[skin_base[s] + k] = skins[s].joints[k];
    return p;
  }
};

// The instances' matrix slots and morph weights (a skin's slots shared by
// every node it skins), into `animator` and the deformation's counts.
void bind_instances(const Source& src, const std::vector<Instance>& instances, Animator& animator) {
  animator.skin_base.assign(src.model.skins.size(), UINT32_MAX);
  for (const Instance& in : instances) {
    DeformBinding b;
    b.skinned = in.skin >= 0;
    if (b.skinned) {
      uint32_t& base = animator.skin_base[size_t(in.skin)];
      if (base == UINT32_MAX) {
        base = animator.matrix_count;
        animator.matrix_count += uint32_t(src.model.skins[size_t(in.skin)].joints.size());
      }
      b.matrix_base = base;
    } else {
      b.matrix_base = animator.matrix_count++;
    }
    const auto& prims = src.model.meshes[size_t(in.mesh)].primitives;
    b.weight_count = prims.empty() ? 0u : uint32_t(prims[0].targets.size());
    b.weight_base = animator.weight_count;
    animator.weight_count += b.weight_count;
    animator.instances.push_back({in, b});
  }
}

// The default material when nothing else gave one; invariants.
void finish(Scene& s) {
  if (s.materials.empty()) s.materials.push_back(Material{});
  const size_t corners = s.positions.size();
  CHECK(corners == 3 * s.material_ids.size());
  CHECK(s.normals.empty() || s.normals.size() == corners);
  CHECK(s.tangents.empty() || s.tangents.size() == corners);
  CHECK(s.texcoords.empty() || s.texcoords.size() == corners);
  CHECK(s.texcoords1.empty() || s.texcoords1.size() == corners);
  CHECK(s.colors.empty() || s.colors.size() == corners);
}

bool uses_extension(const tinygltf::Model& m, const char* name) {
  return std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), name) != m.extensionsUsed.end();
}

// Parses and converts, with every failure one vkrt::Error naming `name`.
Scene load(const std::string& name, const std::function<std::string()>& read, const UriPolicy& policy,
           const GltfLoadOptions& options) {
  try {
    Scene scene;
    scene.source = name;
    tinygltf::Model model = parse(read(), name, policy, scene);
    // A deformation is kept for a file that animates something.
    const bool keep_deformation = options.deformation && !model.animations.empty();
    std::vector<tinygltf::Node> file_nodes;
    if (keep_deformation) file_nodes = model.nodes;
    std::string posed;  // --time: the animation's pose, written into the nodes before the walk
    if (options.time) {
      const Source before{model, name, options, uses_extension(model, "KHR_mesh_quantization")};
      posed = pose_animation(before, options.animation, *options.time, model);
    }
    const Source src{model, name, options, uses_extension(model, "KHR_mesh_quantization")};
    const std::vector<Light> lights = load_lights(src);
    const std::vector<Instance> instances = walk(src, lights, scene);
    check_triangle_count(src, instances);
    Builder out{scene};
    const std::vector<bool> used = used_materials(src, instances, out);
    load_materials(src, used, scene);
    if (out.default_material >= 0) scene.materials.push_back(Material{});
    out.needs = needs_of(src, instances, used, scene);
    const std::vector<SkinPose> skins = skin_poses(src, instances);
    auto animator = std::make_shared<Animator>();
    auto deformation = std::make_shared<Deformation>();
    if (keep_deformation) {
      bind_instances(src, instances, *animator);
      deformation->normals = out.needs.normals;
      out.deform = deformation.get();
    }
    for (size_t i = 0; i < instances.size(); ++i) {
      const Instance& in = instances[i];
      ++scene.mesh_instances;
      if (out.deform) out.binding = animator->instances[i].binding;
      append_mesh(src, in.mesh, in.world, weights_of(src, in), in.skin >= 0 ? &skins[size_t(in.skin)] : nullptr, out);
    }
    out.deform = nullptr;
    if (options.instances != InstancesMode::Flatten)
      keep_instances(src, instances, skins, out, options.instances, scene);
    ignored_features(src, out, scene);
    if (!posed.empty())
      for (std::string& note : scene.ignored_features)
        if (note.find(": not played; the scene is shown as its nodes are") != std::string::npos)
          note = posed + ": its node transforms and morph weights applied" +
                 (model.animations.size() > 1 && options.animation != "all"
                      ? " (not the other " + std::to_string(model.animations.size() - 1) + ")"
                      : std::string());
    finish(scene);
    if (keep_deformation) {
      Deformation& d = *deformation;
      CHECK(d.corners.size() == scene.positions.size());
      d.matrix_count = animator->matrix_count;
      d.weight_count = animator->weight_count;
      for (const Animator::Bound& b : animator->instances) {
        d.skinned_instances += b.binding.skinned;
        d.morphed_instances += b.binding.weight_count != 0;
        d.instance_slots.push_back(b.binding.skinned ? UINT32_MAX : b.binding.matrix_base);
      }
      {
        // The animation's name and range (its channels checked on the way).
        const Source at{model, name, options, uses_extension(model, "KHR_mesh_quantization")};
        std::vector<tinygltf::Node> nodes = model.nodes;
        AnimationInfo info;
        pose_animation(at, options.animation, 0.0, model, &info);
        model.nodes = nodes;
        d.animation = info.name;
        d.start = info.first;
        d.end = info.last;
        animator->animated = true;
      }
      animator->file_nodes = std::move(file_nodes);
      animator->path = name;
      animator->options = options;
      animator->quantized = uses_extension(model, "KHR_mesh_quantization");
      animator->model = std::move(model);
      d.pose_at = [animator](double t) { return animator->pose(t); };
      scene.deformation = std::move(deformation);
    }
    return scene;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // e.g. std::bad_alloc, or a throw inside tinygltf
    throw Error(name + ": " + e.what());
  }
}

}  // namespace
}  // namespace gltf

Scene load_gltf(const std::string& path, const GltfLoadOptions& options) {
  const auto read = [&] {
    std::string bytes = gltf::read_file(path);
    gltf::check_extension(path, bytes);
    return bytes;
  };
  std::error_code ec;
  std::filesystem::path folder = std::filesystem::absolute(path, ec).parent_path();
  gltf::UriPolicy policy{std::filesystem::weakly_canonical(folder, ec), options.allow_external_paths};
  return gltf::load(path, read, policy, options);
}

Scene load_gltf_text(const std::string& text, const std::string& name, const GltfLoadOptions& options) {
  gltf::UriPolicy policy{"", options.allow_external_paths};
  return gltf::load(name, [&] { return text; }, policy, options);
}

}  // namespace vkrt
