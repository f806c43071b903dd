// Instanced geometry: distinct meshes in their own space and the instances
// that place them in the world, the input of the two-level structure
// (gpu/two_level_accel.hpp). Its flattened form is what one level traces:
// every instance's triangles in world space, in instance order.
//
// Flattening (flatten_instances) is the glTF loader's rule
// (gltf_primitive.cpp): a world vertex is float(M (p, 1)) computed in
// double, and an instance whose linear part has a negative determinant
// (a mirror) swaps each triangle's vertices 1 and 2, which keeps its front
// faces counter-clockwise. Primitive ids: instance k's triangles are
// [first_prim_k, first_prim_k + its mesh's triangles), dense in instance order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vkrt {

// Whether a scene is traced in two levels (docs/bvh.md, "Two levels"):
// Flatten never; TwoLevel always (a scene of one mesh is one instance);
// Auto when some mesh is drawn more than once (an instanced scene).
enum class InstancesMode { Auto, Flatten, TwoLevel };
std::string instances_mode_name(InstancesMode mode);     // "auto", "flatten", "two-level"
InstancesMode parse_instances_mode(const std::string& name);  // throws naming the three

struct MeshInstance {
  uint32_t mesh = 0;                   // index into InstancedGeometry::meshes
  glm::dmat4 object_to_world{1.0};     // affine (the last row 0 0 0 1)
  uint32_t first_prim = 0;             // the flattened id of its first triangle
};

// What shading reads of the meshes, in their own space: each mesh's
// triangles once, meshes in order (mesh m's from mesh_first_prims()[m]),
// with Scene's presence rules and meanings (scene.hpp): material ids per
// triangle, and 3 per triangle of the normals, tangents, texture
// coordinates and colours the scene has. An "attribute id" indexes them;
// the two-level structure's bottom-level triangles carry it (v0.w) and the
// renderer shades an instance's hit with the instance's transform
// (instance.h GpuInstanceShading).
struct MeshAttributes {
  std::vector<uint32_t> material_ids;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> tangents;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec2> texcoords1;
  std::vector<glm::vec4> colors;
};

struct InstancedGeometry {
  std::vector<std::vector<glm::vec3>> meshes;  // per mesh, 3 positions per triangle, its own space
  std::vector<MeshInstance> instances;
  MeshAttributes attributes;  // material_ids.size() == the meshes' triangles (each mesh once)

  // Each mesh's first attribute id (the triangles of the meshes before it).
  std::vector<uint32_t> mesh_first_prims() const;

  uint64_t triangle_count() const;  // of the flattened scene
  // Sets every instance's first_prim (instance order); throws when the
  // flattened scene would reach 2^32 triangles (a hit's 32-bit id).
  void number_primitives();
};

// A scene of one mesh, its triangles and attributes, as one instance at the identity.
InstancedGeometry one_instance(const Scene& scene);

bool mirrors(const glm::dmat4& object_to_world);  // det of the linear part < 0

// A mesh vertex in the world, as flattening computes it.
glm::vec3 to_world(const glm::dmat4& object_to_world, const glm::vec3& p);

// The flattened triangles (3 per triangle, primitive order).
std::vector<glm::vec3> flatten_instances(const InstancedGeometry& geometry);

// The world box of an instance of a mesh whose own box is `mesh_box`: its
// corners transformed in double, rounded outward to float and widened by 2
// float ulps of the largest coordinate per axis, so that it holds every
// flattened vertex of the instance. Empty for an empty mesh box.
Bounds instance_world_box(const Bounds& mesh_box, const glm::dmat4& object_to_world);

// The world box of every instance's triangles (instance_world_box of each).
Bounds instanced_bounds(const InstancedGeometry& geometry);

// The largest condition number (2-norm: largest over smallest singular
// value) of the instances' linear parts; 1 for rotations and uniform
// scales, 0 without instances.
double max_condition(const InstancedGeometry& geometry);

// Why an instance cannot be traced in two levels, or "" when it can: its
// transform must be finite and invertible with a condition number of at
// most kMaxInstanceCondition (the ray's transform loses about log2(cond)
// bits; a scale ratio of 10^4 leaves 10 of float's 24) and an inverse of
// normal floats, and its world box within the loaders' coordinate limit
// (so that flattening drops none of its triangles). The glTF loader
// flattens a scene with such an instance, and says so.
inline constexpr double kMaxInstanceCondition = 1e4;
// `world_box`: where given, set to instance_world_box's box when there is
// no problem (computed on the way).
std::string instance_problem(const Bounds& mesh_box, const glm::dmat4& object_to_world, Bounds* world_box = nullptr);

}  // namespace vkrt
