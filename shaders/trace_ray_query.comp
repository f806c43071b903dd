#version 460
// Traces a batch of rays through the Vulkan driver's acceleration structure
// (a TLAS of one instance over the scene's BLAS) with GL_EXT_ray_query, for
// comparison with our traversal: closest hit (t, primitive, barycentrics),
// or with TRACE_FLAG_ANY_HIT the first hit found. Opaque triangles, no face
// culling. One invocation per ray. Compiled always; the pipeline is created
// only on devices with ray query (host/gpu/driver_as_build.cpp).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_ray_query : require
#include "trace_push.h"
#include "ray.h"

layout(local_size_x = TRACE_WORKGROUP_SIZE) in;

layout(binding = RAY_QUERY_BINDING_TLAS) uniform accelerationStructureEXT tlas;
layout(std430, binding = RAY_QUERY_BINDING_RAYS) readonly buffer Rays { Ray rays[]; };
layout(std430, binding = RAY_QUERY_BINDING_HITS) writeonly buffer Hits { Hit hits[]; };
layout(push_constant, std430) uniform Push { TracePush push; };

#include "common.glsl"

void main() {
  uint id = linear_invocation_id();
  if (id >= push.ray_count) return;
  Ray r = rays[id];
  Hit h;
  h.t = uintBitsToFloat(0x7F800000u);  // +inf
  h.prim = HIT_NONE;
  h.u = 0.0;
  h.v = 0.0;
  bool valid = all_finite(r.origin_tmin.xyz) && all_finite(r.dir_tmax.xyz) && any(notEqual(r.dir_tmax.xyz, vec3(0.0))) &&
               r.origin_tmin.w >= 0.0 && r.dir_tmax.w >= r.origin_tmin.w;
  if (valid) {
    uint flags = gl_RayFlagsOpaqueEXT;
    if ((push.flags & TRACE_FLAG_ANY_HIT) != 0u) flags |= gl_RayFlagsTerminateOnFirstHitEXT;
    rayQueryEXT q;
    rayQueryInitializeEXT(q, tlas, flags, 0xFFu, r.origin_tmin.xyz, r.origin_tmin.w, r.dir_tmax.xyz, r.dir_tmax.w);
    while (rayQueryProceedEXT(q)) {
    }
    if (rayQueryGetIntersectionTypeEXT(q, true) == gl_RayQueryCommittedIntersectionTriangleEXT) {
      h.t = rayQueryGetIntersectionTEXT(q, true);
      h.prim = uint(rayQueryGetIntersectionPrimitiveIndexEXT(q, true));
      vec2 bary = rayQueryGetIntersectionBarycentricsEXT(q, true);
      h.u = bary.x;
      h.v = bary.y;
    }
  }
  hits[id] = h;
}
