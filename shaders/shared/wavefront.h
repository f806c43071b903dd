// The wavefront renderer's state in device memory (docs/architecture.md,
// "A frame"): paths, ray queues, shadow rays and the queue counters its
// stages share (wf_generate.comp, the trace kernels, wf_shade.comp,
// wf_resolve.comp, wf_accumulate.comp, wf_queue.comp). std430.
//
// A wave renders samples [sample_begin, + sample_count) of the pixels
// [tile_first, + tile_pixels): path p (0 <= p < tile_pixels x
// sample_count) is sample sample_begin + p % sample_count of pixel
// tile_first + p / sample_count. At most `capacity` paths are in flight
// (RenderPass's paths in flight, WAVEFRONT_DEFAULT_PATHS), whatever the
// image size; a larger tile is rendered in several waves.
//
// The stages of one bounce: the trace kernel finds the closest hits of
// ray queue q; wf_shade shades them, appends each continuing path's next
// ray to queue 1 - q and its shadow rays to the shadow queue; wf_queue
// turns the counts into dispatch sizes; the trace kernel traces the
// shadow rays (any hit); wf_resolve adds the unoccluded ones' light to
// their paths; wf_queue resets the queues read. Paths that end append
// nothing, so later bounces dispatch only live paths (compaction by
// atomics: subgroup-aggregated atomicAdd on the queue counters; queue
// order varies from run to run, results do not: each path is computed
// from its own state, and wf_accumulate sums a pixel's samples in sample
// order).
#ifndef VKRT_WAVEFRONT_H
#define VKRT_WAVEFRONT_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// Paths in flight by default (2^18: about 120 MiB of queues; docs/rendering.md).
VKRT_CONST(uint, WAVEFRONT_DEFAULT_PATHS, 262144u);
// Shadow-queue slots per path in flight: a wave holds at most
// capacity x WAVEFRONT_SHADOW_SLOTS / (the most shadow rays a path adds
// per bounce) paths.
VKRT_CONST(uint, WAVEFRONT_SHADOW_SLOTS, 4u);
VKRT_CONST(uint, WAVEFRONT_WORKGROUP_SIZE, 64u);

// Bindings of every wavefront stage (one descriptor-set layout).
VKRT_CONST(uint, WF_BINDING_PARAMS, 0u);       // RenderParams
VKRT_CONST(uint, WF_BINDING_TRIANGLES, 1u);    // the structure's triangles (leaf order), when not by address
VKRT_CONST(uint, WF_BINDING_MATERIAL_IDS, 2u);
VKRT_CONST(uint, WF_BINDING_MATERIALS, 3u);
VKRT_CONST(uint, WF_BINDING_NORMALS, 4u);      // vec4 x 3 per primitive
VKRT_CONST(uint, WF_BINDING_TANGENTS, 5u);     // vec4 x 3 per primitive
VKRT_CONST(uint, WF_BINDING_TEXCOORDS, 6u);    // vec4 (uv0, uv1) x 3 per primitive
VKRT_CONST(uint, WF_BINDING_COLORS, 7u);       // vec4 x 3 per primitive
VKRT_CONST(uint, WF_BINDING_TEXTURES, 8u);     // GpuTexture[]
VKRT_CONST(uint, WF_BINDING_TEXELS, 9u);       // uint[] packed RGBA8
VKRT_CONST(uint, WF_BINDING_LIGHTS, 10u);      // GpuLight[]
VKRT_CONST(uint, WF_BINDING_EMITTERS, 11u);    // GpuTriangle[]: the emissive triangles
VKRT_CONST(uint, WF_BINDING_EMITTER_TABLE, 12u);  // LightAliasEntry[]
VKRT_CONST(uint, WF_BINDING_ENV_TEXELS, 13u);  // vec4[]
VKRT_CONST(uint, WF_BINDING_ENV_MARGINAL, 14u);     // float[]
VKRT_CONST(uint, WF_BINDING_ENV_CONDITIONAL, 15u);  // float[]
VKRT_CONST(uint, WF_BINDING_PATHS, 16u);       // PathState[capacity]
VKRT_CONST(uint, WF_BINDING_RAYS, 17u);        // Ray[2 capacity + shadow capacity]: queue 0, queue 1, shadow queue
VKRT_CONST(uint, WF_BINDING_RAY_SEEDS, 18u);   // uint[] beside the rays: each ray's alpha seed
VKRT_CONST(uint, WF_BINDING_RAY_PATHS, 19u);   // uint[2 capacity]: the path of each queued ray (after bounce 0)
VKRT_CONST(uint, WF_BINDING_HITS, 20u);        // Hit[max(capacity, shadow capacity)]: the last trace's
VKRT_CONST(uint, WF_BINDING_HIT_INFO, 21u);    // TraceHitInfo[capacity]: the closest hits' slots and counters
VKRT_CONST(uint, WF_BINDING_SHADOW_LIGHT, 22u);   // vec4[shadow capacity]: rgb what an unoccluded shadow ray adds
VKRT_CONST(uint, WF_BINDING_SHADOW_INDEX, 23u);   // uint[shadow capacity]: path p's j-th shadow ray, at p x stride + j
VKRT_CONST(uint, WF_BINDING_QUEUES, 24u);      // WavefrontQueues
VKRT_CONST(uint, WF_BINDING_AOV_RECORDS, 25u);  // AovPixel[capacity]: the pixel-centre rays' AOVs, by tile pixel
VKRT_CONST(uint, WF_BINDING_STATS, 26u);       // RenderStats
VKRT_CONST(uint, WF_BINDING_ACCUM, 27u);       // image rgba32f: rgb = sum of w x value, a = sum of w
VKRT_CONST(uint, WF_BINDING_AOV_HIT, 28u);     // image rgba32ui: depth bits, prim, u bits, v bits
VKRT_CONST(uint, WF_BINDING_AOV_NORMAL, 29u);  // image rgba32ui: normal xyz bits, nodes visited
VKRT_CONST(uint, WF_BINDING_AOV_ALBEDO, 30u);  // image rgba32f: base colour of the centre hit
VKRT_CONST(uint, WF_BINDING_INSTANCE_SHADING, 31u);  // GpuInstanceShading[] (RENDER_FEATURE_INSTANCES)
VKRT_CONST(uint, WF_BINDINGS, 32u);

