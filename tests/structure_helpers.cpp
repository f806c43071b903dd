#include "structure_helpers.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vkrt::test {

std::vector<Accel> cell_structures() {
  return {Accel::None, Accel::Grid, Accel::Octree, Accel::KdTree,
          Accel::KdRopes};
}

std::vector<std::string> validate_structure(const BuiltStructure& built, std::span<const glm::vec3> positions) {
  switch (built.kind) {
    case Accel::Grid: return validate_grid(*built.grid, positions);
    case Accel::Octree: return validate_octree(*built.octree, positions);
    case Accel::KdTree: return validate_kdtree(*built.kdtree, positions);
    case Accel::KdRopes: {
      auto p = validate_kdtree(*built.kdtree, positions);
      auto r = validate_kd_ropes(*built.kdtree, built.ropes);
      p.insert(p.end(), r.begin(), r.end());
      return p;
    }
    default: return {};
  }
}

HitComparison expect_exact_structure(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                     Accel kind, const StructureOptions& options, std::vector<Hit>* closest_out) {
  SCOPED_TRACE(accel_name(kind));
  Scene scene;
  scene.positions.assign(positions.begin(), positions.end());
  scene.material_ids.assign(scene.positions.size() / 3, 0);
  const BuiltStructure built = build_structure(context(), scene, kind, DEFAULT_BUILDER, options, true);
  const auto problems = validate_structure(built, positions);
  EXPECT_TRUE(problems.empty()) << problems.front();
  TracePass pass(context());
  const TraceResult closest = pass.trace(built.device(), rays, false);
  const TraceResult any = pass.trace(built.device(), rays, true);
  EXPECT_EQ(closest.stats.stack_overflows, 0u);
  EXPECT_EQ(any.stats.stack_overflows, 0u);
  const std::vector<RefHit> ref = trace_reference_bvh(positions, rays);
  HitComparison cmp;
  uint64_t any_disagree = 0;
  int reported = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const uint64_t bad_before = cmp.false_miss + cmp.false_hit + cmp.wrong_prim;
    compare_hit(positions, rays[i], closest.hits[i], ref[i], cmp);
    if (cmp.false_miss + cmp.false_hit + cmp.wrong_prim > bad_before && reported++ < 5) {
      const Ray& r = rays[i];
      ADD_FAILURE() << "ray " << i << " o=(" << r.origin_tmin.x << ", " << r.origin_tmin.y << ", " << r.origin_tmin.z
                    << ") d=(" << r.dir_tmax.x << ", " << r.dir_tmax.y << ", " << r.dir_tmax.z << ") tmin "
                    << r.origin_tmin.w << ": ours prim " << closest.hits[i].prim << " t " << closest.hits[i].t
                    << ", reference prim " << ref[i].prim << " t " << ref[i].t << " margin " << ref[i].margin;
    }
    any_disagree += (any.hits[i].prim != gpu::HIT_NONE) != (closest.hits[i].prim != gpu::HIT_NONE);
  }
  EXPECT_TRUE(cmp.exact()) << cmp.summary();
  EXPECT_EQ(any_disagree, 0u) << "any-hit and closest-hit disagree on whether a ray hits";
  if (context().device_addresses_enabled()) {
    const TraceResult addressed = pass.trace(built.device(), rays, false, TraceAccess::Addresses);
    size_t differ = 0;
    for (size_t i = 0; i < rays.size(); ++i) differ += std::memcmp(&closest.hits[i], &addressed.hits[i], sizeof(Hit)) != 0;
    EXPECT_EQ(differ, 0u) << "hits through bindings and through device addresses differ";
  }
  if (closest_out) *closest_out = closest.hits;
  return cmp;
}

}  // namespace vkrt::test
