// Stackless traversal of the k-d tree with ropes (Popov, Günther, Seidel,
// Slusallek, "Stackless KD-Tree Traversal for High Performance GPU Ray
// Tracing", EG 2007): from the node reached, down to the leaf the ray is in
// at its current t (the side of each split the ray is on just after t: the
// near side while t < t_split; a ray parallel to the split by its origin);
// the leaf tested over [t, t_exit] (traverse_cells.glsl); then along the
// rope of the face it leaves by, until the ray leaves the scene or a hit
// lies in the current leaf. Below a rope's node, a split on the face's axis
// goes to the child next to the face (never by the rounding of t). Rounding
// at a corner (two faces left at about the same t) may take either
// neighbour; a hit there is within the slack of both. A ray that makes no progress for KD_ROPE_STALL_LIMIT leaves in a
// row stops and is counted as an overflow (none is expected). Requires
// STRUCTURE_LO, STRUCTURE_HI and `nodes` (KdRopeNode[]).
#ifndef VKRT_TRAVERSE_KDROPES_GLSL
#define VKRT_TRAVERSE_KDROPES_GLSL
#include "traverse_cells.glsl"

const uint KD_ROPE_STALL_LIMIT = 1024u;

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  if (!traceable(ray, node_count)) return result;
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  TriangleRay wr = make_triangle_ray(origin, dir);
  float t_enter, t_end;
  if (!clip_ray_to_box(sr, STRUCTURE_LO, STRUCTURE_HI, tmin, result.hit.t, t_enter, t_end)) {
    result.hit.t = 1.0 / 0.0;
    return result;
  }
  float oscale = origin_scale(origin, dir, STRUCTURE_LO, STRUCTURE_HI);
  // The axis of the face the ray has just crossed (the scene box's on entry,
  // then each rope's): a split on it is passed to the child next to that
  // face, whatever the rounding of its t (a leaf thinner than the rounding,
  // e.g. around a planar triangle, is not skipped).
  int face_axis = -1;
  if (t_enter > tmin) {
    vec3 ta = (STRUCTURE_LO - origin) * sr.inv_dir, tb = (STRUCTURE_HI - origin) * sr.inv_dir;
    vec3 tn = mix(min(ta, tb), vec3(-INF), sr.parallel);
    face_axis = (tn.x >= tn.y && tn.x >= tn.z) ? 0 : (tn.y >= tn.z ? 1 : 2);
  }
  uint node = 0u;
  float t = t_enter;
  uint stalled = 0u;
  while (true) {
    KdRopeNode n = nodes[node];
    result.nodes_visited++;
    while ((n.node.x & 3u) != KD_LEAF) {
      uint axis = n.node.x & 3u;
      float split = uintBitsToFloat(n.node.y);
      uint lower = node + 1u, upper = n.node.x >> 2;
      bool go_lower;
      if (int(axis) == face_axis) {
        go_lower = dir[axis] > 0.0;  // the near child: next to the face
      } else if (sr.parallel[axis]) {
        go_lower = origin[axis] < split;
      } else {
        float ts = (split - origin[axis]) * sr.inv_dir[axis];
        bool near_side = t < ts;
        go_lower = near_side == (dir[axis] > 0.0);
      }
      node = go_lower ? lower : upper;
      n = nodes[node];
      result.nodes_visited++;
    }
    // The leaf's exit: the nearest of the three far planes.
    vec3 far_plane = mix(n.lo.xyz, n.hi.xyz, greaterThan(dir, vec3(0.0)));
    vec3 t_far = mix((far_plane - origin) * sr.inv_dir, vec3(INF), sr.parallel);
    float t_exit = max(t, min(min(t_far.x, t_far.y), min(t_far.z, t_end)));
    uint count = n.node.x >> 2;
    if (count != 0u)
      test_cell(wr, n.node.y, count, t, t_exit, cell_slack(t, t_exit, oscale), tmin, any_hit, alpha_seed, result.hit,
                result.leaf_slot, result.tris_tested);
    if (result.hit.prim != HIT_NONE && (any_hit || result.hit.t <= t_exit)) break;
    if (t_exit >= t_end) break;
    int axis = (t_far.x <= t_far.y && t_far.x <= t_far.z) ? 0 : (t_far.y <= t_far.z ? 1 : 2);
    uint face = uint(2 * axis) + (dir[axis] > 0.0 ? 1u : 0u);
    uint rope = face < 4u ? n.ropes[face] : (face == 4u ? n.node.z : n.node.w);
    if (rope == KD_ROPE_NONE) break;
    stalled = t_exit > t ? 0u : stalled + 1u;
    if (stalled == KD_ROPE_STALL_LIMIT) {
      result.stack_overflow = true;
      break;
    }
    node = rope;
    t = t_exit;
    face_axis = axis;
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
