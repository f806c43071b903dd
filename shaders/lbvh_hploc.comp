#version 460
#extension GL_GOOGLE_include_directive : require
// H-PLOC (Benthin, Meister, Barczak et al., "H-PLOC: Hierarchical Parallel
// Locally-Ordered Clustering for Bounding Volume Hierarchy Construction",
// HPG 2024), builder `hploc`: the LBVH's bottom-up walk of the single pass
// (lbvh_single_pass.comp, Apetrei 2014), each subtree carrying a list of
// clusters that PLOC iterations merge inside the subtree.
//
// Walk. One invocation per sorted leaf k. The subtree it holds covers
// [l, r] and keeps `count` clusters at positions l .. l + count - 1 of
// clusters[]. At the parent's split the first child leaves its cluster
// count and the far end of its range and stops; the second goes on with
// the parent's range, whose clusters are the left child's at [l, l + cl)
// and the right child's at [split + 1, split + 1 + cr).
//
// Merge. A subtree of more than HPLOC_MERGE_THRESHOLD (16) primitives, and
// the root, merges its cl + cr <= 32 clusters: the whole workgroup of
// HPLOC_GROUP_SIZE (32) invocations loads them, one per invocation, into
// shared memory, and repeats until 16 remain (the root: 1): every cluster
// finds its nearest neighbour within HPLOC_SEARCH_RADIUS (8) positions,
// mutual neighbours merge into a new node (the lower one allocates it with
// an atomic counter; the root's is node 0), and the survivors are compacted
// in order. The result is written back at [l, l + count). A workgroup merges
// the subtrees its invocations reached, one after the other, each round.
// Shared memory and workgroup barriers, not subgroup operations, so the
// window is 32 on every device, whatever its subgroup size, and every device
// builds the same tree: that of host/bvh/hploc_reference.cpp, up to the
// numbering of the nodes (tested). The merge cost (half the area of the
// union) is `precise`: no fused operations, as on the host.
//
// Memory semantics. As in the single pass: a walker's cluster count and
// its clusters are written before its atomicExchange on the split, with
// memoryBarrierBuffer() between (release); the second walker's
// memoryBarrierBuffer() after the exchange (acquire) comes before it reads
// them, and every invocation issues one after the round's barrier, before a
// merge loads them. A merge's clusters are written by all 32 invocations: each issues
// memoryBarrierBuffer() after its writes, then barrier(), and only then
// does the owner exchange on the next split, so its release covers them.
// All shared buffers are coherent. No invocation waits for another
// workgroup; barriers are in workgroup-uniform control flow (every loop and
// branch around one depends only on shared values read after a barrier).
// Two kernels (kernels.cmake): lbvh_hploc, and lbvh_hploc_address with LBVH_DEVICE_ADDRESSES.
#define LBVH_INPUT_BINDING 4
#define LBVH_NODES_BINDING 5
#define LBVH_NODES_QUALIFIER writeonly
#define LBVH_LEAF_TRIANGLES_BINDING 6
#define LBVH_SPLITS_BINDING 7
#define LBVH_CLUSTERS_BINDING 8
#include "lbvh_arrays.glsl"

layout(local_size_x = HPLOC_GROUP_SIZE) in;
layout(std430, binding = 0) readonly buffer Keys { uint keys[]; };
layout(std430, binding = 1) readonly buffer Values { uint sorted_prims[]; };
// As the LBVH's: n - 1 internal nodes, then n leaves; (parent << 1) | slot.
layout(std430, binding = 2) writeonly buffer Parents { uint parents[]; };
layout(std430, binding = 3) coherent buffer NodeCounter { uint allocated_nodes; };

#include "common.glsl"
#include "lbvh_keys.glsl"
#include "lbvh_common.glsl"

// Per invocation, the subtree it asks the workgroup to merge in round r, in
// slot r % 2 (cl | cr << 8 | root << 16 in s_task_counts; 0 for none): a
// fast invocation may write round r + 1's while a slow one still reads
// round r's, with no barrier between.
shared uint s_task_l[2][HPLOC_GROUP_SIZE];
shared uint s_task_split[2][HPLOC_GROUP_SIZE];
shared uint s_task_counts[2][HPLOC_GROUP_SIZE];
// Invocations still walking after round r, counted in slot r % 3: a slot is
// reset two rounds after its last read, so one barrier per round suffices.
shared uint s_walking[3];
// The merge window, double-buffered (compaction writes the other half).
shared uint s_id[2][HPLOC_GROUP_SIZE];
shared vec3 s_lo[2][HPLOC_GROUP_SIZE];
shared vec3 s_hi[2][HPLOC_GROUP_SIZE];
shared uint s_nn[HPLOC_GROUP_SIZE];

