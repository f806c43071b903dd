// Front-to-back traversal of the octree (structures.h, OctNode): at an
// inner node the ray's interval is cut at the three centre planes; each
// child the ray enters (per axis: the near half while t < t_centre, the far
// half after; a side visited when the plane's t is within the slack of the
// interval; a parallel axis by the origin, both halves when the ray lies in
// the centre plane) is pushed with its interval and cell, the latest
// entered first, so the nearest is taken next. Leaves are tested over their
// interval (traverse_cells.glsl). Requires STRUCTURE_LO, STRUCTURE_HI (vec3:
// the root cell) and `nodes` (OctNode[]).
#ifndef VKRT_TRAVERSE_OCTREE_GLSL
#define VKRT_TRAVERSE_OCTREE_GLSL
#include "traverse_cells.glsl"

// At most 8 children pushed per level, one of them taken at once.
const uint OCT_STACK_SIZE = 7u * OCTREE_MAX_DEPTH + 1u;

float octree_centre(float lo, float hi) {
  precise float sum = lo + hi;
  precise float mid = sum * 0.5;
  return mid;
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  if (!traceable(ray, node_count)) return result;
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  TriangleRay wr = make_triangle_ray(origin, dir);
  vec3 lo = STRUCTURE_LO, hi = STRUCTURE_HI;
  float t0, t1;
  if (!clip_ray_to_box(sr, lo, hi, tmin, result.hit.t, t0, t1)) {
    result.hit.t = 1.0 / 0.0;
    return result;
  }
  float oscale = origin_scale(origin, dir, lo, hi);
  uint stack_node[OCT_STACK_SIZE];
  vec2 stack_t[OCT_STACK_SIZE];
  vec3 stack_lo[OCT_STACK_SIZE], stack_hi[OCT_STACK_SIZE];
  uint sp = 0u;
  uint node = 0u;
  while (true) {
    result.nodes_visited++;
    OctNode n = nodes[node];
    if ((n.word & OCT_INTERNAL) != 0u) {
      uint base = n.word & ~OCT_INTERNAL;
      float slack = cell_slack(t0, t1, oscale);
      vec3 mid;
      // Per axis: which halves (bit 0 lower, bit 1 upper) and the interval of each.
      uvec3 halves;
      vec3 lower_t0, lower_t1, upper_t0, upper_t1;
      for (int a = 0; a < 3; ++a) {
        mid[a] = octree_centre(lo[a], hi[a]);
        if (sr.parallel[a]) {
          halves[a] = origin[a] < mid[a] ? 1u : (origin[a] > mid[a] ? 2u : 3u);
          lower_t0[a] = upper_t0[a] = t0;
          lower_t1[a] = upper_t1[a] = t1;
        } else {
          float ts = (mid[a] - origin[a]) * sr.inv_dir[a];
          float c = clamp(ts, t0, t1);
          bool near_visit = ts >= t0 - slack, far_visit = ts <= t1 + slack;
          bool up = dir[a] > 0.0;  // the near half is the lower one
          halves[a] = (near_visit ? (up ? 1u : 2u) : 0u) | (far_visit ? (up ? 2u : 1u) : 0u);
          lower_t0[a] = up ? t0 : c;
          lower_t1[a] = up ? c : t1;
          upper_t0[a] = up ? c : t0;
          upper_t1[a] = up ? t1 : c;
        }
      }
      // The children entered, sorted by entry (insertion sort of at most 8).
      uint child[8];
      vec2 ct[8];
      uint m = 0u;
      for (uint o = 0u; o < 8u; ++o) {
        bvec3 upper = bvec3((o & 1u) != 0u, (o & 2u) != 0u, (o & 4u) != 0u);
        if ((halves.x & (upper.x ? 2u : 1u)) == 0u || (halves.y & (upper.y ? 2u : 1u)) == 0u ||
            (halves.z & (upper.z ? 2u : 1u)) == 0u)
          continue;
        vec3 e0 = mix(lower_t0, upper_t0, upper), e1 = mix(lower_t1, upper_t1, upper);
        vec2 iv = vec2(max(max(e0.x, e0.y), e0.z), min(min(e1.x, e1.y), e1.z));
        if (iv.x > iv.y + slack) continue;  // the ray passes beside this child
        uint k = m++;
        while (k > 0u && ct[k - 1u].x < iv.x) {  // descending entry: the nearest ends on top
          child[k] = child[k - 1u];
          ct[k] = ct[k - 1u];
          k--;
        }
        child[k] = o;
        ct[k] = vec2(iv.x, max(iv.x, iv.y));
      }
      if (sp + m > OCT_STACK_SIZE) {  // impossible by construction (depth <= OCTREE_MAX_DEPTH)
        result.stack_overflow = true;
        break;
      }
      for (uint k = 0u; k < m; ++k) {
        bvec3 upper = bvec3((child[k] & 1u) != 0u, (child[k] & 2u) != 0u, (child[k] & 4u) != 0u);
        stack_node[sp] = base + child[k];
        stack_t[sp] = ct[k];
        stack_lo[sp] = mix(lo, mid, upper);
        stack_hi[sp] = mix(mid, hi, upper);
        sp++;
      }
    } else {
      if (n.word != 0u)
        test_cell(wr, n.value, n.word, t0, t1, cell_slack(t0, t1, oscale), tmin, any_hit, alpha_seed, result.hit,
                  result.leaf_slot, result.tris_tested);
      if (result.hit.prim != HIT_NONE && (any_hit || result.hit.t <= t1)) break;
    }
    if (sp == 0u) break;
    sp--;
    node = stack_node[sp];
    t0 = stack_t[sp].x;
    t1 = stack_t[sp].y;
    lo = stack_lo[sp];
    hi = stack_hi[sp];
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
