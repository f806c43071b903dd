// No structure: every triangle against every ray (the lecture's brute
// force). Each triangle is a cell of its own (traverse_cells.glsl): its box
// clipped by the robust slab test, then its hit counted only within that
// interval (with the slack). Without that, a triangle tiny against its
// distance from the origin can pass the float watertight test far from
// where it is (its edge functions round to 0: a hit thousands of units away)
// where every other structure culls it. STRUCTURE_TRIANGLE_COUNT: the
// number of triangles; STRUCTURE_LO, STRUCTURE_HI: the scene's box.
#ifndef VKRT_TRAVERSE_NONE_GLSL
#define VKRT_TRAVERSE_NONE_GLSL
#include "traverse_cells.glsl"

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  if (!traceable(ray, node_count)) return result;
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  TriangleRay wr = make_triangle_ray(origin, dir);
  float oscale = origin_scale(origin, dir, STRUCTURE_LO, STRUCTURE_HI);
  for (uint i = 0u; i < STRUCTURE_TRIANGLE_COUNT; ++i) {
    GpuTriangle tri = triangles[i];
    float t0, t1;
    if (!clip_ray_to_box(sr, min(min(tri.v0.xyz, tri.v1.xyz), tri.v2.xyz), max(max(tri.v0.xyz, tri.v1.xyz), tri.v2.xyz),
                         tmin, result.hit.t, t0, t1)) {
      result.tris_tested++;  // every triangle counts as tested, its box culled or not
      continue;
    }
    test_cell(wr, i, 1u, t0, t1, cell_slack(t0, t1, oscale), tmin, any_hit, alpha_seed, result.hit, result.leaf_slot,
              result.tris_tested);
    if (any_hit && result.hit.prim != HIT_NONE) break;
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
