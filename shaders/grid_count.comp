#version 460
// GPU grid build, pass 1: each triangle adds one to the count of every cell
// its grown box touches (lib/grid_build.glsl), and its number of cells to
// the 64-bit total at sums[block_count + 1, + 2] (lo, hi), which the host
// checks before the 32-bit scan.
#extension GL_GOOGLE_include_directive : require
#include "grid_build.glsl"
layout(local_size_x = GRID_BUILD_WORKGROUP_SIZE) in;
#include "common.glsl"  // after the local size: linear_invocation_id reads gl_WorkGroupSize
#include "atomic_add64.glsl"

void main() {
  uint t = linear_invocation_id();
  if (t >= push.triangle_count) return;
  ivec3 first, last;
  triangle_cells(t, first, last);
  ivec3 span = last - first + 1;
  uint cells_touched = uint(span.x) * uint(span.y) * uint(span.z);
  ADD64(sums[push.block_count + 1u], sums[push.block_count + 2u], cells_touched);
  for (int z = first.z; z <= last.z; ++z)
    for (int y = first.y; y <= last.y; ++y)
      for (int x = first.x; x <= last.x; ++x) atomicAdd(CELL_COUNT(cell_index(x, y, z)), 1u);
}
