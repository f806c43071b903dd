#version 460
#extension GL_GOOGLE_include_directive : require
// The GPU wide encoder, one level of the wide tree per dispatch: each
// invocation takes a work item (a binary node whose two children start the
// collapse, and the wide node to write), collapses as host/bvh/wide_bvh.cpp
// does (open the internal child of largest surface area until BVH_WIDTH
// children), places the children in their octant slots (the same greedy
// order as the host), quantises their boxes outward with the decode the
// traversal uses (checked, also flushed to zero), allocates its internal
// children as consecutive nodes and its leaf triangles as consecutive
// slots with atomics, copies those triangles, and writes the next level's
// work. For binary BVHs whose leaves hold at most 8 triangles and whose
// wide nodes' leaf offsets fit 5 bits (the GPU builders' leaves hold one);
// otherwise it sets an error bit and the host encodes instead.
//
// Atomics: counters.nodes, .triangles and .next_work are only added to
// (relaxed: each invocation needs a unique range, not an order); the
// dispatch boundary (a barrier on the host side) orders one level's writes
// before the next level's reads.
#include "wide_encode.h"
#include "bvh_node.h"
#include "triangle.h"
#include "wide_node.h"

layout(local_size_x = WIDE_ENCODE_WORKGROUP_SIZE) in;

layout(std430, binding = WIDE_ENCODE_BINDING_BINARY_NODES) readonly buffer BinaryNodes { BvhNode binary_nodes[]; };
layout(std430, binding = WIDE_ENCODE_BINDING_BINARY_TRIANGLES) readonly buffer BinaryTriangles {
  GpuTriangle binary_triangles[];
};
layout(std430, binding = WIDE_ENCODE_BINDING_WIDE_NODES) writeonly buffer WideNodes { uint wide_words[]; };
layout(std430, binding = WIDE_ENCODE_BINDING_WIDE_TRIANGLES) writeonly buffer WideTriangles {
  GpuTriangle wide_triangles[];
};
layout(std430, binding = WIDE_ENCODE_BINDING_WORK_IN) readonly buffer WorkIn { uvec2 work_in[]; };
layout(std430, binding = WIDE_ENCODE_BINDING_WORK_OUT) writeonly buffer WorkOut { uvec2 work_out[]; };
layout(std430, binding = WIDE_ENCODE_BINDING_COUNTERS) buffer Counters { WideEncodeCounters counters; };
layout(push_constant, std430) uniform Push { WideEncodePush push; };

#include "common.glsl"

const uint WORDS_PER_ARRAY = BVH_WIDTH / 4u;
const uint NODE_WORDS = 6u + 7u * WORDS_PER_ARRAY;
const float FLT_MIN_NORMAL = 1.17549435e-38;
const float FLT_MAX_VALUE = 3.40282347e38;

// Appends node's valid children (box, ref, count) at n.
void append_children(BvhNode node, inout vec3 lo[BVH_WIDTH], inout vec3 hi[BVH_WIDTH], inout uint ref[BVH_WIDTH],
                     inout uint count[BVH_WIDTH], inout uint n) {
  for (uint c = 0u; c < 2u; ++c)
    if (node.child[c].count != 0u || node.child[c].ref != BVH_EMPTY) {
      lo[n] = node.child[c].lo;
      hi[n] = node.child[c].hi;
      ref[n] = node.child[c].ref;
      count[n] = node.child[c].count;
      n++;
    }
}

