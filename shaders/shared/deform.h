// The pose pass (gpu/pose_pass.hpp): a deforming scene's vertices moved on
// the GPU each frame by morph targets, then by skin (or rigid node)
// matrices (pose_vertices.comp, one invocation per vertex), then gathered
// into the triangles the BVH builders read in scene order, or a refit
// reads in its tree's leaf order (pose_gather.comp). The host evaluates the animation (scene/deformation.hpp) and
// uploads, per frame, the matrices (3x4 rows, object to world) and the
// morph weights; the vertices, deltas and corners are uploaded once.
//   p = rest + sum_t weight[first_weight + t] * delta[first_delta + t]
//   p' = (sum_k w_k M[j_k] (p, 1)) / sum_k w_k     (over both joint sets)
// A vertex whose weights sum to zero (or not to a finite number) keeps p,
// as the CPU pose does (scene/deformation.hpp). Layout: std430.
#ifndef VKRT_DEFORM_H
#define VKRT_DEFORM_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, POSE_WORKGROUP_SIZE, 64u);

// One vertex of one mesh instance, 112 bytes. A rigid instance's vertices
// name one matrix (its node's world transform) with weight 1. Normals (when
// the scene's shading reads them): n + sum_t weight_t normal_delta_t, then
// by the blend's inverse transpose (its cofactor matrix times the sign of
// its determinant), normalised; zero where that degenerates (shading then
// takes the geometric normal).
struct GpuDeformVertex {
  vec4 rest;      // xyz: the file's position in the mesh's space; w: 0
  vec4 normal;    // xyz: the file's normal; w: 1 when the vertex has one, else 0
  uvec4 joints0;  // matrix slots (JOINTS_0 offset by the skin's first slot)
  vec4 weights0;  // WEIGHTS_0 as the file gives them
  uvec4 joints1;  // JOINTS_1 / WEIGHTS_1, weights 0 without a second set
  vec4 weights1;
  uvec4 morph;    // x: first delta, y: target count, z: first morph weight, w: 0
};

// One matrix slot: rows of the 3x4 object-to-world matrix.
struct GpuPoseMatrix {
  vec4 rows[3];
};

struct PosePush {
  uint count;    // vertices (pose_vertices), triangles (pose_gather)
  uint use_map;  // pose_gather: triangle k is primitive map[k] (a tree's leaf order), else primitive k
  uint normals;  // 1: pose the normals too (pose_vertices), write them per corner in scene order (pose_gather)
  uint pad0;
};

// The level-order refit (refit_levels.comp, gpu/level_refit.hpp): one
// dispatch per height, nodes [first, first + count) of the level list.
struct RefitLevelPush {
  uint first;
  uint count;
  uint pad0;
  uint pad1;
};

VKRT_NAMESPACE_END
#endif
