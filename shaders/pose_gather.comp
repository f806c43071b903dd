#version 460
#extension GL_GOOGLE_include_directive : require
// The pose pass, step 2 (shared/deform.h): one invocation per triangle
// slot k writes primitive p's posed corners, p = map[k] (a refitted tree's
// leaf order, as its triangle array holds them) or p = k (scene order, a
// build's input), with p in v0.w (shared/triangle.h).
#include "deform.h"
#include "triangle.h"

layout(local_size_x = POSE_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Corners { uint corners[]; };
layout(std430, binding = 1) readonly buffer Posed { vec4 posed[]; };
layout(std430, binding = 2) readonly buffer Map { uint map[]; };
layout(std430, binding = 3) writeonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = 4) readonly buffer PosedNormals { vec4 posed_normals[]; };
layout(std430, binding = 5) writeonly buffer CornerNormals { vec4 corner_normals[]; };  // 3 per triangle, scene order
layout(push_constant) uniform Push { PosePush push; };

#include "common.glsl"  // after local_size_x: linear_invocation_id() reads gl_WorkGroupSize

void main() {
  uint k = linear_invocation_id();
  if (k >= push.count) return;
  uint p = push.use_map != 0u ? map[k] : k;
  GpuTriangle t;
  t.v0 = vec4(posed[corners[3u * p]].xyz, uintBitsToFloat(p));
  t.v1 = vec4(posed[corners[3u * p + 1u]].xyz, 0.0);
  t.v2 = vec4(posed[corners[3u * p + 2u]].xyz, 0.0);
  triangles[k] = t;
  if (push.normals != 0u)
    for (uint c = 0u; c < 3u; ++c) corner_normals[3u * p + c] = posed_normals[corners[3u * p + c]];
}
