// The GPU LBVH builder: bounds -> Morton codes -> radix sort -> hierarchy
// and boxes, recorded into one command buffer with no host round trip. The
// hierarchy is built either in one bottom-up pass (Apetrei 2014) or by
// Karras's 2012 parallel pass followed by a bottom-up box pass; both give
// the same nodes bit for bit. Output in the traversal's node layout (bvh_node.h):
// n - 1 nodes (one for n = 1), leaves of one triangle each, triangles in
// Morton order with their primitive ids.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "gpu/gpu_accel.hpp"
#include "gpu/kernel_cache.hpp"
#include "gpu/lbvh_hierarchy.hpp"
#include "gpu/lbvh_passes.hpp"
#include "gpu/radix_sort.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

// Where to stop (tests compare each stage with its CPU reference). Karras:
// after the Karras hierarchy, before its boxes (LbvhHierarchy::Karras only).
enum class LbvhStage { Morton, Sort, Karras, Complete };


// Every buffer of a build, so that tests can read each stage's output.
struct LbvhBuffers {
  Buffer bounds;          // LbvhBounds
  Buffer keys;            // Morton codes (sorted after the sort stage)
  Buffer values;          // primitive ids (sorted with the keys)
  RadixSortScratch sort;
  Buffer parents;         // 2n - 1: internal nodes, then leaves
  Buffer counters;        // n - 1: arrival counters of the box pass, or the single pass's far ends
  GpuAccel bvh;             // nodes and leaf-ordered triangles
  // H-PLOC only: n - 1 HplocSplit, n HplocCluster, and the node counter.
  Buffer hploc_splits, hploc_clusters, hploc_node_counter;
  // With a leaf collapse: its n - 1 records, and the tree before it (one
  // triangle per leaf; `parents` and `values` describe that one).
  Buffer collapse_nodes;
  GpuAccel uncollapsed;
};

struct LbvhTiming {
  double host_ms = 0;  // submit to finish, wall time
  double gpu_ms = 0;   // sum of the passes (timestamps)
  std::vector<std::pair<std::string, double>> passes;
};

class LbvhBuilder {
 public:
  explicit LbvhBuilder(Context& context);

  // `input` holds n GpuTriangles in scene order (primitive id in v0.w, no -0).
  // max_leaf_size > 1 (H-PLOC only): the leaf collapse after the build
  // (LeafCollapsePass; bvh then holds the collapsed tree, triangles in its
  // depth-first order).
  LbvhBuffers build(const Buffer& input, uint32_t n, uint32_t morton_bits, LbvhHierarchy hierarchy,
                    LbvhTiming* timing = nullptr, LbvhStage stop_after = LbvhStage::Complete,
                    uint32_t max_leaf_size = 1);

  // Device bytes that build() allocates for these arguments (every buffer
  // of LbvhBuffers, as requested), not counting the input: build_bvh refuses
  // a scene whose build would not fit the device's memory before any GPU
  // work (tested equal to the buffers' sizes).
  uint64_t device_bytes(uint32_t n, uint32_t morton_bits, LbvhHierarchy hierarchy, uint32_t max_leaf_size = 1) const;

  // The pipelines a build with these arguments dispatches, described (for
  // warm_up_pipelines: lavapipe compiles them in parallel ahead of the build).
  std::vector<PipelineDesc> pipelines(uint32_t morton_bits, LbvhHierarchy hierarchy, uint32_t max_leaf_size = 1) const;

 private:
  Context& context_;
  LbvhBoundsPass bounds_;
  MortonPass morton_;
  RadixSort sort_;
  KarrasPass karras_;
  FitBoxesPass fit_;
  SinglePassLbvhPass single_pass_;
  HplocPass hploc_;
  LeafCollapsePass collapse_;
};

// Scene-order input triangles for the builder: canonical (-0 -> +0) positions, id in v0.w.
Buffer upload_lbvh_input(Context& context, std::span<const glm::vec3> positions);

}  // namespace vkrt
