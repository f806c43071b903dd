// The pose pass (shaders/pose_vertices.comp, pose_gather.comp,
// shaders/shared/deform.h): a deforming scene (scene/deformation.hpp)
// posed on the GPU. Its vertices, morph deltas and corners are uploaded
// once (PoseInputs); each frame the host's pose (matrices and morph
// weights) is uploaded, one dispatch poses each vertex once, and a second
// gathers the triangles: in scene order, as the LBVH builders
// (build_gpu_bvh) and RefitPass read them, or in a tree's leaf order (its
// refit topology's prim_ids), straight into the tree's triangle array for
// the level-order refit (gpu/level_refit.hpp).
#pragma once
#include <cstdint>

#include "scene/deformation.hpp"
#include "vk/buffer.hpp"
#include "vk/compute_pipeline.hpp"
#include "vk/gpu_timer.hpp"

namespace vkrt {

struct PoseInputs {
  Buffer vertices, deltas, corners;  // uploaded once
  Buffer matrices, weights;          // rewritten each frame
  Buffer staging;                    // host-visible: the frame's matrices, then its weights at weights_offset
  uint64_t weights_offset = 0;
  Buffer posed;                      // the posed vertices (vec4), between the two dispatches
  Buffer normal_deltas, posed_normals;  // Deformation::normals: its NORMAL deltas, the posed normals
  bool normals = false;
  uint32_t vertex_count = 0;
  uint32_t triangle_count = 0;
  uint32_t matrix_count = 0, weight_count = 0;
};

struct PoseTiming {
  double upload_ms = 0;  // the frame's matrices and weights made and written to staging memory, wall time
  double host_ms = 0;    // the dispatches, submit to finish, wall time
  double gpu_ms = 0;     // both dispatches (timestamps)
};

class PosePass {
 public:
  explicit PosePass(Context& context);
  PoseInputs upload(const Deformation& deformation);
  // Writes the posed triangles (triangle_count GpuTriangles) into `triangles`.
  // `leaf_order`: triangle k is primitive leaf_order[k]; none: primitive k.
  // `corner_normals` (a deformation with normals): 3 posed unit normals per
  // triangle in scene order (vec4, as the renderer's shading reads them).
  PoseTiming pose(PoseInputs& inputs, const DeformPose& pose, const Buffer& triangles,
                  const Buffer* leaf_order = nullptr, const Buffer* corner_normals = nullptr);
  const ComputePipeline& vertices_pipeline() const { return vertices_; }
  const ComputePipeline& gather_pipeline() const { return gather_; }

 private:
  Context& context_;
  ComputePipeline vertices_;
  ComputePipeline gather_;
  GpuTimer timer_;  // kept: a playing animation poses every frame (no query pool made per frame)
};

// A device buffer for `n` posed triangles (the pose pass's output, a build's input).
Buffer make_triangle_buffer(Context& context, uint32_t n);

}  // namespace vkrt
