// What the cell traversals (traverse_grid.glsl, traverse_octree.glsl,
// traverse_kdtree.glsl, traverse_kdropes.glsl) share: the ray's clip to a
// box (clip_ray_to_box, intersect.glsl), the slack that widens a cell's
// [t_enter, t_exit], and the cell test.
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
// The cell structures trace with the watertight test whatever TRI_TEST says
// (--tri-test is for the BVHs; robustness.md).
#ifdef VKRT_TRAVERSE_LEAF_GLSL
#error "traverse_cells.glsl picks the triangle test of traverse_leaf.glsl: include it first"
#endif
#define TRAVERSE_TRIANGLE_TEST intersect_triangle_watertight
#include "traverse_leaf.glsl"

const float CELL_SLACK = 1.52587890625e-05;  // 2^-16

// (max |origin| + max |scene box|) / max |direction|: the share of the
// slack that does not shrink with t.
float origin_scale(vec3 origin, vec3 dir, vec3 lo, vec3 hi) {
  vec3 o = abs(origin), d = abs(dir), b = max(abs(lo), abs(hi));
  return (max(max(o.x, o.y), o.z) + max(max(b.x, b.y), b.z)) / max(max(d.x, d.y), d.z);
}

float cell_slack(float t0, float t1, float oscale) { return (max(abs(t0), abs(t1)) + oscale) * CELL_SLACK; }

// The triangles [first, first + count) with t in [t0 - slack, t1 + slack]
// (and in [tmin, best.t]); ties at equal t to the lower primitive id.
void test_cell(TriangleRay wr, uint first, uint count, float t0, float t1, float slack, float tmin, bool any_hit,
               uint alpha_seed, inout Hit best, inout uint best_slot, inout uint tris_tested) {
  test_triangles(wr, first, count, max(tmin, t0 - slack), t1 + slack, any_hit, alpha_seed, best, best_slot,
                 tris_tested);
}

#endif