float merge_cost(vec3 alo, vec3 ahi, vec3 blo, vec3 bhi) { return precise_half_area(min(alo, blo), max(ahi, bhi)); }

ChildBox cluster_child(uint id, vec3 lo, vec3 hi) {
  uint n = push.count;
  return id < n ? ChildBox(lo, id, hi, 1u) : ChildBox(lo, id - n, hi, 0u);
}

uint parent_slot(uint id) { return id < push.count ? push.count - 1u + id : id - push.count; }

// One subtree's merge, by the whole workgroup (lane = gl_LocalInvocationID.x).
// Returns the number of clusters left (the same in every invocation).
uint merge_subtree(uint l, uint split, uint cl, uint cr, bool root) {
  uint j = gl_LocalInvocationID.x;
  uint m = cl + cr, b = 0u;  // clusters, and the window half that holds them
  if (j < m) {
    uint src = j < cl ? l + j : split + 1u + (j - cl);
    s_id[0][j] = clusters[src].id;
    s_lo[0][j] = clusters[src].lo;
    s_hi[0][j] = clusters[src].hi;
  }
  barrier();
  uint target = root ? 1u : HPLOC_MERGE_THRESHOLD;
  // Two barriers per iteration: after the nearest neighbours, and after the
  // compaction (each invocation finds every survivor's rank from s_nn alone).
  while (m > target) {
    // Nearest neighbour by the strict order (cost, distance, lower index
    // even first, lower index): see hploc::nearest_neighbour.
    uint nn = j;
    if (j < m) {
      float best_cost = 0.0;
      uint best_dist = 0u, best_parity = 0u, best_lower = 0u;
      uint first = j > HPLOC_SEARCH_RADIUS ? j - HPLOC_SEARCH_RADIUS : 0u;
      uint last = min(m - 1u, j + HPLOC_SEARCH_RADIUS);
      for (uint q = first; q <= last; ++q) {
        if (q == j) continue;
        float c = merge_cost(s_lo[b][j], s_hi[b][j], s_lo[b][q], s_hi[b][q]);
        uint dist = q > j ? q - j : j - q, lower = min(j, q), parity = lower & 1u;
        bool better = nn == j || c < best_cost ||
                      (c == best_cost && (dist < best_dist || (dist == best_dist &&
                      (parity < best_parity || (parity == best_parity && lower < best_lower)))));
        if (better) {
          nn = q;
          best_cost = c;
          best_dist = dist;
          best_parity = parity;
          best_lower = lower;
        }
      }
    }
    s_nn[j] = nn;
    barrier();
    // Cluster i survives unless it is the upper one of a mutual pair; the
    // lower one of a pair becomes the new node. Survivors keep their order.
    uint rank = 0u, kept = 0u;
    for (uint i = 0u; i < m; ++i) {
      uint pi = s_nn[i];
      bool survives = !(s_nn[pi] == i && i > pi);
      if (survives && i < j) ++rank;
      if (survives) ++kept;
    }
    if (j < m) {
      uint p = s_nn[j];
      bool mutual = s_nn[p] == j;
      uint id = s_id[b][j];
      vec3 lo = s_lo[b][j], hi = s_hi[b][j];
      if (mutual && j < p) {
        uint pid = s_id[b][p];
        uint index = root && m == 2u ? 0u : atomicAdd(allocated_nodes, 1u) + 1u;
        nodes[index] = BvhNode(ChildBox[2](cluster_child(id, lo, hi), cluster_child(pid, s_lo[b][p], s_hi[b][p])));
        parents[parent_slot(id)] = index << 1;
        parents[parent_slot(pid)] = (index << 1) | 1u;
        if (index == 0u) parents[0] = BVH_EMPTY;
        id = push.count + index;
        lo = min(lo, s_lo[b][p]);
        hi = max(hi, s_hi[b][p]);
      }
      if (!(mutual && j > p)) {  // compaction into the other half of the window
        s_id[1u - b][rank] = id;
        s_lo[1u - b][rank] = lo;
        s_hi[1u - b][rank] = hi;
      }
    }
    barrier();
    m = kept;
    b = 1u - b;
  }
  if (j < m) clusters[l + j] = HplocCluster(s_lo[b][j], s_id[b][j], s_hi[b][j], 0u);
  memoryBarrierBuffer();  // release this invocation's clusters before the owner's next exchange
  barrier();
  return m;
}

