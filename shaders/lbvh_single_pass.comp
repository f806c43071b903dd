#version 460
#extension GL_GOOGLE_include_directive : require
// LBVH, hierarchy and boxes in one pass (Apetrei 2014, "Fast and Simple
// Agglomerative LBVH Construction"), builders `lbvh` and `lbvh63`.
//
// One invocation per leaf (sorted position k) walks up the tree. The node
// it holds covers the sorted range [l, r]; its parent is the internal node
// at the split on the side whose neighbour shares the longer prefix:
//   delta(r, r + 1) > delta(l - 1, l)  ->  left child of split r
//   otherwise                          ->  right child of split l - 1
// (l = 0 forces the first, r = n - 1 the second; [0, n - 1] is the root).
// The two sides never tie: delta of adjacent positions with the index
// tie-break (lib/lbvh_keys.glsl) differ around every node. Only these
// neighbour deltas are read; there is no binary search.
//
// At the parent's split p, the first child to arrive leaves the far end
// of its range (l as a left child, r as a right child) in far_ends[p] and
// stops; the second reads it, knows the parent's range, and goes on.
//
// Node numbering: a node that is a left child has Karras index r, a right
// child has index l, the root 0 -- exactly the numbering of Karras's pass
// (its children of split gamma are gamma and gamma + 1). So this pass
// writes the very nodes and parent links of lbvh_karras.comp followed by
// lbvh_fit_boxes.comp, bit for bit (tested), and node 0 is the root.
//
// Worked example, codes 000 001 100 101 (n = 4):
//   leaf 0: l = 0             -> left child of split 0, stores l = 0, stops
//   leaf 1: delta(1,2)=0 < delta(0,1)=2 -> right child of split 0, reads 0:
//           node [0, 1]; l = 0 -> left child of split 1: Karras index 1
//   leaf 3: r = n - 1         -> right child of split 2, stores r = 3, stops
//   leaf 2: delta(2,3)=2 > delta(1,2)=0 -> left child of split 2, reads 3:
//           node [2, 3]; r = n - 1 -> right child of split 1: index l = 2
//   at split 1 the second of the two builds [0, 3], the root: index 0.
// (Which leaf of a pair arrives first depends on the schedule; the tree
// does not.)
//
// Memory semantics. A node is written to nodes[] before its walker's
// atomicExchange on the parent's far_ends entry, with memoryBarrierBuffer()
// between them (release); the second arrival issues memoryBarrierBuffer()
// after its atomicExchange (acquire) before it reads its sibling's node.
// Both buffers are coherent, so the writes reach device scope. The
// exchange on far_ends[p] orders the two walkers; the sibling's subtree was
// complete before its walker's exchange, so reading nodes[sibling] after
// ours sees it whole. No invocation waits on another (the first arrival
// returns), so there is no forward-progress assumption and no spin.
// Two kernels (kernels.cmake): lbvh_single_pass, and lbvh_single_pass_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_INPUT_BINDING 4
#define LBVH_NODES_BINDING 5
#define LBVH_NODES_QUALIFIER coherent
#define LBVH_LEAF_TRIANGLES_BINDING 6
#include "lbvh_arrays.glsl"

