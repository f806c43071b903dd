#include "scene/deformation.hpp"

#include <cmath>

namespace vkrt {

std::vector<glm::dvec3> pose_corners(const Deformation& d, const DeformPose& pose) {
  std::vector<glm::dvec3> posed(d.vertices.size());
  std::vector<bool> done(d.vertices.size(), false);
  std::vector<glm::dvec3> out;
  out.reserve(d.corners.size());
  for (uint32_t c : d.corners) {
    if (!done[c]) {
      const gpu::GpuDeformVertex& v = d.vertices[c];
      glm::dvec3 p(v.rest);
      for (uint32_t t = 0; t < v.morph.y; ++t) {
        const double w = pose.weights[v.morph.z + t];
        if (w != 0.0) p += w * glm::dvec3(d.deltas[v.morph.x + t]);
      }
      glm::dmat4 s(0.0);
      double sum = 0;
      for (int set = 0; set < 2; ++set)
        for (int k = 0; k < 4; ++k) {
          const double w = set == 0 ? v.weights0[k] : v.weights1[k];
          if (w == 0.0) continue;
          s += w * pose.matrices[set == 0 ? v.joints0[k] : v.joints1[k]];
          sum += w;
        }
      if (sum != 0.0 && std::isfinite(sum)) p = glm::dvec3((s / sum) * glm::dvec4(p, 1.0));
      posed[c] = p;
      done[c] = true;
    }
    out.push_back(posed[c]);
  }
  return out;
}

std::vector<gpu::GpuPoseMatrix> pose_matrices(const DeformPose& pose) {
  std::vector<gpu::GpuPoseMatrix> out(pose.matrices.size());
  for (size_t i = 0; i < out.size(); ++i)
    for (int r = 0; r < 3; ++r) {
      const glm::dmat4& m = pose.matrices[i];
      out[i].rows[r] = glm::vec4(float(m[0][r]), float(m[1][r]), float(m[2][r]), float(m[3][r]));
    }
  return out;
}

std::vector<float> pose_weights(const DeformPose& pose) {
  return std::vector<float>(pose.weights.begin(), pose.weights.end());
}

}  // namespace vkrt
