#version 460
#extension GL_GOOGLE_include_directive : require
// LBVH pass 4: Karras 2012 ("Maximizing Parallelism in the Construction of
// BVHs, Octrees, and k-d Trees", fig. 4): internal node i of n - 1 finds the
// range of sorted codes it covers and its split, in parallel, and records the
// parent of each child. Equal codes are told apart by their index:
// delta(i, j) = key_bits + clz(i ^ j) (HARD_CASES.md, lib/lbvh_keys.glsl).
// Builder `lbvh-karras`; lbvh_single_pass.comp builds the same tree in one
// pass with the boxes.
// Two kernels (kernels.cmake): lbvh_karras, and lbvh_karras_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_NODES_BINDING 2
#define LBVH_NODES_QUALIFIER writeonly
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Keys { uint keys[]; };
// Parent links: n - 1 internal nodes, then n leaves; (parent << 1) | child slot.
layout(std430, binding = 1) writeonly buffer Parents { uint parents[]; };

#include "common.glsl"

#include "lbvh_keys.glsl"

ChildBox child_ref(uint ref, bool leaf) { return ChildBox(vec3(0.0), ref, vec3(0.0), leaf ? 1u : 0u); }

void main() {
  int n = int(push.count);
  int i = int(linear_invocation_id());
  if (n == 1 && i == 0) {  // a single triangle: the root's pair holds one leaf
    nodes[0] = BvhNode(ChildBox[2](child_ref(0u, true), child_ref(BVH_EMPTY, false)));
    parents[0] = 0u;  // leaf 0: node 0, slot 0
    return;
  }
  if (i >= n - 1) return;

  uvec2 ki = key_at(i);

  // Direction and other end of the range.
  int delta_next = delta(i, ki, i + 1), delta_prev = delta(i, ki, i - 1);
  int dir = delta_next - delta_prev >= 0 ? 1 : -1;
  int delta_min = dir > 0 ? delta_prev : delta_next;  // delta(i, i - dir)
  int lmax = 2;
  while (delta(i, ki, i + lmax * dir) > delta_min) lmax *= 2;
  int l = 0;
  for (int step = lmax / 2; step >= 1; step /= 2)
    if (delta(i, ki, i + (l + step) * dir) > delta_min) l += step;
  int j = i + l * dir;

  // Split: binary search for the highest differing prefix bit.
  int delta_node = delta(i, ki, j);
  int s = 0, step = l;
  do {
    step = (step + 1) / 2;
    if (delta(i, ki, i + (s + step) * dir) > delta_node) s += step;
  } while (step > 1);
  int gamma = i + s * dir + min(dir, 0);

  bool left_leaf = min(i, j) == gamma, right_leaf = max(i, j) == gamma + 1;
  nodes[i] = BvhNode(ChildBox[2](child_ref(uint(gamma), left_leaf), child_ref(uint(gamma + 1), right_leaf)));
  parents[left_leaf ? n - 1 + gamma : gamma] = uint(i) << 1;
  parents[right_leaf ? n + gamma : gamma + 1] = (uint(i) << 1) | 1u;
  if (i == 0) parents[0] = BVH_EMPTY;  // the root
}
