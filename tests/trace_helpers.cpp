#include "trace_helpers.hpp"

#include <cstring>

#include <gtest/gtest.h>

#include "gpu/wide_encode_pass.hpp"
#include "test_support.hpp"

namespace vkrt::test {

std::vector<BvhConfig> all_bvh_configs() {
  std::vector<BvhConfig> out;
  for (BuilderKind b : all_builders())
    for (Accel l : bvh_layouts()) out.push_back({b, l});
  return out;
}

BuiltBvh build_config(const Scene& scene, BvhConfig config) {
  BuiltBvh built = build_bvh(context(), scene, config.builder);
  encode_layout(context(), scene, built, config.layout);
  return built;
}

HitComparison expect_exact_trace(std::span<const glm::vec3> positions, const GpuAccel& bvh,
                                 std::span<const Ray> rays, const TwoLevelDeviation& deviation) {
  return expect_exact_trace(positions, bvh, rays, trace_reference_bvh(positions, rays), deviation);
}

HitComparison expect_exact_trace(std::span<const glm::vec3> positions, const GpuAccel& bvh,
                                 std::span<const Ray> rays, const std::vector<RefHit>& ref,
                                 const TwoLevelDeviation& deviation) {
  if (ref.size() != rays.size()) {
    ADD_FAILURE() << "the reference has " << ref.size() << " hits for " << rays.size() << " rays";
    return {};
  }
  TracePass pass(context());
  TraceResult closest = pass.trace(bvh, rays, false);
  TraceResult any = pass.trace(bvh, rays, true);
  EXPECT_EQ(closest.stats.stack_overflows, 0u);
  EXPECT_EQ(any.stats.stack_overflows, 0u);

  HitComparison cmp;
  uint64_t any_disagree = 0;
  int reported = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    uint64_t bad_before = cmp.false_miss + cmp.false_hit + cmp.wrong_prim;
    compare_hit(positions, rays[i], closest.hits[i], ref[i], cmp, deviation.at(rays[i]));
    if (cmp.false_miss + cmp.false_hit + cmp.wrong_prim > bad_before && reported++ < 5) {
      const Ray& r = rays[i];
      ADD_FAILURE() << "ray " << i << " o=(" << r.origin_tmin.x << ", " << r.origin_tmin.y << ", " << r.origin_tmin.z
                    << ") d=(" << r.dir_tmax.x << ", " << r.dir_tmax.y << ", " << r.dir_tmax.z << ") tmin "
                    << r.origin_tmin.w << ": ours prim " << closest.hits[i].prim << " t " << closest.hits[i].t
                    << ", reference prim " << ref[i].prim << " t " << ref[i].t << " margin " << ref[i].margin;
    }
    // Any-hit runs the same float tests, so it finds a hit exactly when closest-hit does.
    bool any_hit = any.hits[i].prim != gpu::HIT_NONE, closest_hit = closest.hits[i].prim != gpu::HIT_NONE;
    if (any_hit != closest_hit) ++any_disagree;
  }
  EXPECT_TRUE(cmp.exact()) << cmp.summary();
  EXPECT_EQ(any_disagree, 0u) << "any-hit and closest-hit disagree on whether a ray hits";
  // And the occluder any-hit names is one the ray hits (compare_occlusion).
  HitComparison occlusion;
  for (size_t i = 0; i < rays.size(); ++i)
    compare_occlusion(positions, rays[i], any.hits[i], ref[i], occlusion, deviation.at(rays[i]));
  EXPECT_TRUE(occlusion.exact()) << "any hit: " << occlusion.summary();
  // The kernel reading through device addresses returns the same hits, bit
  // for bit, as the one reading through bindings.
  if (context().device_addresses_enabled()) {
    TraceResult other = pass.trace(bvh, rays, false, TraceAccess::Bindings);
    TraceResult addressed = pass.trace(bvh, rays, false, TraceAccess::Addresses);
    size_t differ = 0;
    for (size_t i = 0; i < rays.size(); ++i)
      differ += std::memcmp(&other.hits[i], &addressed.hits[i], sizeof(Hit)) != 0;
    EXPECT_EQ(differ, 0u) << "hits through bindings and through device addresses differ";
  }
  // The subgroup-packet kernel (binary layout) against the same reference:
  // zero false misses, false hits and wrong primitives (a lane may test a
  // leaf its own path would have culled, so a tie may go another way), and
  // any-hit rays occluded exactly where its closest-hit rays hit.
  if (bvh.accel == Accel::Bvh2 && !bvh.two_level()) {
    TraceResult packets = pass.trace(bvh, rays, false, TraceAccess::Bindings, TraceKernel::Packet);
    TraceResult packets_any = pass.trace(bvh, rays, true, TraceAccess::Bindings, TraceKernel::Packet);
    EXPECT_EQ(packets.stats.stack_overflows, 0u);
    HitComparison packet_cmp;
    size_t occlusion_differs = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      compare_hit(positions, rays[i], packets.hits[i], ref[i], packet_cmp);
      occlusion_differs += (packets.hits[i].prim != gpu::HIT_NONE) != (packets_any.hits[i].prim != gpu::HIT_NONE);
    }
    EXPECT_TRUE(packet_cmp.exact()) << "packet kernel: " << packet_cmp.summary();
    EXPECT_EQ(occlusion_differs, 0u) << "the packet kernel's any-hit and closest-hit disagree on whether a ray hits";
  }
  return cmp;
}

HitComparison expect_exact_trace(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                 BuilderKind builder) {
  return expect_exact_trace(positions, rays, builder, trace_reference_bvh(positions, rays));
}

HitComparison expect_exact_trace(std::span<const glm::vec3> positions, std::span<const Ray> rays,
                                 BuilderKind builder, const std::vector<RefHit>& ref) {
  Scene scene;
  scene.positions.assign(positions.begin(), positions.end());
  BuiltBvh built = build_bvh(context(), scene, builder);
  HitComparison binary = expect_exact_trace(positions, built.gpu, rays, ref);
  for (Accel layout : {Accel::Bvh4, Accel::Bvh8}) {
    SCOPED_TRACE(accel_name(layout));
    const WideBvh wide = wide_bvh_of(context(), scene, built, layout);
    const auto problems = validate_wide_bvh(wide, positions);
    EXPECT_TRUE(problems.empty()) << problems.front();
    expect_exact_trace(positions, upload_wide_bvh(context(), positions, wide), rays, ref);
    if (is_gpu_builder(builder)) {  // and the GPU encoder's wide BVH of it
      SCOPED_TRACE("GPU encoder");
      BuiltBvh rebuilt = build_bvh(context(), scene, builder);
      encode_layout(context(), scene, rebuilt, layout);
      // The GPU encoder, except where collapsed leaves need the host's
      // grouping (hploc): then encode_layout fell back to the host.
      if (builder_info(builder).max_leaf_size == 1) EXPECT_EQ(rebuilt.encoder, "gpu");
      if (rebuilt.encoder != "gpu") continue;
      const WideBvh gpu_wide = download_wide_bvh(context(), rebuilt.gpu, rebuilt.wide_depth);
      const auto gpu_problems = validate_wide_bvh(gpu_wide, positions);
      EXPECT_TRUE(gpu_problems.empty()) << gpu_problems.front();
      expect_exact_trace(positions, rebuilt.gpu, rays, ref);
    }
  }
  return binary;
}

}  // namespace vkrt::test