float half_area(vec3 lo, vec3 hi) {
  vec3 e = hi - lo;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

float flushed(float x) { return abs(x) < FLT_MIN_NORMAL ? uintBitsToFloat(floatBitsToUint(x) & 0x80000000u) : x; }

float decode(float origin, uint q, float scale) {
  precise float d = origin + float(q) * scale;  // the traversal's decode (traverse_wide.glsl)
  return d;
}

bool lower_bound_holds(float origin, uint q, float scale, float exact) {
  float d = decode(origin, q, scale);
  return d <= exact && flushed(d) <= exact;
}

bool upper_bound_holds(float origin, uint q, float scale, float exact) {
  float d = decode(origin, q, scale);
  return d >= exact && flushed(d) >= exact;
}

float grid_origin(float lo) {
  if (lo != 0.0 && abs(lo) < FLT_MIN_NORMAL) return lo < 0.0 ? -FLT_MIN_NORMAL : 0.0;
  return lo;
}

// A first guess one step below the float estimate, then up until the 255th
// step reaches `hi` (the check decides, as on the host).
uint grid_exponent(float origin, float hi) {
  float extent = min(hi - origin, FLT_MAX_VALUE);
  int e = -126;
  if (extent > 0.0) e = clamp(int(ceil(log2(extent / 255.0))) - 1, -126, 127);
  while (e < 127 && !upper_bound_holds(origin, 255u, wide_scale(uint(e + 127)), hi)) ++e;
  return uint(e + 127);
}

void main() {
  uint id = linear_invocation_id();
  if (id >= push.work_count) return;
  uvec2 work = work_in[id];

  // The collapse: children as (box, ref, count), count 0 for internal ones.
  vec3 lo[BVH_WIDTH], hi[BVH_WIDTH];
  uint ref[BVH_WIDTH], count[BVH_WIDTH];
  uint n = 0u;
  append_children(binary_nodes[work.x], lo, hi, ref, count, n);
  while (n < BVH_WIDTH) {
    int best = -1;
    float best_area = -1.0;
    for (uint i = 0u; i < n; ++i)
      if (count[i] == 0u && half_area(lo[i], hi[i]) > best_area) {
        best = int(i);
        best_area = half_area(lo[i], hi[i]);
      }
    if (best < 0) break;
    uint opened = ref[best];
    for (uint i = uint(best); i + 1u < n; ++i) {  // erase it, keeping the order (as the host)
      lo[i] = lo[i + 1u];
      hi[i] = hi[i + 1u];
      ref[i] = ref[i + 1u];
      count[i] = count[i + 1u];
    }
    n--;
    append_children(binary_nodes[opened], lo, hi, ref, count, n);
  }
  uint total = 0u, largest = 0u, internal = 0u, error = 0u;
  for (uint i = 0u; i < n; ++i) {
    if (count[i] == 0u) internal++;
    if (count[i] > WIDE_MAX_LEAF_TRIANGLES) error |= WIDE_ENCODE_ERROR_LEAF_TOO_LARGE;
    total += count[i];
    largest = max(largest, count[i]);
  }
  if (total - largest > WIDE_MAX_LEAF_OFFSET) error |= WIDE_ENCODE_ERROR_OFFSETS;
  if (error != 0u) {
    atomicOr(counters.error, error);
    return;
  }

  // Octant slots: repeatedly the (child, free slot) pair whose centre offset
  // points most along the slot's signs, first in (child, slot) order on ties.
  vec3 node_lo = lo[0], node_hi = hi[0];
  for (uint i = 1u; i < n; ++i) {
    node_lo = min(node_lo, lo[i]);
    node_hi = max(node_hi, hi[i]);
  }
  vec3 centre = 0.5 * (node_lo + node_hi);
  int slot_item[BVH_WIDTH];
  bool placed[BVH_WIDTH];
  for (uint s = 0u; s < BVH_WIDTH; ++s) {
    slot_item[s] = -1;
    placed[s] = false;
  }
  for (uint round = 0u; round < n; ++round) {
    float best = -1.0 / 0.0;
    int best_item = -1;
    uint best_slot = 0u;
    for (uint i = 0u; i < n; ++i) {
      if (placed[i]) continue;
      vec3 d = 0.5 * (lo[i] + hi[i]) - centre;
      for (uint s = 0u; s < BVH_WIDTH; ++s) {
        if (slot_item[s] >= 0) continue;
        vec3 signs = vec3((s & 1u) != 0u ? 1.0 : -1.0, (s & 2u) != 0u ? 1.0 : -1.0,
                          BVH_WIDTH == 8u ? ((s & 4u) != 0u ? 1.0 : -1.0) : 0.0);
        float score = d.x * signs.x + d.y * signs.y + d.z * signs.z;
        if (best_item < 0 || score > best) {
          best = score;
          best_item = int(i);
          best_slot = s;
        }
      }
    }
    placed[best_item] = true;
    slot_item[best_slot] = best_item;
  }

  // Quantised boxes, masks and the next level's work.
  uint words[NODE_WORDS];
  for (uint k = 0u; k < NODE_WORDS; ++k) words[k] = 0u;
  vec3 origin = vec3(grid_origin(node_lo.x), grid_origin(node_lo.y), grid_origin(node_lo.z));
  uvec3 exponents = uvec3(grid_exponent(origin.x, node_hi.x), grid_exponent(origin.y, node_hi.y),
                          grid_exponent(origin.z, node_hi.z));
  vec3 scale = vec3(wide_scale(exponents.x), wide_scale(exponents.y), wide_scale(exponents.z));
  uint child_base = 0u;
  if (internal > 0u) {
    child_base = atomicAdd(counters.nodes, internal);
    if (child_base + internal > WIDE_CHILD_BASE_MASK) {
      atomicOr(counters.error, WIDE_ENCODE_ERROR_OFFSETS);
      return;
    }
  }
  uint tri_base = atomicAdd(counters.triangles, total);
  uint imask = 0u, leafmask = 0u, rank = 0u;
  for (uint s = 0u; s < BVH_WIDTH; ++s) {
    int it = slot_item[s];
    if (it < 0) continue;
    for (uint k = 0u; k < 3u; ++k) {
      float qlo = floor((lo[it][k] - origin[k]) / scale[k]);
      uint lo_q = uint(clamp(qlo, 0.0, 255.0));
      while (lo_q > 0u && !lower_bound_holds(origin[k], lo_q, scale[k], lo[it][k])) --lo_q;
      float qhi = ceil((hi[it][k] - origin[k]) / scale[k]);
      uint hi_q = uint(clamp(qhi, 0.0, 255.0));
      while (hi_q < 255u && !upper_bound_holds(origin[k], hi_q, scale[k], hi[it][k])) ++hi_q;
      if (!lower_bound_holds(origin[k], lo_q, scale[k], lo[it][k]) ||
          !upper_bound_holds(origin[k], hi_q, scale[k], hi[it][k]))
        atomicOr(counters.error, WIDE_ENCODE_ERROR_OFFSETS);  // cannot happen: the grid covers the node
      uint shift = 8u * (s & 3u);
      words[6u + (1u + k) * WORDS_PER_ARRAY + s / 4u] |= lo_q << shift;
      words[6u + (4u + k) * WORDS_PER_ARRAY + s / 4u] |= hi_q << shift;
    }
    if (count[it] == 0u) {
      imask |= 1u << s;
      uint slot = atomicAdd(counters.next_work, 1u);
      work_out[slot] = uvec2(ref[it], child_base + rank);
      rank++;
    } else {
      leafmask |= 1u << s;
    }
  }
  // Leaf triangles, smallest leaf first (slot order among equals), as the host.
  uint offset = 0u;
  for (uint size = 1u; size <= WIDE_MAX_LEAF_TRIANGLES; ++size)
    for (uint s = 0u; s < BVH_WIDTH; ++s) {
      int it = slot_item[s];
      if (it < 0 || count[it] != size) continue;
      words[6u + s / 4u] |= ((size - 1u) << 5u | offset) << (8u * (s & 3u));
      for (uint t = 0u; t < size; ++t) wide_triangles[tri_base + offset + t] = binary_triangles[ref[it] + t];
      offset += size;
    }
  words[0] = floatBitsToUint(origin.x);
  words[1] = floatBitsToUint(origin.y);
  words[2] = floatBitsToUint(origin.z);
  words[3] = exponents.x | exponents.y << 8u | exponents.z << 16u | imask << 24u;
  words[4] = child_base | leafmask << WIDE_CHILD_BASE_BITS;
  words[5] = tri_base;
  for (uint k = 0u; k < NODE_WORDS; ++k) wide_words[work.y * NODE_WORDS + k] = words[k];
}
