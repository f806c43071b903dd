// GPU refit: the boxes of a built LBVH recomputed bottom-up for moved
// vertices, the topology (nodes' children, leaf order) kept. It runs the
// build's own box pass (lbvh_fit_boxes.comp) over the new triangles, so a
// refitted tree holds exactly the boxes of its triangles' new positions
// (tested against the CPU reference's fit_boxes). Only for trees whose
// parent links the builder kept: the GPU builders (build_bvh with
// keep_refit_topology) and binary layout.
#pragma once
#include <cstdint>

#include "gpu/gpu_accel.hpp"
#include "gpu/lbvh_passes.hpp"

namespace vkrt {

// What a refit needs beside the BVH, kept from its build.
struct RefitTopology {
  Buffer prim_ids;  // leaf order -> scene primitive id (the sorted values)
  Buffer parents;   // 2n - 1 links (lbvh.h: internal nodes, then leaves)
  Buffer counters;  // n - 1 arrival counters, zeroed by each refit
};

struct RefitTiming {
  double host_ms = 0;  // submit to finish, wall time
  double gpu_ms = 0;   // the pass (timestamps)
};

class RefitPass {
 public:
  explicit RefitPass(Context& context);
  // `input`: the moved triangles in scene order (upload_lbvh_input), as many
  // as `bvh` holds. Rewrites the node boxes and the leaf-ordered triangles.
  RefitTiming refit(GpuAccel& bvh, const RefitTopology& topology, const Buffer& input);

 private:
  Context& context_;
  FitBoxesPass fit_;
};

}  // namespace vkrt
