#version 460
// Renders one primary ray per pixel centre with simple Lambert shading:
// base colour * (ambient + n . l) for one directional light. Writes linear
// colour and the hit (primitive id, t) of every pixel.
#extension GL_GOOGLE_include_directive : require
#include "render_push.h"
#include "bvh_node.h"
#include "triangle.h"
#include "ray.h"
#include "trace_push.h"

layout(local_size_x = RENDER_WORKGROUP_SIZE) in;

layout(std430, binding = RENDER_BINDING_NODES) readonly buffer Nodes { BvhNode nodes[]; };
layout(std430, binding = RENDER_BINDING_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
layout(std430, binding = RENDER_BINDING_MATERIAL_IDS) readonly buffer MaterialIds { uint material_ids[]; };
layout(std430, binding = RENDER_BINDING_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(std430, binding = RENDER_BINDING_COLOR) writeonly buffer Color { vec4 color[]; };
layout(std430, binding = RENDER_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(std430, binding = RENDER_BINDING_STATS) buffer Stats { TraceStats stats; };
layout(push_constant, std430) uniform Push { RenderPush push; };

#include "common.glsl"
#include "traverse.glsl"
#include "stats.glsl"
#include "shade.glsl"

Ray camera_ray(uint x, uint y) {
  float sx = (2.0 * (float(x) + 0.5) / float(push.width)) - 1.0;
  float sy = 1.0 - (2.0 * (float(y) + 0.5) / float(push.height));
  vec3 dir = push.forward.xyz + sx * push.right.xyz + sy * push.up.xyz;
  return Ray(vec4(push.origin.xyz, 0.0), vec4(dir, 1.0 / 0.0));
}

void main() {
  uint id = linear_invocation_id();
  bool in_range = id < push.width * push.height;
  TraversalResult r;
  if (in_range) {
    Ray ray = camera_ray(id % push.width, id / push.width);
    r = traverse(ray, push.node_count, false);
    vec3 c = push.background.rgb;
    if (r.hit.prim != HIT_NONE) {
      GpuTriangle tri = triangles[r.leaf_slot];
      vec3 n = facing_normal(tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, ray.dir_tmax.xyz);
      vec3 base = materials[material_ids[r.hit.prim]].base_color.rgb;
      c = shade_lambert(base, n, push.light_dir.xyz, push.light_dir.w);
    }
    color[id] = vec4(c, 1.0);
    hits[id] = r.hit;
  }
  record_traversal_stats(r, in_range);
}
