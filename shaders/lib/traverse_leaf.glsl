// What both traversals (traverse.glsl, traverse_wide.glsl) share: their
// options (documented in traverse.glsl), the result and the leaf test.
#ifndef VKRT_TRAVERSE_LEAF_GLSL
#define VKRT_TRAVERSE_LEAF_GLSL
#ifndef TRAVERSE_TRACK_DEPTH
#define TRAVERSE_TRACK_DEPTH false
#endif
// Optionally TRAVERSE_ALPHA_TEST, a bool constant: when true, a triangle the
// ray hits counts only if traversal_accepts(slot, prim, u, v, seed) (defined
// by the including shader after its bindings) says so: alpha-masked and
// stochastically transparent surfaces, for closest and any hit alike.
// Optionally TRAVERSE_TRIANGLE_TEST, the name of the ray/triangle test
// (intersect.glsl): intersect_triangle, the one TRI_TEST selects, unless
// the including shader names another.
#ifndef TRAVERSE_TRIANGLE_TEST
#define TRAVERSE_TRIANGLE_TEST intersect_triangle
#endif
#ifdef TRAVERSE_ALPHA_TEST
bool traversal_accepts(uint slot, uint prim, float u, float v, uint seed);
#endif
// What turns a triangle's id into its flattened primitive id: 0 in one
// level; the two-level walk sets each instance's prim_offset before it
// walks the instance's mesh (traverse_two_level.glsl), so that the alpha
// test's stochastic choice (alpha_random of the flattened id) is the one
// the flattened scene makes.
uint g_prim_offset = 0u;
#include "bvh_node.h"
#include "intersect.glsl"
#include "ray.h"

struct TraversalResult {
  Hit hit;
  uint leaf_slot;  // index of the hit triangle in `triangles` (leaf order)
  uint nodes_visited;
  uint tris_tested;
  uint hit_depth;  // TRAVERSE_TRACK_DEPTH only; 0 otherwise
  uint instance;   // two levels: the instance hit (traverse_two_level.glsl); 0 otherwise
  bool stack_overflow;
};

// A miss with zero counters, the start of every traversal.
TraversalResult empty_traversal_result() {
  TraversalResult r;
  r.hit = Hit(1.0 / 0.0, HIT_NONE, 0.0, 0.0);
  r.nodes_visited = 0u;
  r.tris_tested = 0u;
  r.leaf_slot = 0u;
  r.hit_depth = 0u;
  r.instance = 0u;
  r.stack_overflow = false;
  return r;
}

// Whether a ray can hit anything: a scene with nodes, a finite origin,
// direction and tmin, a tmax that is not NaN, a nonzero direction.
bool traceable(Ray ray, uint node_count) {
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  return node_count != 0u && all_finite(origin) && all_finite(dir) && !isnan(tmin) && !isinf(tmin) &&
         !isnan(ray.dir_tmax.w) && dir != vec3(0.0);
}

// The triangles [first, first + count) with a hit t in [lo, min(best.t, hi)];
// ties at equal t go to the lower primitive id (HARD_CASES.md). The other
// structures' cells (traverse_cells.glsl) bound t by their interval.
void test_triangles(TriangleRay wr, uint first, uint count, float lo, float hi, bool any_hit, uint alpha_seed,
                    inout Hit best, inout uint best_slot, inout uint tris_tested) {
  for (uint i = first; i < first + count; ++i) {
    GpuTriangle tri = triangles[i];
    float t, u, v;
    tris_tested++;
    if (!TRAVERSE_TRIANGLE_TEST(wr, tri.v0.xyz, tri.v1.xyz, tri.v2.xyz, lo, min(best.t, hi), t, u, v)) continue;
    uint prim = floatBitsToUint(tri.v0.w);
#ifdef TRAVERSE_ALPHA_TEST
    if (TRAVERSE_ALPHA_TEST && !traversal_accepts(i, prim, u, v, alpha_seed)) continue;
#endif
    // t <= best.t here.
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

// The children of a binary node (bvh_node.h) whose boxes the ray enters
// within [tmin, tmax], with their entry distances (unset for the others):
// the binary walk (traverse.glsl) and the two-level walk's top level
// (traverse_two_level.glsl).
void enter_children(SlabRay sr, bool has_parallel, BvhNode n, float tmin, float tmax, out bool hit0, out bool hit1,
                    out float tnear0, out float tnear1) {
  hit0 = (n.child[0].count != 0u || n.child[0].ref != BVH_EMPTY) &&
         intersect_box(sr, has_parallel, n.child[0].lo, n.child[0].hi, tmin, tmax, tnear0);
  hit1 = (n.child[1].count != 0u || n.child[1].ref != BVH_EMPTY) &&
         intersect_box(sr, has_parallel, n.child[1].lo, n.child[1].hi, tmin, tmax, tnear1);
}

// A BVH leaf: its triangles with t in [tmin, best.t].
void test_leaf(TriangleRay wr, uint first, uint count, float tmin, bool any_hit, uint alpha_seed, inout Hit best,
               inout uint best_slot, inout uint tris_tested) {
  test_triangles(wr, first, count, tmin, INF, any_hit, alpha_seed, best, best_slot, tris_tested);
}

#endif
