#version 460
// Wavefront stage 5: next-event estimation's verdicts. One invocation per
// path shaded this bounce (ray queue q): the light of each of its shadow
// rays that reached its light (no hit within its range) is added to the
// path's radiance, in the order wf_shade made them, so that the sum does
// not depend on where the rays landed in the shadow queue.
#extension GL_GOOGLE_include_directive : require
#include "wavefront.glsl"

void main() {
  uint i = linear_invocation_id();
  if (i >= queues.ray_count[push.queue]) return;
  uint path = push.depth == 0u ? i : ray_paths[queue_base(push.queue) + i];
  uint count = paths[path].shadow_count;
  if (count == 0u) return;
  vec3 radiance = paths[path].radiance.rgb;
  for (uint j = 0u; j < count; ++j) {
    uint r = shadow_index[path * push.shadow_stride + j];
    if (hits[r].prim == HIT_NONE) radiance += shadow_light[r].rgb;
  }
  paths[path].radiance.rgb = radiance;
}
