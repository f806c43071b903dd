// What every wavefront stage declares (wavefront.h): the push constants,
// the render parameters, the path and queue buffers, the counters, and the
// helpers several stages use. The scene's shading buffers are wf_shade's;
// the target images wf_accumulate's.
#ifndef VKRT_WAVEFRONT_GLSL
#define VKRT_WAVEFRONT_GLSL
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "render_push.h"
#include "wavefront.h"
#include "trace_push.h"
#include "ray.h"
#include "triangle.h"
#include "camera.h"
#include "sampling.h"

layout(local_size_x = WAVEFRONT_WORKGROUP_SIZE) in;
layout(push_constant, std430) uniform Push { WavefrontPush push; };
layout(std430, binding = WF_BINDING_PARAMS) readonly buffer Params { RenderParams params; };
layout(std430, binding = WF_BINDING_PATHS) buffer Paths { PathState paths[]; };
layout(std430, binding = WF_BINDING_RAYS) buffer Rays { Ray rays[]; };
layout(std430, binding = WF_BINDING_RAY_SEEDS) buffer RaySeeds { uint ray_seeds[]; };
layout(std430, binding = WF_BINDING_RAY_PATHS) buffer RayPaths { uint ray_paths[]; };
layout(std430, binding = WF_BINDING_HITS) readonly buffer Hits { Hit hits[]; };
layout(std430, binding = WF_BINDING_HIT_INFO) readonly buffer HitInfos { TraceHitInfo hit_info[]; };
layout(std430, binding = WF_BINDING_SHADOW_LIGHT) buffer ShadowLight { vec4 shadow_light[]; };
layout(std430, binding = WF_BINDING_SHADOW_INDEX) buffer ShadowIndex { uint shadow_index[]; };
layout(std430, binding = WF_BINDING_QUEUES) buffer Queues { WavefrontQueues queues; };
layout(std430, binding = WF_BINDING_AOV_RECORDS) buffer AovRecords { AovPixel aov_records[]; };
layout(std430, binding = WF_BINDING_STATS) buffer Stats { RenderStats stats; };

#include "common.glsl"
#include "atomic_add64.glsl"

// The first slot of ray queue q (0, 1) or of the shadow queue (2) in `rays`.
uint queue_base(uint q) { return q * push.capacity; }

uvec2 pixel_of(uint index) { return uvec2(index % params.width, index / params.width); }

// A hash of the pixel and the sample: the seed of a camera sample's rays'
// stochastic alpha (each ray of the sample mixes in its own role).
uint sample_seed(uvec2 pixel, uint k) { return hash_u32(hash_u32(pixel.x + 0x9E3779B9u * pixel.y) ^ k * 0x85EBCA77u); }

// The alpha seed of a path's ray: its bounce and role (0 the BSDF ray, 1
// the default light, 2 an emissive triangle, 4 the environment, 8 + j the
// j-th AO ray, 16 + i the i-th punctual light).
uint ray_seed(uint seed, uint depth, uint role) { return hash_u32(seed ^ (depth * 0x27d4eb2du + role * 0x165667b1u)); }

Ray camera_ray(vec2 pos) {
  vec3 dir = camera_direction(params.forward.xyz, params.right.xyz, params.up.xyz, params.width, params.height, pos);
  return Ray(vec4(params.origin.xyz, 0.0), vec4(dir, 1.0 / 0.0));
}

// The camera ray through pos from the lens point of u (camera.h); the
// pinhole ray without a lens (right.w = 0).
Ray camera_ray_lens(vec2 pos, vec2 u) {
  Ray ray = camera_ray(pos);
  if (params.right.w > 0.0) {
    vec3 offset = lens_offset(params.right.xyz, params.right.w, params.up.xyz, params.up.w, u);
    ray.origin_tmin.xyz = params.origin.xyz + offset;
    ray.dir_tmax.xyz = lens_direction(ray.dir_tmax.xyz, offset, params.focus_distance);
  }
  return ray;
}

// A VkDispatchIndirectCommand for n invocations, split over x and y within
// maxComputeWorkGroupCount[0] as ComputePipeline::dispatch splits
// (linear_invocation_id() reads it back).
uvec4 dispatch_groups(uint n) {
  uint groups = (n + WAVEFRONT_WORKGROUP_SIZE - 1u) / WAVEFRONT_WORKGROUP_SIZE;
  if (groups <= push.max_groups_x) return uvec4(groups, 1u, 1u, 0u);
  uint y = (groups + push.max_groups_x - 1u) / push.max_groups_x;
  return uvec4((groups + y - 1u) / y, y, 1u, 0u);
}

#endif
