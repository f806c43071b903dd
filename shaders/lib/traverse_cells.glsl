// What the cell traversals (traverse_grid.glsl, traverse_octree.glsl,
// traverse_kdtree.glsl, traverse_kdropes.glsl) share: the ray's clip to a
// box, the slack that widens a cell's [t_enter, t_exit], and the cell test.
//
// A hit counts for a cell only when its t lies within the cell's interval
// (no mailboxes needed: a triangle in several cells is found in the one the
// hit lies in), widened by the slack, so that a hit exactly on a face (or
// off it by the rounding of t) is found in both neighbours, never in
// neither. A traversal stops after a cell whose exit is at or beyond the
// closest hit so far. The slack covers the float error of t: a few ulps of
// the cell's t and of (|origin| + |scene|) / |direction| (the watertight
// test rounds the vertices translated to the origin, and a large triangle's
// edge functions cancel at the scale of its vertices, not of its hit), with
// a wide margin (2^-16).
#ifndef VKRT_TRAVERSE_CELLS_GLSL
#define VKRT_TRAVERSE_CELLS_GLSL
#include "traverse_leaf.glsl"

const float CELL_SLACK = 1.52587890625e-05;  // 2^-16

// (max |origin| + max |scene box|) / max |direction|: the share of the
// slack that does not shrink with t.
float origin_scale(vec3 origin, vec3 dir, vec3 lo, vec3 hi) {
  vec3 o = abs(origin), d = abs(dir), b = max(abs(lo), abs(hi));
  return (max(max(o.x, o.y), o.z) + max(max(b.x, b.y), b.z)) / max(max(d.x, d.y), d.z);
}

float cell_slack(float t0, float t1, float oscale) { return (max(abs(t0), abs(t1)) + oscale) * CELL_SLACK; }

// The robust slab test (intersect.glsl) returning both ends: [t0, t1] of the
// ray within [tmin, tmax] inside the closed box, t1 widened as there.
bool clip_ray_to_box(SlabRay r, vec3 lo, vec3 hi, float tmin, float tmax, out float t0, out float t1) {
  vec3 a = (lo - r.origin) * r.inv_dir;
  vec3 b = (hi - r.origin) * r.inv_dir;
  bvec3 inside = bvec3(uvec3(greaterThanEqual(r.origin, lo)) & uvec3(lessThanEqual(r.origin, hi)));
  vec3 tn = mix(min(a, b), mix(vec3(INF), vec3(-INF), inside), r.parallel);
  vec3 tf = mix(max(a, b), mix(vec3(-INF), vec3(INF), inside), r.parallel);
  t0 = max(max(tn.x, tn.y), max(tn.z, tmin));
  t1 = min(min(tf.x, tf.y), min(tf.z, tmax));
  t1 *= t1 >= 0.0 ? ROBUST_FAR_SCALE : ROBUST_FAR_SCALE_NEGATIVE;
  return t0 <= t1;
}

// The triangles [first, first + count) with t in [t0 - slack, t1 + slack]
// (and in [tmin, best.t]); ties at equal t to the lower primitive id.
void test_cell(TriangleRay wr, uint first, uint count, float t0, float t1, float slack, float tmin, bool any_hit,
               uint alpha_seed, inout Hit best, inout uint best_slot, inout uint tris_tested) {
  float lo = max(tmin, t0 - slack);
  float hi = t1 + slack;
  for (uint i = first; i < first + count; ++i) {
    GpuTriangle tri = triangles[i];
    float t, u, v;
    tris_tested++;
    if (!intersect_triangle_watertight(wr, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, lo, min(best.t, hi), t, u, v)) continue;
    uint prim = floatBitsToUint(tri.v0.w);
#ifdef TRAVERSE_ALPHA_TEST
    if (TRAVERSE_ALPHA_TEST && !traversal_accepts(i, prim, u, v, alpha_seed)) continue;
#endif
    if (t < best.t || prim < best.prim) {
      best_slot = i;
      best.t = t;
      best.prim = prim;
      best.u = u;
      best.v = v;
      if (any_hit) return;
    }
  }
}

#endif
