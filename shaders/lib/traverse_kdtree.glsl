// Stack traversal of the k-d tree (structures.h, KdNode), front to back
// (the "recursive" ray traversal of Havran's thesis, 2000): at an inner
// node the ray's interval [t0, t1] is cut at the split plane's t; the near
// child is visited first, the far one pushed. A side is visited when the
// plane's t is within the slack of its interval, so rounding of t cannot
// skip a cell the ray enters. A ray parallel to the split takes the side of
// its origin, both when it lies in the plane. Leaves are tested over their
// interval (traverse_cells.glsl). Requires STRUCTURE_LO, STRUCTURE_HI (vec3:
// the root cell) and `nodes` (KdNode[]).
#ifndef VKRT_TRAVERSE_KDTREE_GLSL
#define VKRT_TRAVERSE_KDTREE_GLSL
#include "traverse_cells.glsl"

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  if (!traceable(ray, node_count)) return result;
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  TriangleRay wr = make_triangle_ray(origin, dir);
  float t0, t1;
  if (!clip_ray_to_box(sr, STRUCTURE_LO, STRUCTURE_HI, tmin, result.hit.t, t0, t1)) {
    result.hit.t = 1.0 / 0.0;
    return result;
  }
  float oscale = origin_scale(origin, dir, STRUCTURE_LO, STRUCTURE_HI);
  uint stack_node[KD_MAX_DEPTH];
  float stack_t0[KD_MAX_DEPTH], stack_t1[KD_MAX_DEPTH];
  uint sp = 0u;
  uint node = 0u;
  while (true) {
    result.nodes_visited++;
    KdNode n = nodes[node];
    uint axis = n.word & 3u;
    if (axis != KD_LEAF) {
      float split = uintBitsToFloat(n.value);
      uint lower = node + 1u, upper = n.word >> 2;
      bool near_visit, far_visit;
      uint near_child, far_child;
      float near_t1, far_t0;
      if (sr.parallel[axis]) {
        near_child = origin[axis] < split ? lower : upper;
        far_child = origin[axis] < split ? upper : lower;
        near_visit = true;
        far_visit = origin[axis] == split;  // in the plane: both sides
        near_t1 = t1;
        far_t0 = t0;
      } else {
        float ts = (split - origin[axis]) * sr.inv_dir[axis];
        float slack = cell_slack(t0, t1, oscale);
        near_child = dir[axis] > 0.0 ? lower : upper;
        far_child = dir[axis] > 0.0 ? upper : lower;
        near_visit = ts >= t0 - slack;
        far_visit = ts <= t1 + slack;
        near_t1 = clamp(ts, t0, t1);
        far_t0 = clamp(ts, t0, t1);
      }
      if (near_visit && far_visit) {
        if (sp == KD_MAX_DEPTH) {  // impossible by construction (depth <= KD_MAX_DEPTH)
          result.stack_overflow = true;
          break;
        }
        stack_node[sp] = far_child;
        stack_t0[sp] = far_t0;
        stack_t1[sp] = t1;
        sp++;
        node = near_child;
        t1 = near_t1;
      } else if (near_visit) {
        node = near_child;
      } else {
        node = far_child;
      }
      continue;
    }
    uint count = n.word >> 2;
    if (count != 0u)
      test_cell(wr, n.value, count, t0, t1, cell_slack(t0, t1, oscale), tmin, any_hit, alpha_seed, result.hit,
                result.leaf_slot, result.tris_tested);
    if (result.hit.prim != HIT_NONE && (any_hit || result.hit.t <= t1)) break;
    if (sp == 0u) break;
    sp--;
    node = stack_node[sp];
    t0 = stack_t0[sp];
    t1 = stack_t1[sp];
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
