// 3D-DDA through the regular grid (Amanatides & Woo, "A Fast Voxel
// Traversal Algorithm for Ray Tracing", Eurographics 1987): the cells the
// ray passes, in order, each tested over its own [t_enter, t_exit]
// (traverse_cells.glsl). Each exit is computed afresh from the cell's
// planes (lo + i * size, as the host rounds them), not accumulated, so the
// intervals share their ends exactly. An axis whose direction component is
// below FLT_MIN is parallel: it never steps and its cell is the origin's
// (a ray in a cell face takes either neighbour: a triangle on the face is in
// both). Requires GRID_LO, GRID_HI, GRID_CELL_SIZE (vec3) and GRID_RES
// (uvec3) expressions, and `nodes` (GridCell[]).
#ifndef VKRT_TRAVERSE_GRID_GLSL
#define VKRT_TRAVERSE_GRID_GLSL
#include "traverse_cells.glsl"

float grid_plane(float lo, float size, int i) {
  precise float offset = float(i) * size;
  precise float p = lo + offset;
  return p;
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  if (!traceable(ray, node_count)) return result;
  vec3 origin = ray.origin_tmin.xyz, dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  TriangleRay wr = make_triangle_ray(origin, dir);
  vec3 lo = GRID_LO, size = GRID_CELL_SIZE;
  ivec3 res = ivec3(GRID_RES);
  float t0, t1;
  if (!clip_ray_to_box(sr, lo, GRID_HI, tmin, result.hit.t, t0, t1)) {
    result.hit.t = 1.0 / 0.0;
    return result;
  }
  float oscale = origin_scale(origin, dir, lo, GRID_HI);
  // The cell of the entry point, checked against the planes themselves.
  ivec3 cell, step;
  for (int a = 0; a < 3; ++a) {
    precise float p = sr.parallel[a] ? origin[a] : origin[a] + t0 * dir[a];
    int c = clamp(int(floor((p - lo[a]) / size[a])), 0, res[a] - 1);
    if (c > 0 && p < grid_plane(lo[a], size[a], c)) c--;
    if (c < res[a] - 1 && p > grid_plane(lo[a], size[a], c + 1)) c++;
    cell[a] = c;
    step[a] = sr.parallel[a] ? 0 : (dir[a] > 0.0 ? 1 : -1);
  }
  float t = t0;
  while (true) {
    result.nodes_visited++;
    vec3 t_next;
    for (int a = 0; a < 3; ++a)
      t_next[a] = step[a] == 0 ? INF
                               : (grid_plane(lo[a], size[a], cell[a] + (step[a] > 0 ? 1 : 0)) - origin[a]) * sr.inv_dir[a];
    float t_exit = max(t, min(min(t_next.x, t_next.y), min(t_next.z, t1)));
    GridCell c = nodes[(cell.z * res.y + cell.y) * res.x + cell.x];
    if (c.count != 0u)
      test_cell(wr, c.first, c.count, t, t_exit, cell_slack(t, t_exit, oscale), tmin, any_hit, alpha_seed, result.hit,
                result.leaf_slot, result.tris_tested);
    if (result.hit.prim != HIT_NONE && (any_hit || result.hit.t <= t_exit)) break;
    if (t_exit >= t1) break;
    int axis = (t_next.x <= t_next.y && t_next.x <= t_next.z) ? 0 : (t_next.y <= t_next.z ? 1 : 2);
    cell[axis] += step[axis];
    if (cell[axis] < 0 || cell[axis] >= res[axis]) break;
    t = t_exit;
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
