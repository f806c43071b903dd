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
  // The fields read one by one: the normal's 16 bytes only when normals are posed.
  vec3 p = vertices[index].rest.xyz;
  uvec4 morph = vertices[index].morph;
  bool normals = false;
  vec3 n = vec3(0.0);
  if (push.normals != 0u) {
    vec4 file_normal = vertices[index].normal;
    normals = file_normal.w != 0.0;
    n = file_normal.xyz;
  }
  for (uint t = 0u; t < morph.y; ++t) {
    float w = morph_weights[morph.z + t];
    if (w == 0.0) continue;
    p += w * deltas[morph.x + t].xyz;
    if (normals) n += w * normal_deltas[morph.x + t].xyz;
  }
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  float sum = 0.0;
  uvec4 joints0 = vertices[index].joints0;
  vec4 weights0 = vertices[index].weights0;
  for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, joints0[k], weights0[k]);
  vec4 weights1 = vertices[index].weights1;
  if (weights1 != vec4(0.0)) {  // a second set (rigid and one-set vertices skip its 32 bytes)
    uvec4 joints1 = vertices[index].joints1;
    for (int k = 0; k < 4; ++k) blend(r0, r1, r2, sum, joints1[k], weights1[k]);
  }
  if (sum != 0.0 && !isnan(sum) && !isinf(sum)) {
    vec4 q = vec4(p, 1.0);
    p = vec3(dot(r0, q), dot(r1, q), dot(r2, q)) / sum;
    if (normals) {  // the inverse transpose up to a positive factor: cofactors times sign(det)
      vec3 a = r0.xyz, b = r1.xyz, c = r2.xyz;  // rows of the blend's linear part times `sum`
      // A^-1 has columns (b x c, c x a, a x b) / det, so A^-T n is their dot products with n over det.
      vec3 ca = cross(b, c), cb = cross(c, a), cc = cross(a, b);
      float det = dot(a, ca);
      vec3 m = vec3(dot(ca, n), dot(cb, n), dot(cc, n));  // det A^-T n
      // (sum A)^-T = A^-T / sum and det(sum A) = sum^3 det A: the direction's
      // sign is that of det * sum. A singular blend (a joint scaled to 0) has
      // no inverse: zero, the geometric normal (the CPU falls back to the face's).
      n = det == 0.0 ? vec3(0.0) : (det < 0.0) != (sum < 0.0) ? -m : m;
    }
  }
  posed[index] = vec4(mix(p, vec3(0.0), equal(p, vec3(0.0))), 0.0);  // -0 -> +0: the builders' input is canonical
  if (push.normals != 0u) {
    float len = length(n);
    posed_normals[index] = normals && len > 0.0 && !isinf(len) ? vec4(n / len, 0.0) : vec4(0.0);
  }
}
