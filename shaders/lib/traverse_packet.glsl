// Subgroup-packet traversal of the binary BVH (bvh_node.h) for coherent
// rays: the lanes of a subgroup walk one path together, as an Embree packet
// does. Every lane tests the current node's two child boxes against its own
// ray (and its own closest hit so far); the subgroup descends into a child
// when any lane hit it, nearer child first by the lanes' vote, and keeps one
// stack for all of them. Node indices are uniform across the subgroup, so a
// node is fetched once per subgroup rather than once per lane, and no lane
// idles in a loop iteration the others need (the cost: a lane also visits
// nodes only its neighbours hit, and tests nothing there).
//
// Exact as traverse.glsl: a lane tests the triangles of every leaf whose box
// its ray hits within its current range (and, below a box it missed that a
// neighbour hit, of leaves it hits there), with the same watertight test and
// tie rule, so it finds the same closest hit up to a tie (a triangle at the
// same t that its own path would have culled) and any-hit rays are occluded
// where they are in traverse.glsl. Must be called from
// uniform control flow by every lane of the subgroup (`lane_active` false for
// lanes without a ray). Requires `nodes` and `triangles` as traverse.glsl.
#ifndef VKRT_TRAVERSE_PACKET_GLSL
#define VKRT_TRAVERSE_PACKET_GLSL
#extension GL_KHR_shader_subgroup_vote : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "bvh_node.h"
#include "traverse_leaf.glsl"

TraversalResult traverse_packet(Ray ray, uint node_count, bool any_hit, bool lane_active) {
  TraversalResult result = empty_traversal_result();

  vec3 origin = ray.origin_tmin.xyz;
  vec3 dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  const bool has_ray = lane_active;
  lane_active = lane_active && traceable(ray, node_count);  // NaN/inf rays and empty scenes take no part (they miss)
  result.hit.t = lane_active ? ray.dir_tmax.w : 0.0;
  SlabRay sr = make_slab_ray(lane_active ? origin : vec3(0.0), lane_active ? dir : vec3(1.0));
  bool has_parallel = any(sr.parallel);
  TriangleRay wr = make_triangle_ray(lane_active ? origin : vec3(0.0), lane_active ? dir : vec3(1.0));

  uint stack[TRAVERSAL_STACK_SIZE];  // the same in every lane
  uint sp = 0u;
  uint node = 0u;
  bool overflow = false;
  while (subgroupAny(lane_active)) {
    if (lane_active) result.nodes_visited++;
    BvhNode n = nodes[node];
    float tnear0, tnear1;
    bool valid0 = n.child[0].count != 0u || n.child[0].ref != BVH_EMPTY;
    bool valid1 = n.child[1].count != 0u || n.child[1].ref != BVH_EMPTY;
    bool hit0 = lane_active && valid0 && intersect_box(sr, has_parallel, n.child[0].lo, n.child[0].hi, tmin, result.hit.t, tnear0);
    bool hit1 = lane_active && valid1 && intersect_box(sr, has_parallel, n.child[1].lo, n.child[1].hi, tmin, result.hit.t, tnear1);
    if (hit0 && n.child[0].count != 0u) {
      test_leaf(wr, n.child[0].ref, n.child[0].count, tmin, any_hit, 0u, result.hit, result.leaf_slot,
                result.tris_tested);
      if (any_hit && result.hit.prim != HIT_NONE) lane_active = false;
    }
    if (hit1 && n.child[1].count != 0u && lane_active) {
      test_leaf(wr, n.child[1].ref, n.child[1].count, tmin, any_hit, 0u, result.hit, result.leaf_slot,
                result.tris_tested);
      if (any_hit && result.hit.prim != HIT_NONE) lane_active = false;
    }
    bool go0 = subgroupAny(lane_active && hit0 && n.child[0].count == 0u);
    bool go1 = subgroupAny(lane_active && hit1 && n.child[1].count == 0u);
    if (go0 && go1) {
      // Nearer first by vote of the lanes that hit both (ties: child 0).
      bool both = lane_active && hit0 && hit1;
      uint votes0 = subgroupAdd(both && tnear0 <= tnear1 ? 1u : 0u);
      uint votes = subgroupAdd(both ? 1u : 0u);
      bool first0 = 2u * votes0 >= votes;
      if (sp == TRAVERSAL_STACK_SIZE) {  // impossible by construction (depth <= BVH_MAX_DEPTH)
        overflow = true;
        break;
      }
      stack[sp++] = first0 ? n.child[1].ref : n.child[0].ref;
      node = first0 ? n.child[0].ref : n.child[1].ref;
    } else if (go0) {
      node = n.child[0].ref;
    } else if (go1) {
      node = n.child[1].ref;
    } else {
      if (sp == 0u) break;
      node = stack[--sp];
    }
  }
  result.stack_overflow = overflow && has_ray;
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
