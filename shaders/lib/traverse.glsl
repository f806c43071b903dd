// Stack traversal of the binary BVH (shaders/shared/bvh_node.h), nearest
// child first, closest hit or any hit. Requires, before inclusion:
//   buffer arrays `nodes` (BvhNode[]) and `triangles` (GpuTriangle[]).
// Optionally TRAVERSE_TRACK_DEPTH, a bool constant (a specialization
// constant in trace.comp): when true, hit_depth is the depth of the node
// whose leaf child gave the closest hit (root = 1; BvhMetrics::max_depth
// also counts the leaf level, so the largest value is max_depth - 1); any-hit
// traversals leave it 0. When false (the default) that bookkeeping compiles away.
#ifndef VKRT_TRAVERSE_GLSL
#define VKRT_TRAVERSE_GLSL
#include "bvh_node.h"
#include "traverse_leaf.glsl"

// `alpha_seed`: for stochastic transparency (TRAVERSE_ALPHA_TEST), a hash of
// the pixel, the sample and the ray's role.
// traverse_from: from node `root` (the two-level walk's bottom levels,
// traverse_two_level.glsl, start at their mesh's root); traverse: node 0.
TraversalResult traverse_from(Ray ray, uint root, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();

  vec3 origin = ray.origin_tmin.xyz;
  vec3 dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  if (!traceable(ray, node_count)) return result;  // NaN/inf rays and empty scenes miss at once
  result.hit.t = ray.dir_tmax.w;  // the current upper bound; reset to inf on a miss
  SlabRay sr = make_slab_ray(origin, dir);
  bool has_parallel = any(sr.parallel);
  TriangleRay wr = make_triangle_ray(origin, dir);

  uint stack[TRAVERSAL_STACK_SIZE];
  uint depth_stack[TRAVERSAL_STACK_SIZE];  // TRAVERSE_TRACK_DEPTH only
  uint sp = 0u;
  uint node = root;
  uint depth = 1u;
  while (true) {
    uint slot_before = result.leaf_slot;
    float t_before = result.hit.t;
    result.nodes_visited++;
    BvhNode n = nodes[node];
    float tnear0, tnear1;
    bool hit0, hit1;
    enter_children(sr, has_parallel, n, tmin, result.hit.t, hit0, hit1, tnear0, tnear1);

    // Leaves are intersected at once; internal children are visited nearest first.
    if (hit0 && n.child[0].count != 0u) {
      test_leaf(wr, n.child[0].ref, n.child[0].count, tmin, any_hit, alpha_seed, result.hit, result.leaf_slot,
                result.tris_tested);
      hit0 = false;
      if (any_hit && result.hit.prim != HIT_NONE) break;
    }
    if (hit1 && n.child[1].count != 0u) {
      test_leaf(wr, n.child[1].ref, n.child[1].count, tmin, any_hit, alpha_seed, result.hit, result.leaf_slot,
                result.tris_tested);
      hit1 = false;
      if (any_hit && result.hit.prim != HIT_NONE) break;
    }
    if (TRAVERSE_TRACK_DEPTH && (result.leaf_slot != slot_before || result.hit.t != t_before)) result.hit_depth = depth;
    if (hit0 && hit1) {
      uint near_child = tnear0 <= tnear1 ? n.child[0].ref : n.child[1].ref;
      uint far_child = tnear0 <= tnear1 ? n.child[1].ref : n.child[0].ref;
      if (sp == TRAVERSAL_STACK_SIZE) {  // impossible by construction (depth <= BVH_MAX_DEPTH)
        result.stack_overflow = true;
        break;
      }
      if (TRAVERSE_TRACK_DEPTH) depth_stack[sp] = depth + 1u;
      stack[sp++] = far_child;
      node = near_child;
      depth++;
    } else if (hit0) {
      node = n.child[0].ref;
      depth++;
    } else if (hit1) {
      node = n.child[1].ref;
      depth++;
    } else {
      if (sp == 0u) break;
      node = stack[--sp];
      if (TRAVERSE_TRACK_DEPTH) depth = depth_stack[sp];
    }
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  return traverse_from(ray, 0u, node_count, any_hit, alpha_seed);
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit) { return traverse(ray, node_count, any_hit, 0u); }

#endif
