// Per-primitive builder inputs: one box and one centroid per triangle.
#include "bvh/bvh.hpp"
#include "check.hpp"

namespace vkrt {

// The centroid is the centre of the triangle's box (as in pbrt-v4's BVH
// builder), not the vertex mean: it always lies inside the box, so a builder
// that partitions by centroid never sees a centroid outside its node's box.
BuildInput make_build_input(std::span<const glm::vec3> positions) {
  CHECK_MSG(positions.size() % 3 == 0, "positions must hold 3 vertices per triangle");
  const size_t n = positions.size() / 3;
  CHECK_MSG(n < gpu::BVH_EMPTY, "too many triangles for 32-bit primitive ids");
  BuildInput input;
  input.boxes.resize(n);
  input.centroids.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Bounds b;
    b.grow(positions[3 * i + 0]);
    b.grow(positions[3 * i + 1]);
    b.grow(positions[3 * i + 2]);
    input.boxes[i] = b;
    input.centroids[i] = b.centre();
  }
  return input;
}

}  // namespace vkrt
