#version 460
// GPU grid build, pass 2a: the exclusive scan of the counts within each
// block of GRID_SCAN_BLOCK cells, into the cells' first; each block's total
// into sums[block] (Hillis-Steele in shared memory).
#extension GL_GOOGLE_include_directive : require
#include "grid_build.glsl"
layout(local_size_x = GRID_SCAN_BLOCK) in;

shared uint s[GRID_SCAN_BLOCK];

void main() {
  uint block = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  if (block >= push.block_count) return;  // uniform per workgroup
  uint i = block * GRID_SCAN_BLOCK + gl_LocalInvocationID.x;
  uint count = i < push.cell_count ? CELL_COUNT(i) : 0u;
  uint lane = gl_LocalInvocationID.x;
  s[lane] = count;
  barrier();
  for (uint offset = 1u; offset < GRID_SCAN_BLOCK; offset <<= 1) {
    uint add = lane >= offset ? s[lane - offset] : 0u;
    barrier();
    s[lane] += add;
    barrier();
  }
  if (i < push.cell_count) CELL_FIRST(i) = s[lane] - count;  // exclusive
  if (lane == GRID_SCAN_BLOCK - 1u) sums[block] = s[lane];
}
