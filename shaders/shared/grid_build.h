// Push constants and bindings of the GPU grid build (grid_count.comp,
// grid_scan_blocks.comp, grid_scan_sums.comp, grid_scan_add.comp,
// grid_scatter.comp; host/gpu/grid_build_pass.cpp): count the references
// per cell, an exclusive scan of the counts, scatter the triangles into
// their cells. The grid's frame (lo, cell_size, res, the margin) is the
// host's (accel/grid.hpp), so the cells are the host build's. std430.
#ifndef VKRT_GRID_BUILD_H
#define VKRT_GRID_BUILD_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, GRID_BUILD_BINDING_TRIANGLES, 0u);  // GpuTriangle[], primitive order
VKRT_CONST(uint, GRID_BUILD_BINDING_CELLS, 1u);      // GridCell[]
VKRT_CONST(uint, GRID_BUILD_BINDING_SUMS, 2u);       // uint[]: per scan block, then the total
VKRT_CONST(uint, GRID_BUILD_BINDING_OUT, 3u);        // GpuTriangle[], reference order
VKRT_CONST(uint, GRID_BUILD_WORKGROUP_SIZE, 64u);
VKRT_CONST(uint, GRID_SCAN_BLOCK, 256u);             // cells per block of the scan (its workgroup size)

struct GridBuildPush {
  uint triangle_count;
  uint cell_count;
  uint block_count;  // ceil(cell_count / GRID_SCAN_BLOCK)
  uint pad;
  vec4 lo;         // xyz: the grid's lower corner
  vec4 cell_size;  // xyz
  uvec4 res;       // xyz: cells per axis
  vec4 margin;     // xyz: how far a triangle's box is grown (grid_margin)
};

VKRT_NAMESPACE_END
#endif
