// What the GPU grid build's passes share: the bindings and the cell range
// of a triangle, computed as accel/grid.cpp computes it (the same planes,
// margin and comparisons, so the same cells).
#ifndef VKRT_GRID_BUILD_GLSL
#define VKRT_GRID_BUILD_GLSL
#include "grid_build.h"
#include "structures.h"
#include "triangle.h"

layout(push_constant, std430) uniform Push { GridBuildPush push; };
layout(std430, binding = GRID_BUILD_BINDING_TRIANGLES) readonly buffer Triangles { GpuTriangle triangles[]; };
// The cells (GridCell: first, count) as words: 2 i = first, 2 i + 1 = count of cell i.
layout(std430, binding = GRID_BUILD_BINDING_CELLS) buffer Cells { uint cell_words[]; };
#define CELL_FIRST(i) cell_words[2u * (i)]
#define CELL_COUNT(i) cell_words[2u * (i) + 1u]
layout(std430, binding = GRID_BUILD_BINDING_SUMS) buffer Sums { uint sums[]; };
layout(std430, binding = GRID_BUILD_BINDING_OUT) writeonly buffer Out { GpuTriangle out_triangles[]; };

float grid_plane(float lo, float size, int i) {
  precise float offset = float(i) * size;
  precise float p = lo + offset;
  return p;
}

// The cells (first, last) of an axis (planes lo + i * size, n cells) that the
// closed interval [a, b] touches: a guess by division (within one cell:
// floor of a quotient off by a few ulps), then one step down and one step up
// by the planes themselves, which reach the host's answer from any guess
// within one cell (accel/grid.cpp cell_range; the equality is tested).
ivec2 grid_cell_range(float lo, float size, int n, float a, float b) {
  int first = clamp(int(floor((a - lo) / size)), 0, n - 1);
  if (first > 0 && grid_plane(lo, size, first) >= a) first--;
  if (first + 1 < n && grid_plane(lo, size, first + 1) < a) first++;
  int last = clamp(int(floor((b - lo) / size)), 0, n - 1);
  if (last + 1 < n && grid_plane(lo, size, last + 1) <= b) last++;
  if (last > 0 && grid_plane(lo, size, last) > b) last--;
  return ivec2(first, max(first, last));
}

// The cell ranges of triangle t (its box grown by the margin).
void triangle_cells(uint t, out ivec3 first, out ivec3 last) {
  GpuTriangle tri = triangles[t];
  vec3 lo = min(min(tri.v0.xyz, tri.v1.xyz), tri.v2.xyz), hi = max(max(tri.v0.xyz, tri.v1.xyz), tri.v2.xyz);
  precise vec3 l = lo - push.margin.xyz;
  precise vec3 h = hi + push.margin.xyz;
  ivec3 n = ivec3(push.res.xyz);
  ivec2 x = grid_cell_range(push.lo.x, push.cell_size.x, n.x, l.x, h.x);
  ivec2 y = grid_cell_range(push.lo.y, push.cell_size.y, n.y, l.y, h.y);
  ivec2 z = grid_cell_range(push.lo.z, push.cell_size.z, n.z, l.z, h.z);
  first = ivec3(x.x, y.x, z.x);
  last = ivec3(x.y, y.y, z.y);
}

uint cell_index(int x, int y, int z) { return (uint(z) * push.res.y + uint(y)) * push.res.x + uint(x); }

#endif
