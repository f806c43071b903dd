// Test helpers for the acceleration structures other than the BVH
// (accel/accel.hpp): validate a built structure's host form, and trace
// rays through it exactly against the double-precision reference.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "gpu/build_structure.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/brute_force.hpp"

namespace vkrt::test {

// none, grid, octree, kdtree, kdtree-ropes.
std::vector<Accel> cell_structures();

// Builds `kind` (host form kept) and returns its validator's problems
// (empty when valid; the brute force has none).
std::vector<std::string> validate_structure(const BuiltStructure& built, std::span<const glm::vec3> positions);

// Builds `kind` over the positions, validates it (ASSERT-style: fails the
// test), traces `rays` closest hit and any hit, and expects zero false
// misses, false hits and wrong primitives against the reference, any hit
// exactly where the closest hit hits, no stack overflow, and the same hits
// bit for bit through bindings and through device addresses. Returns the
// closest-hit comparison and (through `closest`) the hits.
HitComparison expect_exact_structure(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                     Accel kind, const StructureOptions& options = {},
                                     std::vector<Hit>* closest = nullptr);

}  // namespace vkrt::test
