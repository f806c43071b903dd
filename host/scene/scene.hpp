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
#include <limits>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

namespace vkrt {

// The most triangles a loaded scene may have (glTF instances and
// procedural specs are refused beyond it, before any is made): 2^28, 9 GiB
// of positions on the host and 12 GiB on the device.
constexpr uint64_t kMaxSceneTriangles = uint64_t(1) << 28;

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::infinity()};
  glm::vec3 hi{-std::numeric_limits<float>::infinity()};
  void grow(const glm::vec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  void grow(const Bounds& b) { lo = glm::min(lo, b.lo); hi = glm::max(hi, b.hi); }
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  glm::vec3 extent() const { return hi - lo; }
};

// An image as a material uses it: RGBA8 as stored in the file (sRGB for
// base colour and emissive, linear for metallic-roughness, normal and
// occlusion: the material slot says which), with the glTF sampler.
struct Texture {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba8;  // row-major, top row first
  int wrap_s = 10497;          // glTF sampler wrap modes (REPEAT default)
  int wrap_t = 10497;
  int mag_filter = -1;         // glTF sampler filters (9728 NEAREST, 9729 LINEAR, 9984..9987 mipmap modes), -1 unset
  int min_filter = -1;
  std::string name;            // for messages: "image 3 'wood' (texture 2)"
};

// A material's use of a texture (glTF textureInfo): the texture, its
// texture coordinate set, and KHR_texture_transform as a 2x3 matrix
// (uv' = transform * (u, v, 1) = T * R * S, identity without the extension).
struct TextureRef {
  int32_t texture = -1;  // index into Scene::textures, or -1 (none)
  uint32_t texcoord = 0; // TEXCOORD_0 or TEXCOORD_1
  glm::mat3x2 transform{1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f};  // columns: x axis, y axis, offset
  bool used() const { return texture >= 0; }
};

enum class AlphaMode : uint32_t { Opaque = 0, Mask = 1, Blend = 2 };

// glTF 2.0 metallic-roughness material (§3.9), with the defaults of the
// specification, and KHR_materials_emissive_strength folded into emissive.
struct Material {
  glm::vec4 base_color{1.0f};          // linear RGBA factor
  TextureRef base_color_texture;       // sRGB RGBA
  float metallic = 1.0f;
  float roughness = 1.0f;
  TextureRef metallic_roughness_texture;  // linear: G roughness, B metallic
  TextureRef normal_texture;           // linear tangent-space normal
  float normal_scale = 1.0f;
  TextureRef occlusion_texture;        // linear: R
  float occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};            // linear factor x emissive strength
  TextureRef emissive_texture;         // sRGB RGB
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  std::string name;
};

// KHR_lights_punctual, in world space. Intensity as the extension defines
// it: directional lights in lux (lm/m^2), point and spot lights in candela
// (lm/sr); colour is linear RGB.
struct Light {
  enum class Type : uint32_t { Directional = 0, Point = 1, Spot = 2 } type = Type::Point;
  glm::vec3 colour{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;                  // 0: infinite
  glm::vec3 position{0.0f};            // point and spot
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // where it shines (the node's -Z), unit
  float inner_cone = 0.0f;             // spot, radians
  float outer_cone = 0.7853982f;
  std::string name;
};

struct Camera {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, orthogonal to forward
  float yfov = 0.7854f;                  // vertical field of view, radians
};

struct InstancedGeometry;  // scene/instances.hpp
struct Deformation;        // scene/deformation.hpp

struct Scene {
  std::string source;  // the file it came from, for messages

  // Geometry: 3 positions per triangle, world space.
  std::vector<glm::vec3> positions;  // size 3 * triangle_count()
  std::vector<uint32_t> material_ids;  // per triangle, index into materials

  // Shading attributes, 3 per triangle (its corners), each present only
  // when the scene needs it (empty otherwise). "Used" and "some mesh" mean
  // by a drawn primitive (a triangle topology with POSITION), and a texture
  // counts when it decoded:
  //   normals    when some mesh has NORMAL; zero for triangles of meshes
  //              without (shading uses the geometric normal there);
  //   tangents   when a used material has a normal map: TANGENT from the
  //              file where the mesh has it with NORMAL (xyz world space,
  //              w = +-1 the bitangent's sign: bitangent = cross(normal,
  //              tangent.xyz) * w), else, for triangles whose material has
  //              a normal map, per triangle from its positions and the
  //              normal map's texture coordinates (scene/tangents.hpp);
  //              zero for the other triangles;
  //   texcoords  TEXCOORD_0 when a used texture reads set 0; texcoords1
  //              TEXCOORD_1 when one reads set 1; as stored (TextureRef::
  //              transform applies at lookup); zero where a mesh lacks the
  //              set (with a warning when its material reads it);
  //   colors     COLOR_0 (linear RGBA, clamped to [0, 1]) when some mesh
  //              has it; 1 elsewhere.
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> tangents;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec2> texcoords1;
  std::vector<glm::vec4> colors;

  std::vector<Material> materials;    // never empty once loaded (default added)
  std::vector<Texture> textures;      // only textures a drawn material uses, each decoded once
  std::vector<Light> lights;          // KHR_lights_punctual instances, in node order

  // The file's perspective cameras in node order (the first is the default
  // view), each with its glTF name ("" when it has none).
  struct NamedCamera {
    Camera camera;
    std::string name;
  };
  std::vector<NamedCamera> cameras;

  // Two levels (scene/instances.hpp): the meshes in their own space and
  // their instances, kept when the load asked for them
  // (GltfLoadOptions::keep_instances) and some mesh is drawn more than once
  // (or the scene is a procedural forest). `positions` and the attributes
  // still hold the flattened triangles, with the same primitive ids, except
  // for a procedural forest beyond 2^24 triangles (170 trees; 2^28 with
  // --instances flatten): it has no flattened form (empty positions) and
  // only two levels take it (the BVH structures of every command).
  std::shared_ptr<const InstancedGeometry> instances;
  // A deforming scene's vertices and animation, kept when the load asked
  // for them (GltfLoadOptions::deformation; glTF files only).
  std::shared_ptr<const Deformation> deformation;

  // Load statistics for the log.
  uint32_t dropped_nonfinite = 0;     // triangles with NaN/inf/huge coordinates
  uint32_t skipped_points_lines = 0;  // primitives of mode POINTS/LINE*
  uint32_t mesh_instances = 0;
  std::vector<std::string> ignored_extensions;  // in extensionsUsed, not implemented (not required)
  // What the file has that vkrt does not apply, one line each ("2
  // animations: not played; ...", "KHR_materials_clearcoat on 3 materials: not applied
  // ...", ...), and warnings (a texture whose image is missing or cannot be
  // decoded: its materials keep their factors; a texture coordinate set a
  // mesh lacks). The load line prints both.
  std::vector<std::string> ignored_features;
  std::vector<std::string> warnings;

  uint32_t triangle_count() const { return static_cast<uint32_t>(positions.size() / 3); }
  Bounds bounds() const {
    Bounds b;
    for (const auto& p : positions) b.grow(p);
    return b;
  }
};

}  // namespace vkrt
