#version 460
// GPU grid build, pass 3: each triangle is copied into every cell its grown
// box touches, at the slot an atomic add on the cell's cursor gives (the
// order within a cell is the atomics'; the traversal's hits do not depend
// on it: ties go to the lower primitive id).
#extension GL_GOOGLE_include_directive : require
#include "grid_build.glsl"
layout(local_size_x = GRID_BUILD_WORKGROUP_SIZE) in;
#include "common.glsl"  // after the local size: linear_invocation_id reads gl_WorkGroupSize

void main() {
  uint t = linear_invocation_id();
  if (t >= push.triangle_count) return;
  ivec3 first, last;
  triangle_cells(t, first, last);
  GpuTriangle tri = triangles[t];
  for (int z = first.z; z <= last.z; ++z)
    for (int y = first.y; y <= last.y; ++y)
      for (int x = first.x; x <= last.x; ++x) {
        uint c = cell_index(x, y, z);
        uint slot = atomicAdd(CELL_COUNT(c), 1u);
        out_triangles[CELL_FIRST(c) + slot] = tri;
      }
}
