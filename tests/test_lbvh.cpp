// The GPU LBVH builder, pass by pass, bit for bit against its CPU reference
// (host/bvh/lbvh_reference.cpp), which is itself checked against the golden
// values of ../shared/HARD_CASES.md first.
#include <algorithm>
#include <filesystem>
#include <cstring>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "bvh/lbvh_reference.hpp"
#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/lbvh_pipeline.hpp"
#include "vk/compute_pipeline.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

using glm::vec3;

// ---- The reference itself ---------------------------------------------------
TEST(LbvhReference, GoldenDeltaValues) {
  std::vector<uint64_t> codes = {0, 1, 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144};
  EXPECT_EQ(lbvh::delta(codes, 0, 1, 32), 31);
  EXPECT_EQ(lbvh::delta(codes, 1, 2, 32), 62);
  EXPECT_EQ(lbvh::delta(codes, 0, -1, 32), -1);
  EXPECT_EQ(lbvh::delta(codes, 12, 13, 32), -1);
}

// Karras 2012, fig. 3: eight 5-bit keys.
const std::vector<uint64_t> KARRAS_KEYS = {0b00001, 0b00010, 0b00100, 0b00101, 0b10011, 0b11000, 0b11001, 0b11110};
const char* KARRAS_PREORDER = "I0 I3 I1 L0 L1 I2 L2 L3 I4 L4 I5 I6 L5 L6 L7";

std::string preorder(const std::vector<BvhNode>& nodes) {
  std::string out;
  std::vector<std::pair<uint32_t, bool>> stack{{0u, false}};
  while (!stack.empty()) {
    auto [ref, leaf] = stack.back();
    stack.pop_back();
    out += (out.empty() ? "" : " ") + std::string(leaf ? "L" : "I") + std::to_string(ref);
    if (leaf) continue;
    for (int c = 1; c >= 0; --c) stack.push_back({nodes[ref].child[c].ref, nodes[ref].child[c].count != 0});
  }
  return out;
}

TEST(LbvhReference, KarrasExampleTopology) {
  EXPECT_EQ(preorder(lbvh::karras_topology(KARRAS_KEYS, 32).nodes), KARRAS_PREORDER);
}

// The agglomerative walk (Apetrei 2014) builds Karras's tree with Karras's
// numbering: on the paper's example, on random codes with many duplicates
// (the index tie-break), and on all-equal codes.
TEST(LbvhReference, AgglomerativeWalkEqualsKarras) {
  EXPECT_EQ(preorder(lbvh::agglomerative_topology(KARRAS_KEYS, 32).nodes), KARRAS_PREORDER);
  std::mt19937_64 rng(3);
  for (uint32_t n : {1u, 2u, 3u, 4u, 5u, 17u, 1000u, 4097u}) {
    for (uint64_t range : {uint64_t(3), uint64_t(1) << 30, ~uint64_t(0) >> 1}) {
      std::vector<uint64_t> codes(n);
      for (auto& c : codes) c = rng() % range;
      std::sort(codes.begin(), codes.end());
      for (uint32_t key_bits : {32u, 64u}) {
        if (key_bits == 32 && range > (uint64_t(1) << 30)) continue;
        lbvh::Topology karras = lbvh::karras_topology(codes, key_bits);
        lbvh::Topology walk = lbvh::agglomerative_topology(codes, key_bits);
        EXPECT_EQ(walk.parents, karras.parents) << n << " codes below " << range;
        ASSERT_EQ(walk.nodes.size(), karras.nodes.size());
        EXPECT_EQ(std::memcmp(walk.nodes.data(), karras.nodes.data(), walk.nodes.size() * sizeof(BvhNode)), 0)
            << n << " codes below " << range;
      }
    }
  }
}

TEST(LbvhReference, GoldenMortonCodes) {
  EXPECT_EQ(lbvh::interleave(0, 0, 0, 10), 0u);
  EXPECT_EQ(lbvh::interleave(1023, 1023, 1023, 10), 0x3fffffffu);
  EXPECT_EQ(lbvh::interleave(0, 0, 1023, 10), 0x9249249u);
  EXPECT_EQ(lbvh::interleave(1023, 1023, 0, 10), 0x36db6db6u);
  uint32_t m21 = (1u << 21) - 1;
  EXPECT_EQ(lbvh::interleave(m21, m21, m21, 21), 0x7fffffffffffffffull);
  EXPECT_EQ(lbvh::interleave(0, 0, m21, 21), 0x1249249249249249ull);
  EXPECT_EQ(lbvh::interleave(m21, m21, 0, 21), 0x6db6db6db6db6db6ull);
  EXPECT_EQ(lbvh::quantize(1.0f, 0.0f, 1024.0f, 10), 1023u);  // the upper bound stays in its axis
}