void main() {
  uint n = push.count;
  uint lane = gl_LocalInvocationID.x;
  uint k = linear_invocation_id();
  bool walking = k < n;

  vec3 lo = vec3(0.0), hi = vec3(0.0);
  if (walking) {
    GpuTriangle t = input_triangles[sorted_prims[k]];
    leaf_triangles[k] = t;
    lo = min(t.v0.xyz, min(t.v1.xyz, t.v2.xyz));
    hi = max(t.v0.xyz, max(t.v1.xyz, t.v2.xyz));
    clusters[k] = HplocCluster(lo, k, hi, 0u);
  }
  if (n == 1u) {  // a single triangle: the root's pair holds one leaf (uniform: no barrier below)
    if (k == 0u) {
      nodes[0] = BvhNode(ChildBox[2](ChildBox(lo, 0u, hi, 1u), ChildBox(vec3(0.0), BVH_EMPTY, vec3(0.0), 0u)));
      parents[0] = 0u;
    }
    return;
  }

  int l = int(k), r = int(k);
  uint count = 1u;  // clusters of the subtree held
  int delta_left = -1, delta_right = -1;
  if (walking) {
    uvec2 key_k = key_at(int(k));
    delta_left = delta(int(k), key_k, int(k) - 1);
    delta_right = delta(int(k), key_k, int(k) + 1);
  }
  if (lane == 0u) s_walking[0] = s_walking[1] = s_walking[2] = 0u;
  barrier();
  for (uint round = 0u;; ++round) {
    // ---- one step of the walk per invocation still walking ----
    uint task_counts = 0u, task_split = 0u;
    if (walking) {
      bool left_child = l == 0 || (r != int(n) - 1 && delta_right > delta_left);
      int split = left_child ? r : l - 1;
      if (left_child) splits[split].left_clusters = count;
      else splits[split].right_clusters = count;
      memoryBarrierBuffer();  // release: the count and the clusters before the exchange
      uint other = atomicExchange(splits[split].far_end, uint(left_child ? l : r));
      if (other == BVH_EMPTY) {
        walking = false;  // first arrival: the sibling's walker goes on
      } else {
        memoryBarrierBuffer();  // acquire: the sibling's count and clusters after the exchange
        uint cl = left_child ? count : splits[split].left_clusters;
        uint cr = left_child ? splits[split].right_clusters : count;
        if (left_child) {
          r = int(other);
          delta_right = r + 1 < int(n) ? delta(r, key_at(r), r + 1) : -1;
        } else {
          l = int(other);
          delta_left = l > 0 ? delta(l, key_at(l), l - 1) : -1;
        }
        uint size = uint(r - l + 1);
        bool root = size == n;
        if (size > HPLOC_MERGE_THRESHOLD || root) {
          task_counts = cl | (cr << 8) | (root ? 1u << 16 : 0u);
          task_split = uint(split);
        } else {
          count = cl + cr;  // [l, r] unmerged: its leaves, in order
        }
        if (root) walking = false;  // done once the workgroup has merged it below
      }
    }
    uint slot = round % 2u;
    s_task_l[slot][lane] = uint(l);
    s_task_split[slot][lane] = task_split;
    s_task_counts[slot][lane] = task_counts;
    if (walking) atomicAdd(s_walking[round % 3u], 1u);
    if (lane == 0u) s_walking[(round + 1u) % 3u] = 0u;  // last read two rounds ago
    barrier();
    // Acquire for every invocation: the merges below load clusters that
    // other workgroups wrote (only the owners acquired, after their exchange;
    // barrier() orders shared memory only).
    memoryBarrierBuffer();
    // ---- the workgroup merges each subtree reached this round ----
    for (uint t = 0u; t < HPLOC_GROUP_SIZE; ++t) {
      uint counts = s_task_counts[slot][t];
      if (counts == 0u) continue;  // uniform: a shared value after a barrier
      uint m = merge_subtree(s_task_l[slot][t], s_task_split[slot][t], counts & 0xFFu, (counts >> 8) & 0xFFu,
                             (counts >> 16) != 0u);
      if (lane == t) count = m;
    }
    // ---- go on while any invocation of the workgroup walks ----
    if (s_walking[round % 3u] == 0u) break;  // uniform: counted before this round's barrier
  }
}