layout(local_size_x = LBVH_WORKGROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Keys { uint keys[]; };
layout(std430, binding = 1) readonly buffer Values { uint sorted_prims[]; };
// Parent links as lbvh_karras.comp writes them: n - 1 internal nodes, then
// n leaves; (parent << 1) | child slot; the root's is BVH_EMPTY.
layout(std430, binding = 2) writeonly buffer Parents { uint parents[]; };
// One per split (n - 1), BVH_EMPTY until the first child arrives.
layout(std430, binding = 3) coherent buffer FarEnds { uint far_ends[]; };

#include "common.glsl"
#include "lbvh_keys.glsl"

// Box of sorted leaf k (its triangle's box). The vertices are read field
// by field: on lavapipe, whose loads are bounds-checked per lane, loading
// the whole struct (or a whole BvhNode below) costs a check per member.
void leaf_box(uint k, out vec3 lo, out vec3 hi) {
  uint prim = sorted_prims[k];
  vec3 a = input_triangles[prim].v0.xyz, b = input_triangles[prim].v1.xyz, c = input_triangles[prim].v2.xyz;
  lo = min(a, min(b, c));
  hi = max(a, max(b, c));
}

// delta of adjacent sorted positions i and i + 1 (-1 past either end).
int adjacent_delta(int i) { return i < 0 ? -1 : delta(i, key_at(i), i + 1); }

void main() {
  int n = int(push.count);
  int k = int(linear_invocation_id());
  if (k >= n) return;

  GpuTriangle t = input_triangles[sorted_prims[k]];
  leaf_triangles[k] = t;
  vec3 lo = min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz));
  vec3 hi = max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz));
  if (n == 1) {  // a single triangle: the root's pair holds one leaf
    nodes[0] = BvhNode(ChildBox[2](ChildBox(lo, 0u, hi, 1u), ChildBox(vec3(0.0), BVH_EMPTY, vec3(0.0), 0u)));
    parents[0] = 0u;  // leaf 0: node 0, slot 0
    return;
  }

  int l = k, r = k;       // the range of the node held
  // Its neighbour deltas, delta(l - 1, l) and delta(r, r + 1); one of the
  // two ends moves per level, so only one is computed after the first.
  uvec2 key_k = key_at(k);  // delta is symmetric: delta(k - 1, k) = delta(k, k - 1)
  int delta_left = delta(k, key_k, k - 1), delta_right = delta(k, key_k, k + 1);
  bool leaf = true;
  BvhNode held;           // its children, when it is internal
  while (true) {
    bool root = l == 0 && r == n - 1;
    bool left_child = !root && (l == 0 || (r != n - 1 && delta_right > delta_left));
    if (!leaf) {  // now that its side is known, so is its index: write it
      uint index = root ? 0u : uint(left_child ? r : l);
      nodes[index] = held;
      uint c0 = held.child[0].ref, c1 = held.child[1].ref;
      parents[held.child[0].count != 0u ? uint(n - 1) + c0 : c0] = index << 1;
      parents[held.child[1].count != 0u ? uint(n - 1) + c1 : c1] = (index << 1) | 1u;
      if (root) {
        parents[0] = BVH_EMPTY;
        return;
      }
    }
    int split = left_child ? r : l - 1;
    memoryBarrierBuffer();  // release: nodes[index] before the exchange
    uint other = atomicExchange(far_ends[split], uint(left_child ? l : r));
    if (other == BVH_EMPTY) return;  // first arrival: the sibling's walker goes on
    memoryBarrierBuffer();  // acquire: the sibling's node after the exchange

    // The parent covers [pl, pr] and splits between `split` and split + 1.
    int pl = left_child ? l : int(other), pr = left_child ? int(other) : r;
    bool left_leaf = pl == split, right_leaf = pr == split + 1;
    int sibling = left_child ? split + 1 : split;  // its Karras (or leaf) index
    bool sibling_leaf = left_child ? right_leaf : left_leaf;
    vec3 slo, shi;
    if (sibling_leaf) {
      leaf_box(uint(sibling), slo, shi);
    } else {
      slo = min(nodes[sibling].child[0].lo, nodes[sibling].child[1].lo);  // the boxes only, not the refs
      shi = max(nodes[sibling].child[0].hi, nodes[sibling].child[1].hi);
    }
    ChildBox mine = ChildBox(lo, uint(left_child ? split : split + 1), hi, leaf ? 1u : 0u);
    ChildBox theirs = ChildBox(slo, uint(sibling), shi, sibling_leaf ? 1u : 0u);
    held = left_child ? BvhNode(ChildBox[2](mine, theirs)) : BvhNode(ChildBox[2](theirs, mine));
    lo = min(lo, slo);
    hi = max(hi, shi);
    if (left_child) delta_right = adjacent_delta(pr);
    else delta_left = adjacent_delta(pl - 1);
    l = pl;
    r = pr;
    leaf = false;
  }
}
