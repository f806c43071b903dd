// Shared by the glTF loader's translation units (gltf_*.cpp); not a public
// header. The tinygltf implementation lives in gltf_loader.cpp only.
#pragma once
// host/image/png.cpp owns stb_image_write; tinygltf must not pull it in.
#ifndef TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "check.hpp"
#include "scene/scene.hpp"

namespace vkrt::gltf {

// The parsed file and its path: every message starts with the path.
struct Source {
  const tinygltf::Model& model;
  std::string path;

  [[noreturn]] void fail(const std::string& what) const { throw Error(path + ": " + what); }
};

// " 'name'" for a named glTF object, "" for an unnamed one.
inline std::string quoted(const std::string& name) {
  return name.empty() ? std::string() : " '" + name + "'";
}

// "mesh 'Box' primitive 0": where an accessor is used, for messages.
inline std::string primitive_label(const tinygltf::Model& m, int mesh, int prim) {
  return "mesh " + std::to_string(mesh) + quoted(m.meshes[size_t(mesh)].name) +
         " primitive " + std::to_string(prim);
}

// Geometry accumulated over the scene walk (gltf_primitive.cpp), finished
// into Scene by gltf_loader.cpp.
struct Builder {
  Scene& scene;
  int32_t default_material = -1;     // index in scene.materials once added
  std::vector<bool> material_used;   // per scene material, by emitted triangles
  bool any_normals = false;          // some emitted triangle has vertex normals
  bool all_have_texcoords = true;
};

// Materials and the textures they use (gltf_material.cpp): appends one
// scene material per glTF material, in file order, so glTF material i is
// scene material i.
void load_materials(const Source& src, Scene& scene);

// Appends the triangles of one mesh instance with world transform `world`
// (gltf_primitive.cpp).
void append_mesh(const Source& src, int mesh, const glm::dmat4& world, Builder& out);

}  // namespace vkrt::gltf
