// An instance of the two-level structure (gpu/two_level_accel.hpp,
// traverse_two_level.glsl): a mesh's bottom-level BVH placed in the world.
// The top level's leaves name instances; a ray that reaches one is moved
// into the mesh's space, o' = L^-1 (o - T) and d' = L^-1 d, for the
// instance's object-to-world transform x -> L x + T, and walks the mesh's
// BVH from blas_root. The direction is not renormalised, so t is the same
// in both spaces. world_to_object holds L^-1 by rows (3x4, as Vulkan's
// VkTransformMatrixKHR is laid out) with T in the fourth column.
// Layout: std430, 64 bytes.
#ifndef VKRT_INSTANCE_H
#define VKRT_INSTANCE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// The instance mirrors its mesh (a negative determinant): the flattened
// triangles swap vertices 1 and 2 to keep their winding (as the glTF
// loader flattens them), so a hit's barycentrics u and v swap too.
VKRT_CONST(uint, INSTANCE_FLAG_MIRRORED, 1u);

struct GpuInstance {
  vec4 world_to_object[3];  // rows: object_k = dot(row_k.xyz, world - T), T = (row_0.w, row_1.w, row_2.w)
  uint blas_root;   // the mesh's root node in the bottom levels' node array
  uint blas_nodes;  // the mesh's node count; 0: an empty mesh, never hit
  // A hit's flattened id is prim_offset + the bottom triangle's attribute
  // id (v0.w, scene/instances.hpp MeshAttributes), modulo 2^32: the
  // instance's first flattened id minus its mesh's first attribute id.
  uint prim_offset;
  uint flags;       // INSTANCE_FLAG_*
};

// What the renderer's shading reads of the instance a hit names
// (TraceHitInfo::instance; wf_shade.comp): its object-to-world transform
// for the hit triangle's corners, and the inverse transpose of its linear
// part for normals (normalised after). Layout: std430, 96 bytes.
struct GpuInstanceShading {
  vec4 object_to_world[3];  // rows: world_k = dot(row_k.xyz, object) + row_k.w
  vec4 normal_to_world[3];  // rows of L^-T; row_0.w = 1 where the instance mirrors (INSTANCE_FLAG_MIRRORED), else 0
};

VKRT_NAMESPACE_END
#endif
