#version 460
#extension GL_GOOGLE_include_directive : require
// Leaf collapse of a tree of one triangle per leaf (H-PLOC's), in three
// dispatches (push.arg0 = the phase; push.arg1 = the largest leaf):
//
//  0. bottom-up, one invocation per leaf, the walk of lbvh_fit_boxes.glsl:
//     each child's (triangles, kept nodes, SAH cost) is left in its
//     parent's record before the arrival counter (release, acquire as
//     there); the second arrival decides the node: a leaf when it holds at
//     most arg1 triangles and C_i·N·A <= A + cost(child 0) + cost(child 1)
//     (C_t = C_i = 1; never the root), its cost the cheaper of the two.
//  1. one invocation per node and per leaf walks up to the root summing,
//     over the ancestors whose child 1 it descends from, the triangles and
//     kept nodes of their child 0: its first triangle in depth-first order
//     and its preorder index; an ancestor that became a leaf hides it. A
//     leaf writes its triangle to that place.
//  2. one invocation per node that stays a node writes it at its preorder
//     index, its children's refs renumbered (kept node: its index; a
//     collapsed subtree or a one-triangle leaf: its first triangle and
//     count). The boxes are unchanged.
// The float costs are computed in one order without fused operations
// (`precise`), as host/bvh/leaf_collapse.cpp does: the same tree, node for
// node (tested). The node count, kept(root), is read back by the host.
// Two kernels (kernels.cmake): lbvh_collapse, and lbvh_collapse_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_INPUT_BINDING 2          // the leaf-ordered triangles, in
#define LBVH_NODES_BINDING 3          // the tree, in
#define LBVH_NODES_QUALIFIER readonly
#define LBVH_LEAF_TRIANGLES_BINDING 4 // the triangles in depth-first order, out
#define LBVH_COLLAPSE_BINDING 5
#define LBVH_OUT_NODES_BINDING 6
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Parents { uint parents[]; };
layout(std430, binding = 1) coherent buffer Counters { uint counters[]; };

#include "common.glsl"
#include "lbvh_common.glsl"

// The cost of a node kept as a node (A + the children's costs) and made a
// leaf (A · N), without fused operations. Plain parameters: `precise`
// traced back into buffer-reference loads crashes glslang 11.
vec2 node_and_leaf_cost(float area, float cost0, float cost1, uint size) {
  precise float children = cost0 + cost1;
  precise float as_node = area + children;
  precise float as_leaf = area * float(size);
  return vec2(as_node, as_leaf);
}

// Triangles and kept nodes of a child's subtree (phase 1 and 2).
uvec2 child_counts(uint node, uint slot) {
  if (nodes[node].child[slot].count != 0u) return uvec2(1u, 0u);
  uint ref = nodes[node].child[slot].ref;
  return collapse_nodes[ref].result.xy;
}

void decide_nodes() {
  uint n = push.count, k = linear_invocation_id();
  if (k >= n) return;
  uint link = parents[n - 1u + k];
  uint size = 1u, kept = 0u;
  float cost = precise_half_area(nodes[link >> 1].child[link & 1u].lo, nodes[link >> 1].child[link & 1u].hi);
  while (true) {
    uint parent = link >> 1, slot = link & 1u;
    uvec4 mine = uvec4(size, kept, floatBitsToUint(cost), 0u);
    if (slot == 0u) collapse_nodes[parent].child0 = mine;
    else collapse_nodes[parent].child1 = mine;
    memoryBarrierBuffer();                               // release this child's record
    if (atomicAdd(counters[parent], 1u) == 0u) return;   // first arrival: the sibling goes on
    memoryBarrierBuffer();                               // acquire the sibling's
    uvec4 c0 = slot == 0u ? mine : collapse_nodes[parent].child0;
    uvec4 c1 = slot == 1u ? mine : collapse_nodes[parent].child1;
    vec3 lo = min(nodes[parent].child[0].lo, nodes[parent].child[1].lo);
    vec3 hi = max(nodes[parent].child[0].hi, nodes[parent].child[1].hi);
    float area = precise_half_area(lo, hi);
    size = c0.x + c1.x;
    vec2 costs = node_and_leaf_cost(area, uintBitsToFloat(c0.z), uintBitsToFloat(c1.z), size);
    bool collapse = parent != 0u && size <= push.arg1 && costs.y <= costs.x;
    cost = collapse ? costs.y : costs.x;
    kept = collapse ? 0u : 1u + c0.y + c1.y;
    collapse_nodes[parent].result = uvec4(size, kept, floatBitsToUint(cost), collapse ? 1u : 0u);
    if (parent == 0u) return;
    link = parents[parent];
  }
}

void place_entries() {
  uint n = push.count, e = linear_invocation_id();
  if (e >= 2u * n - 1u) return;
  uint offset = 0u, preorder = 0u;
  bool hidden = false;
  uint link = e == 0u ? BVH_EMPTY : parents[e];
  while (link != BVH_EMPTY) {
    uint a = link >> 1;
    if ((link & 1u) != 0u) {
      uvec2 left = child_counts(a, 0u);
      offset += left.x;
      preorder += left.y;
    }
    preorder += 1u;
    hidden = hidden || collapse_nodes[a].result.w != 0u;
    link = parents[a];
  }
  if (e >= n - 1u) leaf_triangles[offset] = input_triangles[e - (n - 1u)];
  else collapse_nodes[e].place = uvec4(offset, preorder, hidden ? 1u : 0u, 0u);
}

void write_nodes() {
  uint n = push.count, i = linear_invocation_id();
  if (i >= n - 1u) return;
  uvec4 place = collapse_nodes[i].place;
  if (place.z != 0u || collapse_nodes[i].result.w != 0u) return;  // hidden, or a leaf now
  uvec2 left = child_counts(i, 0u);
  ChildBox out_child[2];
  for (uint s = 0u; s < 2u; ++s) {
    ChildBox c = nodes[i].child[s];
    uint index = place.y + 1u + (s == 1u ? left.y : 0u);
    uint first = place.x + (s == 1u ? left.x : 0u);
    if (c.count != 0u) {
      out_child[s] = ChildBox(c.lo, first, c.hi, 1u);
    } else if (collapse_nodes[c.ref].result.w != 0u) {
      out_child[s] = ChildBox(c.lo, first, c.hi, collapse_nodes[c.ref].result.x);
    } else {
      out_child[s] = ChildBox(c.lo, index, c.hi, 0u);
    }
  }
  out_nodes[place.y] = BvhNode(out_child);
}

void main() {
  if (push.arg0 == 0u) decide_nodes();
  else if (push.arg0 == 1u) place_entries();
  else write_nodes();
}
