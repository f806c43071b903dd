#version 460
// Wavefront bookkeeping, one invocation. WF_QUEUE_PREPARE (after shading
// queue q): the dispatch sizes of the next ray queue (1 - q) and of the
// shadow queue from their counts, for the indirect dispatches that follow.
// WF_QUEUE_RESET (after the shadow rays are resolved): queue q and the
// shadow queue emptied for the next bounce to fill.
#extension GL_GOOGLE_include_directive : require
#include "wavefront.glsl"

void main() {
  if (linear_invocation_id() != 0u) return;
  if (push.mode == WF_QUEUE_PREPARE) {
    uint next = 1u - push.queue;
    queues.groups[next] = dispatch_groups(queues.ray_count[next]);
    queues.groups[WF_QUEUE_SHADOW] = dispatch_groups(min(queues.shadow_count, push.shadow_capacity));
  } else {
    queues.ray_count[push.queue] = 0u;
    queues.shadow_count = 0u;
  }
}
