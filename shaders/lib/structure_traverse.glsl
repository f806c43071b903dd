// traverse(ray, node_count, any_hit, alpha_seed) of the structure chosen in
// structure_nodes.glsl. Requires STRUCTURE_TRIANGLE_COUNT (none),
// STRUCTURE_LO, STRUCTURE_HI (trees), GRID_LO, GRID_HI, GRID_CELL_SIZE,
// GRID_RES (grid).
#if defined(STRUCTURE_NONE)
#include "traverse_none.glsl"
#elif defined(STRUCTURE_GRID)
#include "traverse_grid.glsl"
#elif defined(STRUCTURE_OCTREE)
#include "traverse_octree.glsl"
#elif defined(STRUCTURE_KDTREE)
#include "traverse_kdtree.glsl"
#elif defined(STRUCTURE_KDROPES)
#include "traverse_kdropes.glsl"
#endif
