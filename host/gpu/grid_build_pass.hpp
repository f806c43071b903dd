// The regular grid built on the GPU (shaders/grid_*.comp): the grid's frame
// from the host (accel/grid.hpp grid_frame: the scene's box and the
// resolution), then count (an atomic add per triangle and cell), an
// exclusive scan of the counts (per block, the block totals, the offsets
// added) and scatter (each triangle copied into its cells at an atomic
// cursor). One read-back between the scan and the scatter: the number of
// references, to allocate the triangle array. The cells are the host
// build's, cell for cell (tested); the order within a cell is the atomics'.
#pragma once
#include <memory>
#include <span>

#include "accel/grid.hpp"
#include "gpu/gpu_accel.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

struct GridBuildResult {
  GpuAccel gpu;            // structure Grid: cells, triangles in cell order, structure_params
  Grid frame;            // lo, cell_size, res (no cells)
  uint64_t refs = 0;
  double host_ms = 0;    // wall time, upload of the triangles included
  double gpu_ms = 0;     // timestamps of the passes
};

class GridBuildPass {
 public:
  explicit GridBuildPass(Context& context);
  ~GridBuildPass();
  GridBuildResult build(std::span<const glm::vec3> positions, float lambda);

 private:
  Context& context_;
  std::unique_ptr<ComputePipeline> count_, scan_blocks_, scan_sums_, scan_add_, scatter_;
};

}  // namespace vkrt
