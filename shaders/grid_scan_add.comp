#version 460
// GPU grid build, pass 2c: each cell's first reference = its block's offset
// + its offset within the block; its count restarts at 0 (the scatter's
// cursor, which ends at the count again).
#extension GL_GOOGLE_include_directive : require
#include "grid_build.glsl"
layout(local_size_x = GRID_SCAN_BLOCK) in;
#include "common.glsl"  // after the local size: linear_invocation_id reads gl_WorkGroupSize

void main() {
  uint i = linear_invocation_id();
  if (i >= push.cell_count) return;
  CELL_FIRST(i) += sums[i / GRID_SCAN_BLOCK];
  CELL_COUNT(i) = 0u;
}
