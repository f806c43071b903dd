// The scene model: world-space triangles and what shading needs, nothing else.
//
// Primitive (triangle) order: the glTF scene's root nodes in order, each
// subtree depth first (a node before its children, children in order), each
// mesh's primitives in order, triangles in index order. Triangles dropped at
// load (NaN/inf/huge coordinates) leave no gap: ids are dense.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vkrt {

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  void grow(const glm::vec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  void grow(const Bounds& b) { lo = glm::min(lo, b.lo); hi = glm::max(hi, b.hi); }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  glm::vec3 extent() const { return hi - lo; }
};

struct Texture {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;  // sRGB-encoded, row-major, top row first
  int wrap_s = 10497;          // glTF sampler wrap modes (REPEAT default)
  int wrap_t = 10497;
};

struct Material {
  glm::vec4 base_color{1.0f};  // linear RGBA factor
  int32_t base_color_texture = -1;  // index into Scene::textures, or -1
};

struct Camera {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, orthogonal to forward
  float yfov = 0.7854f;                  // vertical field of view, radians
};

struct Scene {
  std::string source;  // the file it came from, for messages

  // Geometry: 3 positions per triangle, world space.
  std::vector<glm::vec3> positions;  // size 3 * triangle_count()
  std::vector<uint32_t> material_ids;  // per triangle, index into materials

  // Shading attributes. Normals: present when some mesh has them, zero for
  // triangles of meshes without (shading uses the geometric normal there).
  // Texture coordinates: present when every triangle has them and a
  // material uses a texture (empty otherwise).
  std::vector<glm::vec3> normals;     // 3 per triangle, world space, unit (or zero)
  std::vector<glm::vec2> texcoords;   // 3 per triangle (TEXCOORD_0)

  std::vector<Material> materials;    // never empty once loaded (default added)
  std::vector<Texture> textures;      // only textures a material uses

  std::optional<Camera> camera;       // the first camera in the scene, if any

  // Load statistics for the log.
  uint32_t dropped_nonfinite = 0;     // triangles with NaN/inf/huge coordinates
  uint32_t skipped_points_lines = 0;  // primitives of mode POINTS/LINE*
  uint32_t mesh_instances = 0;
  std::vector<std::string> ignored_extensions;  // in extensionsUsed, not implemented (not required)

  uint32_t triangle_count() const { return static_cast<uint32_t>(positions.size() / 3); }
  Bounds bounds() const {
    Bounds b;
    for (const auto& p : positions) b.grow(p);
    return b;
  }
};

}  // namespace vkrt
