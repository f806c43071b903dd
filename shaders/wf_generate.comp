#version 460
// Wavefront stage 1: camera rays. One invocation per path of the wave
// (wavefront.h): its sample point, reconstruction-filter offset and
// weight (the one part of its state not implicit at bounce 0), the
// camera ray through it (pinhole, or from a point of the thin lens) into
// ray queue 0. WF_GENERATE_AOV instead makes
// the tile's pixel-centre rays (the AOVs: depth, normal, primitive,
// albedo, nodes). Invocation 0 also sets queue 0's count and dispatch size
// and empties the others.
#extension GL_GOOGLE_include_directive : require
#include "wavefront.glsl"
#include "filter.h"

void main() {
  uint i = linear_invocation_id();
  const bool aov = push.mode == WF_GENERATE_AOV;
  const uint n = aov ? push.tile_pixels : push.tile_pixels * push.sample_count;
  if (i == 0u) {
    queues.ray_count[0] = n;
    queues.ray_count[1] = 0u;
    queues.shadow_count = 0u;
    queues.groups[0] = dispatch_groups(n);
  }
  if (i >= n) return;
  Ray ray;
  uint seed;
  if (aov) {
    uvec2 pixel = pixel_of(push.tile_first + i);
    ray = camera_ray(vec2(pixel) + 0.5);
    seed = sample_seed(pixel, 0xFFFFFFFFu);
  } else {
    uvec2 pixel = pixel_of(push.tile_first + i / push.sample_count);
    uint k = push.sample_begin + i % push.sample_count;
    vec2 offset = filter_offset(params.filter_kind, sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, 0u));
    // The rest of the state is implicit at bounce 0 (wavefront.h PathState).
    paths[i].radiance = vec4(0.0, 0.0, 0.0, filter_weight(params.filter_kind, offset));
    vec2 lens = params.right.w > 0.0 ? sample_point(params.sampler_kind, params.seed, pixel, k, params.spp, RENDER_DIM_LENS)
                                     : vec2(0.0);
    ray = camera_ray_lens(vec2(pixel) + 0.5 + offset, lens);
    // The shaded view's camera ray is bounce 0's BSDF ray; the inspection
    // views trace the camera ray with the sample's own seed.
    seed = sample_seed(pixel, k);
    if (params.view_mode == VIEW_SHADED) seed = ray_seed(seed, 0u, 0u);
  }
  rays[queue_base(0u) + i] = ray;  // at bounce 0 a ray's path is its index: no ray_paths entry
  if (push.seeds != 0u) ray_seeds[queue_base(0u) + i] = seed;
}
