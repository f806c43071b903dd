#version 460
#extension GL_GOOGLE_include_directive : require
// The pose pass (shared/deform.h): one invocation per triangle poses its
// three corners (morph targets, then skin) and writes the triangle as the
// LBVH builders and refit read it (shared/triangle.h: scene order, the
// primitive id in v0.w, canonical zeros). In float; the CPU's double pose
// (scene/deformation.hpp) is its oracle, within the bound derived in
// tests/test_pose_pass.cpp.
#include "deform.h"
#include "triangle.h"

layout(local_size_x = POSE_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Vertices { GpuDeformVertex vertices[]; };
layout(std430, binding = 1) readonly buffer Deltas { vec4 deltas[]; };
layout(std430, binding = 2) readonly buffer Corners { uint corners[]; };
layout(std430, binding = 3) readonly buffer Matrices { GpuPoseMatrix matrices[]; };
layout(std430, binding = 4) readonly buffer MorphWeights { float morph_weights[]; };
layout(std430, binding = 5) writeonly buffer Triangles { GpuTriangle triangles[]; };
layout(push_constant) uniform Push { PosePush push; };

#include "common.glsl"  // after local_size_x: linear_invocation_id() reads gl_WorkGroupSize

// Adds w * matrix `slot` to the blend (a weight of 0 names no joint).
void blend(inout vec4 r0, inout vec4 r1, inout vec4 r2, inout float sum, uint slot, float w) {
  if (w == 0.0) return;
  r0 += w * matrices[slot].rows[0];
  r1 += w * matrices[slot].rows[1];
  r2 += w * matrices[slot].rows[2];
  sum += w;
}

vec3 pose(uint index) {
  GpuDeformVertex v = vertices[index];
  vec3 p = v.rest.xyz;
  for (uint t = 0u; t < v.morph.y; ++t) {
    float w = morph_weights[v.morph.z + t];
    if (w != 0.0) p += w * deltas[v.morph.x + t].xyz;
  }
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  float sum = 0.0;
  for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, v.joints0[k], v.weights0[k]);
  for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, v.joints1[k], v.weights1[k]);
  if (sum == 0.0 || isnan(sum) || isinf(sum)) return p;
  vec4 q = vec4(p, 1.0);
  vec3 moved = vec3(dot(r0, q), dot(r1, q), dot(r2, q)) / sum;
  return mix(moved, vec3(0.0), equal(moved, vec3(0.0)));  // -0 -> +0, as the builders' input is canonical
}

void main() {
  uint t = linear_invocation_id();
  if (t >= push.triangle_count) return;
  GpuTriangle tri;
  tri.v0 = vec4(pose(corners[3u * t]), uintBitsToFloat(t));
  tri.v1 = vec4(pose(corners[3u * t + 1u]), 0.0);
  tri.v2 = vec4(pose(corners[3u * t + 2u]), 0.0);
  triangles[t] = tri;
}
