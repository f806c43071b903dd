// The pose pass (shaders/pose_vertices.comp, shaders/shared/deform.h): a
// deforming scene (scene/deformation.hpp) posed on the GPU. Its vertices,
// morph deltas and corners are uploaded once (PoseInputs); each frame the
// host's pose (matrices and morph weights) is uploaded and one dispatch
// writes the scene's triangles in scene order, as the LBVH builders
// (build_gpu_bvh) and RefitPass read them.
#pragma once
#include <cstdint>

#include "scene/deformation.hpp"
#include "vk/buffer.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {

struct PoseInputs {
  Buffer vertices, deltas, corners;  // uploaded once
  Buffer matrices, weights;          // rewritten each frame
  uint32_t triangle_count = 0;
  uint32_t matrix_count = 0, weight_count = 0;
};

struct PoseTiming {
  double upload_ms = 0;  // the frame's matrices and weights, wall time
  double host_ms = 0;    // the dispatch, submit to finish, wall time
  double gpu_ms = 0;     // the dispatch (timestamps)
};

class PosePass {
 public:
  explicit PosePass(Context& context);
  PoseInputs upload(const Deformation& deformation);
  // Writes the posed triangles (triangle_count GpuTriangles) into `triangles`.
  PoseTiming pose(PoseInputs& inputs, const DeformPose& pose, const Buffer& triangles);

 private:
  Context& context_;
  ComputePipeline pipeline_;
};

// A device buffer for `n` posed triangles (the pose pass's output, a build's input).
Buffer make_triangle_buffer(Context& context, uint32_t n);

}  // namespace vkrt