// Ray queues: queue q's rays are rays[q x capacity + i]; the shadow
// queue's rays[2 x capacity + i]. queue_counts (WavefrontQueues as
// uint[]) index: the trace kernels' count_index.
VKRT_CONST(uint, WF_QUEUE_SHADOW, 2u);

// wf_generate's and wf_queue's modes (WavefrontPush::mode).
VKRT_CONST(uint, WF_GENERATE_CAMERA, 0u);  // the wave's camera samples into queue 0 (wf_shade: camera paths)
VKRT_CONST(uint, WF_GENERATE_AOV, 1u);     // the tile's pixel-centre rays (AOVs) into queue 0 (wf_shade: their records)
VKRT_CONST(uint, WF_QUEUE_PREPARE, 0u);    // after shading: dispatch sizes of queue 1 - q and the shadow queue
VKRT_CONST(uint, WF_QUEUE_RESET, 1u);      // after resolving: queue q and the shadow queue emptied

// A path's state between its bounces. Its pixel and sample follow from its
// index (a wave's path p: sample sample_begin + p % sample_count of pixel
// tile_first + p / sample_count), its bounce from the dispatch
// (WavefrontPush::depth): neither is stored. wf_generate writes only the
// camera sample's filter weight; a path at bounce 0 has no radiance yet,
// throughput 1, no BSDF pdf and a cone of width 0, so wf_shade reads no
// more than that weight there.
struct PathState {
  vec4 radiance;  // rgb: gathered so far (the inspection views: their value); w: the camera sample's filter weight
  vec4 beta;      // rgb: the path throughput; w: the pdf of the BSDF sample that made the current ray
  float cone;     // the ray cone's width at the current ray's origin
  uint shadow_count;  // shadow rays the last shading added (WF_BINDING_SHADOW_INDEX)
  uint pad0;
  uint pad1;
};

struct WavefrontQueues {
  uint ray_count[2];   // rays in queue 0 and 1
  uint shadow_count;   // shadow rays of the bounce
  uint dropped;        // shadow rays that found the queue full (0 by construction: the wave is sized for them)
  uvec4 groups[3];     // VkDispatchIndirectCommand (x, y, z) for queue 0, queue 1 and the shadow queue
};

// What changes per dispatch (push constants of every wavefront stage).
struct WavefrontPush {
  uint tile_first;     // first pixel (row-major image index) of the wave
  uint tile_pixels;    // its pixels
  uint sample_begin;   // first sample index of the wave
  uint sample_count;   // samples per pixel in the wave
  uint capacity;       // paths the queues hold (the ray queues' size)
  uint shadow_capacity;  // the shadow queue's size
  uint shadow_stride;  // shadow-index slots per path: the most shadow rays a path adds per bounce
  uint queue;          // the ray queue read (0 or 1)
  uint mode;           // WF_GENERATE_* or WF_QUEUE_*
  uint max_groups_x;   // wf_queue: maxComputeWorkGroupCount[0]
  uint aov;            // wf_accumulate: 1 to write the AOV images of the tile
  uint depth;          // wf_shade, wf_resolve: the bounce of queue q's rays (at 0 a ray's path is its index)
  uint seeds;          // 1: the rays' alpha seeds are written (the trace kernels' alpha test reads them)
  uint pad0;
  uint pad1;
  uint pad2;
};

VKRT_NAMESPACE_END
#endif