TEST(LbvhReference, ReferenceBvhIsValid) {
  for (uint32_t n : {0u, 1u, 2u, 3u, 19u, 2001u}) {
    auto p = test::random_triangles(n, n);
    for (uint32_t bits : {30u, 63u}) {
      Bvh bvh = lbvh::build_reference(p, bits);
      auto problems = validate_bvh(bvh, make_build_input(p));
      EXPECT_TRUE(problems.empty()) << n << " triangles: " << problems.front();
    }
  }
}

// ---- GPU passes against the reference ---------------------------------------
template <typename T>
std::vector<T> read(const Buffer& b, size_t count) { return download<T>(test::context(), b, count); }

std::vector<uint64_t> read_keys(Context& ctx, const Buffer& b, uint32_t n, uint32_t bits) {
  if (bits == 63) return download<uint64_t>(ctx, b, n);
  auto k = download<uint32_t>(ctx, b, n);
  return {k.begin(), k.end()};
}

bool same_bytes(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

// Builds on the GPU and compares every stage with the reference, on a
// context with buffer device addresses (the passes read their large arrays
// by address) and on one without (through bindings).
void expect_passes_match_reference_on(Context& ctx, const std::vector<vec3>& input, uint32_t bits) {
  std::vector<vec3> p = lbvh::canonical_positions(input);
  uint32_t n = uint32_t(p.size() / 3);
  SCOPED_TRACE(std::to_string(n) + " triangles, " + std::to_string(bits) + "-bit codes");
  Buffer in = upload_lbvh_input(ctx, p);
  LbvhBuilder& builder = ctx.per_context<LbvhBuilder>();

  lbvh::SceneBounds bounds = lbvh::compute_bounds(p, bits);
  std::vector<uint64_t> codes = lbvh::morton_codes(p, bounds, bits);
  {
    LbvhBuffers b = builder.build(in, n, bits, LbvhHierarchy::SinglePass, nullptr, LbvhStage::Morton);
    if (n > 0) {
      auto gb = download<gpu::LbvhBounds>(ctx, b.bounds, 1)[0];
      EXPECT_TRUE(same_bytes(&gb.centroid_lo, &bounds.centroids.lo, 12)) << "centroid bounds";
      EXPECT_TRUE(same_bytes(&gb.scale, &bounds.scale, 12))
          << "scale " << gb.scale.x << " " << gb.scale.y << " " << gb.scale.z << " vs " << bounds.scale.x << " "
          << bounds.scale.y << " " << bounds.scale.z;
    }
    EXPECT_EQ(read_keys(ctx, b.keys, n, bits), codes) << "Morton codes";
  }
  std::vector<uint32_t> prims(n);
  std::iota(prims.begin(), prims.end(), 0u);
  lbvh::sort_pairs(codes, prims);
  {
    LbvhBuffers b = builder.build(in, n, bits, LbvhHierarchy::SinglePass, nullptr, LbvhStage::Sort);
    EXPECT_EQ(read_keys(ctx, b.keys, n, bits), codes) << "sorted codes";
    EXPECT_EQ(download<uint32_t>(ctx, b.values, n), prims) << "sorted primitives";
  }
  lbvh::Topology topo = lbvh::karras_topology(codes, bits == 30 ? 32 : 64);
  lbvh::fit_boxes(topo, p, prims);
  // Both hierarchies give the reference's nodes and parent links, bit for bit.
  for (LbvhHierarchy hierarchy : {LbvhHierarchy::SinglePass, LbvhHierarchy::Karras}) {
    SCOPED_TRACE(hierarchy == LbvhHierarchy::SinglePass ? "single pass" : "Karras + fit boxes");
    LbvhBuffers b = builder.build(in, n, bits, hierarchy);
    EXPECT_EQ(download<uint32_t>(ctx, b.parents, topo.parents.size()), topo.parents) << "parents";
    auto nodes = download<BvhNode>(ctx, b.bvh.nodes, b.bvh.node_count);
    ASSERT_EQ(nodes.size(), topo.nodes.size());
    size_t differing = 0;
    for (size_t i = 0; i < nodes.size(); ++i) differing += !same_bytes(&nodes[i], &topo.nodes[i], sizeof(BvhNode));
    EXPECT_EQ(differing, 0u) << "nodes (topology and boxes) differing from the reference";
    Bvh downloaded = download_bvh(ctx, b.bvh);
    EXPECT_EQ(downloaded.prim_ids, prims);
    auto triangles = download<gpu::GpuTriangle>(ctx, b.bvh.triangles, n);
    size_t misplaced = 0;  // leaf k holds the triangle of sorted primitive k
    for (uint32_t k = 0; k < n; ++k) {
      const vec3* v = &p[3 * size_t(prims[k])];
      misplaced += !(vec3(triangles[k].v0) == v[0] && vec3(triangles[k].v1) == v[1] && vec3(triangles[k].v2) == v[2]);
    }
    EXPECT_EQ(misplaced, 0u) << "leaf-ordered triangles";
    auto problems = validate_bvh(downloaded, make_build_input(p));
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

void expect_passes_match_reference(const std::vector<vec3>& input, uint32_t bits) {
  expect_passes_match_reference_on(test::context(), input, bits);  // each pass as measured
  if (!test::context().device_addresses_enabled()) return;
  {
    SCOPED_TRACE("every pass by address");
    struct Forced {  // restored however the comparison ends
      Forced() { set_lbvh_array_access(LbvhArrayAccess::AlwaysAddresses); }
      ~Forced() { set_lbvh_array_access(LbvhArrayAccess::Measured); }
    } forced;
    expect_passes_match_reference_on(test::context(), input, bits);
  }
  SCOPED_TRACE("every pass through bindings");
  expect_passes_match_reference_on(test::context_without_addresses(), input, bits);
}

class LbvhPasses : public testing::TestWithParam<uint32_t> {};

TEST_P(LbvhPasses, RandomTrianglesAllSizes) {
  for (uint32_t n : {0u, 1u, 2u, 3u, 19u, 2001u, 65537u}) expect_passes_match_reference(test::random_triangles(n, n + 1), GetParam());
}

TEST_P(LbvhPasses, MillionRandomTriangles) {
  expect_passes_match_reference(test::random_triangles(1u << 20, 77, 0.002f), GetParam());
}

TEST_P(LbvhPasses, HundredThousandCopiesOfOneTriangle) {
  std::vector<vec3> p;
  for (int i = 0; i < 100000; ++i) p.insert(p.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  expect_passes_match_reference(p, GetParam());
}

TEST_P(LbvhPasses, FlatSceneAndFarFromOrigin) {
  auto flat = test::random_triangles(5000, 3);
  for (auto& v : flat) v.y = 0.0f;  // zero extent on y
  expect_passes_match_reference(flat, GetParam());
  auto far = test::random_triangles(5000, 4);
  for (auto& v : far) v += vec3(1e5f);
  expect_passes_match_reference(far, GetParam());
  // Negative zeros and exactly representable corners.
  expect_passes_match_reference({{-0.0f, 0.0f, -0.0f}, {1, 0, 0}, {0, 1, 0}, {0, -0.0f, 1}, {1, 1, 1}, {0, 0, 1}},
                                GetParam());
}

TEST_P(LbvhPasses, ScaleIsCorrectlyRounded) {
  // 2^bits / extent from the GPU's integer long division equals the host's
  // correctly rounded float division, over extents of every magnitude.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> exponent(-30.0f, 30.0f), mantissa(1.0f, 2.0f);
  for (int i = 0; i < 60; ++i) {
    vec3 e(std::ldexp(mantissa(rng), int(exponent(rng))), std::ldexp(mantissa(rng), int(exponent(rng))),
           std::ldexp(1.0f, int(exponent(rng))));  // z: a power of two
    std::vector<vec3> p = {vec3(0), vec3(0), vec3(0), e, e, e};
    expect_passes_match_reference(p, GetParam());
  }
}

TEST_P(LbvhPasses, GoldenMortonCodesOnTheGpu) {
  // Degenerate triangles whose box centres are the unit cube's corners.
  std::vector<vec3> p;
  for (vec3 c : {vec3(0, 0, 0), vec3(1, 1, 1), vec3(0, 0, 1), vec3(1, 1, 0)}) p.insert(p.end(), {c, c, c});
  Buffer in = upload_lbvh_input(test::context(), p);
  LbvhBuffers b =
      LbvhBuilder(test::context()).build(in, 4, GetParam(), LbvhHierarchy::SinglePass, nullptr, LbvhStage::Morton);
  auto keys = read_keys(test::context(), b.keys, 4, GetParam());
  if (GetParam() == 30) {
    EXPECT_EQ(keys, (std::vector<uint64_t>{0, 0x3fffffff, 0x9249249, 0x36db6db6}));
  } else {
    EXPECT_EQ(keys, (std::vector<uint64_t>{0, 0x7fffffffffffffff, 0x1249249249249249, 0x6db6db6db6db6db6}));
  }
}

TEST_P(LbvhPasses, DeterministicOverHundredBuilds) {
  // The single pass's walkers meet in an order the schedule decides; the
  // nodes may not depend on it. 100 builds, each equal to the Karras build.
  auto p = test::random_triangles(20000, 5);
  Buffer in = upload_lbvh_input(test::context(), p);
  LbvhBuilder builder(test::context());
  LbvhBuffers karras = builder.build(in, 20000, GetParam(), LbvhHierarchy::Karras);
  const std::vector<BvhNode> expected = read<BvhNode>(karras.bvh.nodes, karras.bvh.node_count);
  for (int i = 0; i < 100; ++i) {
    LbvhBuffers b = builder.build(in, 20000, GetParam(), LbvhHierarchy::SinglePass);
    auto nodes = read<BvhNode>(b.bvh.nodes, b.bvh.node_count);
    ASSERT_EQ(nodes.size(), expected.size());
    ASSERT_TRUE(same_bytes(nodes.data(), expected.data(), nodes.size() * sizeof(BvhNode))) << "build " << i;
  }
}

TEST_P(LbvhPasses, DeepChainTraversesWithoutOverflow) {
  // A caterpillar: centroids at 2^-k along one axis make every split peel
  // off one leaf, plus 1000 duplicates at the end for the index tie-break.
  std::vector<vec3> p;
  for (int k = 0; k < 40; ++k) {
    vec3 c(std::ldexp(1.0f, -k), std::ldexp(1.0f, -k), std::ldexp(1.0f, -k));
    p.insert(p.end(), {c, c + vec3(1e-9f, 0, 0), c + vec3(0, 1e-9f, 0)});
  }
  for (int k = 0; k < 1000; ++k) p.insert(p.end(), {vec3(0), vec3(1e-9f, 0, 0), vec3(0, 1e-9f, 0)});
  expect_passes_match_reference(p, GetParam());
  Bvh bvh = lbvh::build_reference(p, GetParam());
  BvhMetrics m = compute_metrics(bvh);
  EXPECT_LE(m.max_depth, gpu::BVH_MAX_DEPTH);
  std::vector<Ray> rays = test::random_rays(Bounds{vec3(0), vec3(1)}, 4096, 1);
  test::expect_exact_trace(p, rays, GetParam() == 30 ? BuilderKind::Lbvh30 : BuilderKind::Lbvh63);
}

INSTANTIATE_TEST_SUITE_P(Bits, LbvhPasses, testing::Values(30u, 63u),
                         [](const testing::TestParamInfo<uint32_t>& info) { return "m" + std::to_string(info.param); });

TEST(LbvhKarras, ExampleKeysOnTheGpu) {
  Context& ctx = test::context();
  std::vector<uint32_t> keys(KARRAS_KEYS.begin(), KARRAS_KEYS.end());
  Buffer key_buffer = make_storage_buffer(ctx, std::span<const uint32_t>(keys));
  Buffer nodes(ctx, 7 * sizeof(BvhNode), STORAGE_USAGE, MemoryKind::DeviceLocal);
  Buffer parents(ctx, 15 * 4, STORAGE_USAGE, MemoryKind::DeviceLocal);
  KarrasPass pass(ctx);
  std::vector<DescriptorSet> sets;
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { pass.record(cmd, key_buffer, nodes, parents, 8, 30, sets); });
  EXPECT_EQ(preorder(read<BvhNode>(nodes, 7)), KARRAS_PREORDER);
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// Issue 13, item 5: the LBVH builder (its 13 pipelines) and the GPU wide
// encoder are made once per Context; later builds and encodes make none.
TEST(LbvhBuilderReuse, BuildsAfterTheFirstCreateNoPipelines) {
  Scene scene;
  scene.positions = test::random_triangles(2000, 11);
  scene.material_ids.assign(2000, 0);
  BuiltBvh first = build_bvh(test::context(), scene, BuilderKind::Lbvh30);
  encode_layout(test::context(), scene, first, Accel::Bvh8);
  const uint64_t before = ComputePipeline::created();
  for (int i = 0; i < 3; ++i) {
    BuiltBvh again = build_bvh(test::context(), scene, BuilderKind::Lbvh30);
    encode_layout(test::context(), scene, again, Accel::Bvh8);
  }
  EXPECT_EQ(ComputePipeline::created(), before);
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// Issue 14, item 3: the memory a GPU build will need is known before it
// starts (build_bvh refuses a scene that does not fit): the estimate is the
// sum of the buffers the build allocates, for every hierarchy.
TEST(LbvhBuilderMemory, EstimateIsTheBuffersAllocated) {
  LbvhBuilder& builder = test::context().per_context<LbvhBuilder>();
  struct Case {
    LbvhHierarchy hierarchy;
    uint32_t bits, max_leaf;
  };
  for (const Case c : {Case{LbvhHierarchy::SinglePass, 30, 1}, Case{LbvhHierarchy::SinglePass, 63, 1},
                       Case{LbvhHierarchy::Karras, 30, 1}, Case{LbvhHierarchy::Hploc, 30, 1},
                       Case{LbvhHierarchy::Hploc, 30, 8}}) {
    for (uint32_t n : {3u, 1000u}) {
      SCOPED_TRACE(std::to_string(n) + " triangles, hierarchy " + std::to_string(int(c.hierarchy)) + ", bits " +
                   std::to_string(c.bits) + ", leaves of " + std::to_string(c.max_leaf));
      auto p = test::random_triangles(n, n);
      Buffer in = upload_lbvh_input(test::context(), p);
      LbvhBuffers b = builder.build(in, n, c.bits, c.hierarchy, nullptr, LbvhStage::Complete, c.max_leaf);
      uint64_t allocated = 0;
      for (const Buffer* buf : {&b.bounds, &b.keys, &b.values, &b.sort.temp0, &b.sort.temp1, &b.sort.scratch,
                                &b.parents, &b.counters, &b.bvh.nodes, &b.bvh.triangles, &b.hploc_splits,
                                &b.hploc_clusters, &b.hploc_node_counter, &b.collapse_nodes, &b.uncollapsed.nodes,
                                &b.uncollapsed.triangles})
        allocated += buf->size();
      EXPECT_EQ(builder.device_bytes(n, c.bits, c.hierarchy, c.max_leaf), allocated);
    }
  }
}

TEST(LbvhBuilderMemory, BuildBeyondTheBudgetIsRefusedBeforeAnyGpuWork) {
  // build-stats: only the build (a render is refused earlier, for its image
  // and the scene together: RenderLimits).
  const std::string out = test::temp_path("over_budget.json");
  std::filesystem::remove(out);
  test::RunResult r = test::run_vkrt_with_env("VKRT_DEVICE_MEMORY_BUDGET=1000000",
                                              "build-stats procedural:terrain:100000 --builder lbvh --json " + out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("procedural:terrain:100000: the lbvh build of 100000 triangles needs"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("MiB of device memory"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(VKRT_DEVICE_MEMORY_BUDGET)"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
  test::RunResult bad = test::run_vkrt_with_env("VKRT_DEVICE_MEMORY_BUDGET=lots", "build-stats procedural:terrain:100");
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("VKRT_DEVICE_MEMORY_BUDGET must be a positive number of bytes, not 'lots'"),
            std::string::npos)
      << bad.output;
}

}  // namespace
}  // namespace vkrt
