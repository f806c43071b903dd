#version 460
#extension GL_GOOGLE_include_directive : require
// The pose pass, step 1 (shared/deform.h): one invocation per vertex moves
// it by its morph targets, then by its skin's (or its node's) matrices,
// into `posed` (xyz; w 0). In float; the CPU's double pose
// (scene/deformation.hpp) is its oracle, within the bound derived in
// tests/test_pose_pass.cpp.
#include "deform.h"

layout(local_size_x = POSE_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Vertices { GpuDeformVertex vertices[]; };
layout(std430, binding = 1) readonly buffer Deltas { vec4 deltas[]; };
layout(std430, binding = 2) readonly buffer Matrices { GpuPoseMatrix matrices[]; };
layout(std430, binding = 3) readonly buffer MorphWeights { float morph_weights[]; };
layout(std430, binding = 4) writeonly buffer Posed { vec4 posed[]; };
layout(std430, binding = 5) readonly buffer NormalDeltas { vec4 normal_deltas[]; };
layout(std430, binding = 6) writeonly buffer PosedNormals { vec4 posed_normals[]; };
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

void main() {
  uint index = linear_invocation_id();
  if (index >= push.count) return;
  GpuDeformVertex v = vertices[index];
  vec3 p = v.rest.xyz;
  vec3 n = v.normal.xyz;
  bool normals = push.normals != 0u && v.normal.w != 0.0;
  for (uint t = 0u; t < v.morph.y; ++t) {
    float w = morph_weights[v.morph.z + t];
    if (w == 0.0) continue;
    p += w * deltas[v.morph.x + t].xyz;
    if (normals) n += w * normal_deltas[v.morph.x + t].xyz;
  }
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  float sum = 0.0;
  for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, v.joints0[k], v.weights0[k]);
  for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, v.joints1[k], v.weights1[k]);
  if (sum != 0.0 && !isnan(sum) && !isinf(sum)) {
    vec4 q = vec4(p, 1.0);
    p = vec3(dot(r0, q), dot(r1, q), dot(r2, q)) / sum;
    if (normals) {  // the inverse transpose up to a positive factor: cofactors times sign(det)
      vec3 a = r0.xyz, b = r1.xyz, c = r2.xyz;  // rows of the blend's linear part (the 1 / sum cancels)
      // A^-1 has columns (b x c, c x a, a x b) / det, so A^-T n is their dot products with n over det.
      vec3 ca = cross(b, c), cb = cross(c, a), cc = cross(a, b);
      float det = dot(a, ca);
      vec3 m = vec3(dot(ca, n), dot(cb, n), dot(cc, n));  // det A^-T n
      n = det < 0.0 ? -m : m;
    }
  }
  posed[index] = vec4(mix(p, vec3(0.0), equal(p, vec3(0.0))), 0.0);  // -0 -> +0: the builders' input is canonical
  if (push.normals != 0u) {
    float len = length(n);
    posed_normals[index] = normals && len > 0.0 && !isinf(len) ? vec4(n / len, 0.0) : vec4(0.0);
  }
}
