// A deforming scene (issue 23): what the glTF loader keeps, beside the
// posed triangles, for posing the scene again at other times without
// reloading it: each mesh instance's vertices as the file gives them (rest
// positions, POSITION morph deltas, joints and weights), the scene's
// triangle corners as indices into them (the primitive order of
// docs/architecture.md, the triangles dropped at load left out), and the
// animation, evaluated on the host per frame into matrices and morph
// weights. The GPU pose pass (gpu/pose_pass.hpp) moves the vertices in
// float; pose_corners here, in double, is its reference and the loader's
// own pose (`--time T` loads the scene that pose_corners gives at T).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "deform.h"

namespace vkrt {

// One instant of the animation, in double: per matrix slot, the object-to-
// world transform (a rigid instance's node world transform, or a skin's
// joint matrix: the joint's global transform times its inverse bind
// matrix), and the morph weights of every instance.
struct DeformPose {
  double time = 0;
  std::vector<glm::dmat4> matrices;
  std::vector<double> weights;
};

struct Deformation {
  std::vector<gpu::GpuDeformVertex> vertices;
  std::vector<glm::vec4> deltas;   // POSITION morph deltas, xyz
  // The scene carries normals (Scene::normals): each vertex's file normal
  // (GpuDeformVertex::normal) and NORMAL morph deltas beside `deltas`.
  bool normals = false;
  std::vector<glm::vec4> normal_deltas;
  std::vector<uint32_t> corners;   // 3 per scene triangle: indices into vertices
  uint32_t matrix_count = 0;
  uint32_t weight_count = 0;
  uint32_t skinned_instances = 0;  // instances posed by a skin (the others by their node)
  uint32_t morphed_instances = 0;  // instances with POSITION morph targets
  // Per mesh instance (the scene's order, as Scene::instances'), its matrix
  // slot in a pose: its node's world transform (times its
  // EXT_mesh_gpu_instancing TRS); UINT32_MAX for a skinned one.
  std::vector<uint32_t> instance_slots;
  // Whether the animation moves instances rigidly only (no skin, no morph
  // target): a two-level scene then plays by its top level alone
  // (gpu/rigid_instances.hpp).
  bool rigid() const { return skinned_instances == 0 && morphed_instances == 0; }
  // The animation that pose_at plays ("animation 0 'Walk'", "all 3
  // animations") and its keys' range.
  std::string animation;
  double start = 0, end = 0;
  // The pose at time t, seconds (channels clamp outside their keys).
  std::function<DeformPose(double)> pose_at;

  uint32_t triangle_count() const { return uint32_t(corners.size() / 3); }
};

// The reference: every corner (3 per triangle) posed in double, exactly as
// the loader poses them: p = rest + sum_t w_t delta_t (targets in order,
// weights 0 skipped), then p' = (sum_k w_k M[j_k] / sum_k w_k) (p, 1) over
// JOINTS_0 then JOINTS_1 (a sum of 0 or not finite: p' = p).
std::vector<glm::dvec3> pose_corners(const Deformation& deformation, const DeformPose& pose);

// The pose's matrices as the pose pass reads them (float 3x4 rows), and its weights in float.
std::vector<gpu::GpuPoseMatrix> pose_matrices(const DeformPose& pose);
std::vector<float> pose_weights(const DeformPose& pose);

}  // namespace vkrt
