// Shared by the glTF loader's translation units (gltf_*.cpp); not a public
// header. The tinygltf implementation lives in gltf_loader.cpp only.
#pragma once
// host/image/png.cpp owns stb_image_write; tinygltf must not pull it in.
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

#include <set>
#include <utility>
#include <string>
#include <vector>

#include "check.hpp"
#include "scene/deformation.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"

namespace vkrt::gltf {

// The parsed file and its path: every message starts with the path.
struct Source {
  const tinygltf::Model& model;
  std::string path;
  GltfLoadOptions options;
  bool mesh_quantization = false;  // KHR_mesh_quantization in extensionsUsed

  [[noreturn]] void fail(const std::string& what) const { throw Error(path + ": " + what); }
};

// " 'name'" for a named glTF object, "" for an unnamed one (not "quoted":
// std::quoted would win overload resolution for a non-const string).
inline std::string name_suffix(const std::string& name) {
  return name.empty() ? std::string() : " '" + name + "'";
}

// "mesh 'Box' primitive 0": where an accessor is used, for messages.
inline std::string primitive_label(const tinygltf::Model& m, int mesh, int prim) {
  return "mesh " + std::to_string(mesh) + name_suffix(m.meshes[size_t(mesh)].name) +
         " primitive " + std::to_string(prim);
}

inline std::string material_label(const tinygltf::Model& m, int material) {
  return "material " + std::to_string(material) + name_suffix(m.materials[size_t(material)].name);
}

// A primitive is drawn when it is a triangle topology with POSITION
// (points and lines are skipped; §3.7.2.1: no POSITION, nothing to draw).
bool drawn(const tinygltf::Primitive& p);

// What the emitted triangles carry beside positions (scene.hpp: an array is
// present only when the scene needs it), decided before any triangle is
// emitted from the drawn primitives and the materials they use.
struct Needs {
  bool normals = false;     // some drawn primitive has NORMAL
  bool colors = false;      // some drawn primitive has COLOR_0
  bool texcoords0 = false;  // a used material reads a texture with set 0
  bool texcoords1 = false;  // ... with set 1
  bool tangents = false;    // a used material has a normal map
};

// Where the mesh instance being appended takes its pose from in a
// Deformation (scene/deformation.hpp): its first matrix slot (its node's,
// or its skin's first joint's), its first morph weight and weight count.
struct DeformBinding {
  uint32_t matrix_base = 0;
  uint32_t weight_base = 0;
  uint32_t weight_count = 0;
  bool skinned = false;
};

// Geometry accumulated over the scene walk (gltf_primitive.cpp), finished
// into Scene by gltf_loader.cpp.
struct Builder {
  Scene& scene;
  Needs needs;
  int32_t default_material = -1;  // index in scene.materials, when a drawn primitive has none
  std::set<std::pair<int, uint32_t>> warned_texcoords;  // (mesh, set) lacking a set a material reads
  std::set<int> unapplied_target_meshes;  // meshes whose TEXCOORD_n/COLOR_n morph targets have weight
  Deformation* deform = nullptr;  // GltfLoadOptions::deformation: the vertices and corners captured too
  DeformBinding binding;          // ... for the instance being appended
};

// An instance's morph target weights (§3.7.2.2: node.weights, else
// mesh.weights; empty: all zero) and where they come from, for messages.
struct MorphWeights {
  std::vector<double> values;
  std::string from;  // "node 3", "mesh 1"
};

// A skin at one pose (§3.7.3 "Skins"): per joint, the joint node's global
// transform times its inverse bind matrix, in double. A skinned mesh's
// vertices are sum_k w_k joints[j_k] v, its own node's transform ignored.
struct SkinPose {
  int skin = -1;
  std::vector<glm::dmat4> joints;
};

// Materials and the textures they use (gltf_material.cpp): appends one
// scene material per glTF material, in file order, so glTF material i is
// scene material i. Textures are decoded only for materials `used` marks
// (drawn); the others keep their factors and TextureRef::texture = -1.
// Texture problems are warnings (errors with options.strict); material
// extensions vkrt does not apply are listed in scene.ignored_features.
void load_materials(const Source& src, const std::vector<bool>& used, Scene& scene);

// KHR_lights_punctual: the file's light definitions, checked
// (gltf_lights.cpp), and one light instance for a node.
std::vector<Light> load_lights(const Source& src);
void instance_light(const Source& src, int node, const glm::dmat4& world,
                    const std::vector<Light>& lights, Scene& scene);

// The triangles one instance of the mesh gives at most (before dropping
// non-finite ones), from its drawn primitives' accessor counts; primitives
// whose accessors cannot be read count 0 (reading them fails).
uint64_t mesh_triangles(const Source& src, int mesh);

// Appends the triangles of one mesh instance with world transform `world`
// and its morph target weights (gltf_primitive.cpp); a skinned instance
// (`skin` not null) is posed by its joints instead of `world`: morph
// targets first, then the skin, all in double, rounded to float once.
void append_mesh(const Source& src, int mesh, const glm::dmat4& world, const MorphWeights& weights,
                 const SkinPose* skin, Builder& out);

}  // namespace vkrt::gltf
