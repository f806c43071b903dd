// The wide layouts' encoder (host/bvh/wide_bvh.cpp): conversion of small
// trees, leaves cut and grouped, and quantised boxes that contain the exact
// ones (with and without flushing denormals) on hard placements; then the
// render over a wide BVH, pixel for pixel the binary one's.
#include <cfloat>
#include <random>

#include <gtest/gtest.h>

#include "bvh/metrics.hpp"
#include "bvh/wide_bvh.hpp"
#include "gpu/wide_encode_pass.hpp"
#include "render_helpers.hpp"
#include "scene/default_scene.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using glm::vec3;

// `count` small triangles 10 apart along x (so every builder separates them).
std::vector<vec3> spaced_triangles(uint32_t count) {
  std::vector<vec3> p;
  for (uint32_t i = 0; i < count; ++i) {
    vec3 o(10.0f * float(i), 0.0f, 0.0f);
    p.insert(p.end(), {o, o + vec3(1, 0, 0), o + vec3(0, 1, 0)});
  }
  return p;
}

struct Census {
  uint32_t leaves = 0, internal = 0, largest_leaf = 0;
};

Census census(const WideBvh& w) {
  Census c;
  for (uint32_t n = 0; n < w.node_count; ++n)
    for (uint32_t s = 0; s < w.width; ++s) {
      WideChild child = wide_child(w, n, s);
      if (child.kind == WideChild::Kind::Leaf) {
        ++c.leaves;
        c.largest_leaf = std::max(c.largest_leaf, child.count);
      }
      if (child.kind == WideChild::Kind::Internal) ++c.internal;
    }
  return c;
}

std::string joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const auto& p : problems) out += p + "; ";
  return out;
}

TEST(WideBvh, TreesOfOneTwoThreeAndNineLeaves) {
  CpuBuildOptions one_per_leaf;
  one_per_leaf.max_leaf_size = 1;
  for (uint32_t leaves : {1u, 2u, 3u, 9u})
    for (uint32_t width : {4u, 8u}) {
      SCOPED_TRACE(std::to_string(leaves) + " leaves, width " + std::to_string(width));
      const std::vector<vec3> p = spaced_triangles(leaves);
      const Bvh binary = build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep, one_per_leaf);
      const WideBvh wide = encode_wide_bvh(binary, p, width);
      EXPECT_EQ(joined(validate_wide_bvh(wide, p)), "");
      const Census c = census(wide);
      EXPECT_EQ(c.leaves, leaves);
      EXPECT_EQ(c.internal, wide.node_count - 1);  // a tree
      // One node when the leaves fit in it; else at least ceil((leaves - 1) /
      // (width - 1)) nodes (each adds width - 1 children at most).
      if (leaves <= width) {
        EXPECT_EQ(wide.node_count, 1u);
        EXPECT_EQ(wide.max_depth, 1u);
      } else {
        EXPECT_GE(wide.node_count, (leaves - 1 + width - 2) / (width - 1));
        EXPECT_GE(wide.max_depth, 2u);
      }
    }
}

TEST(WideBvh, EmptyBvhHasNoNodes) {
  const WideBvh wide = encode_wide_bvh(Bvh{}, {}, 8);
  EXPECT_EQ(wide.node_count, 0u);
  EXPECT_EQ(joined(validate_wide_bvh(wide, {})), "");
}

TEST(WideBvh, LargeLeavesAreCutIntoLeavesOfAtMostEight) {
  const std::vector<vec3> p = test::random_triangles(500, 3);
  CpuBuildOptions big_leaves;
  big_leaves.max_leaf_size = 40;
  big_leaves.intersection_cost = 0.05f;  // cheap triangles: the SAH keeps big leaves
  const Bvh binary = build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep, big_leaves);
  ASSERT_GT(compute_metrics(binary).leaf_size_histogram.size(), 9u) << "the builder made no leaf over 8";
  for (uint32_t width : {4u, 8u}) {
    const WideBvh wide = encode_wide_bvh(binary, p, width);
    EXPECT_EQ(joined(validate_wide_bvh(wide, p)), "");
    EXPECT_LE(census(wide).largest_leaf, 8u);
  }
}

// Eight leaves of eight triangles under one node: their offsets would reach
// 56, beyond the 5-bit field, so the encoder moves some into a group.
TEST(WideBvh, LeafOffsetsBeyondFiveBitsAreGrouped) {
  const std::vector<vec3> p = spaced_triangles(64);
  Bvh b;
  b.prim_ids.resize(64);
  for (uint32_t i = 0; i < 64; ++i) b.prim_ids[i] = i;
  auto leaf_box = [&](uint32_t leaf) {
    Bounds box;
    for (uint32_t i = 8 * leaf; i < 8 * leaf + 8; ++i)
      for (int k = 0; k < 3; ++k) box.grow(p[3 * i + k]);
    return box;
  };
  auto child = [](const Bounds& box, uint32_t ref, uint32_t count) { return ChildBox{box.lo, ref, box.hi, count}; };
  auto merged = [](Bounds a, const Bounds& c) { a.grow(c); return a; };
  // Nodes 3..6 hold two leaves each; 1 and 2 hold two of those; 0 the root pair.
  b.nodes.resize(7);
  std::vector<Bounds> box(7);
  for (uint32_t n = 3; n < 7; ++n) {
    const uint32_t l = 2 * (n - 3);
    b.nodes[n] = {{child(leaf_box(l), 8 * l, 8), child(leaf_box(l + 1), 8 * (l + 1), 8)}};
    box[n] = merged(leaf_box(l), leaf_box(l + 1));
  }
  for (uint32_t n : {1u, 2u}) {
    const uint32_t a = 2 * n + 1;
    b.nodes[n] = {{child(box[a], a, 0), child(box[a + 1], a + 1, 0)}};
    box[n] = merged(box[a], box[a + 1]);
  }
  b.nodes[0] = {{child(box[1], 1, 0), child(box[2], 2, 0)}};
  ASSERT_TRUE(validate_bvh(b, make_build_input(p)).empty());
  const WideBvh wide = encode_wide_bvh(b, p, 8);
  EXPECT_EQ(joined(validate_wide_bvh(wide, p)), "");
  EXPECT_EQ(census(wide).leaves, 8u);
  EXPECT_GT(wide.node_count, 1u) << "all eight leaves of eight in one node cannot be encoded";
}

// Quantisation on hard placements: each scene's wide BVHs must contain every
// triangle (the validator decodes every box, also flushed to zero).
TEST(WideBvh, QuantisedBoxesContainTheExactOnes) {
  std::vector<std::pair<std::string, std::vector<vec3>>> scenes;
  const std::vector<vec3> base = test::random_triangles(3000, 21, 0.05f);
  for (auto [scale, offset] : {std::pair{1.0f, 0.0f}, {1e-4f, 0.0f}, {1.0f, 1e5f}, {1e-4f, 1e5f}, {1e-30f, 0.0f}}) {
    std::vector<vec3> p;
    for (vec3 v : base) p.push_back(v * scale + vec3(offset));
    scenes.push_back({"scale " + std::to_string(scale) + " offset " + std::to_string(offset), p});
  }
  // A box touching the grid: vertices on multiples of the step 1000/255 of a
  // 1000-wide node, and a tiny triangle far from the node's origin.
  std::vector<vec3> grid = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 1000}};
  for (int k = 1; k < 255; k += 17) {
    const float x = 1000.0f * float(k) / 255.0f;
    grid.insert(grid.end(), {{x, x, x}, {x + 1e-3f, x, x}, {x, x + 1e-3f, x}});
  }
  grid.insert(grid.end(), {{999.9999f, 999.9999f, 999.9999f}, {1000, 999.9999f, 1000}, {999.9999f, 1000, 1000}});
  scenes.push_back({"grid and tiny far box", grid});
  // Denormal coordinates and a node origin in the denormal range.
  scenes.push_back({"denormals", {{1e-40f, -1e-40f, 0}, {2e-39f, 0, 1e-41f}, {0, 3e-39f, -2e-39f},
                                  {-1e-39f, 1e-39f, 1e-39f}, {1e-39f, -1e-39f, 0}, {0, 0, 1e-38f}}});
  // Children whose bounds decode exactly to denormals from a normal origin a
  // on the finest grid (step FLT_MIN): a + FLT_MIN < 0 and a + 2 FLT_MIN > 0
  // are denormal, so a device that flushes them reads -0 and +0, which no
  // longer contain them; the encoder must move those bounds outward.
  const float a = -1.5e-38f, lo_denormal = a + FLT_MIN, hi_denormal = a + 2 * FLT_MIN;
  scenes.push_back({"bounds decoding to denormals", {{a, 0, 0}, {a, 1e-38f, 0}, {a, 0, 1e-38f},
                                                     {lo_denormal, 0, 0}, {hi_denormal, 1e-38f, 0}, {lo_denormal, 0, 1e-38f},
                                                     {3e-38f, 0, 0}, {3e-38f, 1e-38f, 0}, {2e-38f, 0, 1e-38f}}});
  CpuBuildOptions one_per_leaf;  // a box per triangle: the most boxes to check
  one_per_leaf.max_leaf_size = 1;
  for (const auto& [name, p] : scenes)
    for (CpuBuilder builder : {CpuBuilder::SahSweep, CpuBuilder::MedianSpatial})
      for (uint32_t width : {4u, 8u}) {
        SCOPED_TRACE(name + ", width " + std::to_string(width));
        const WideBvh wide = encode_wide_bvh(build_cpu_bvh(make_build_input(p), builder, one_per_leaf), p, width);
        EXPECT_EQ(joined(validate_wide_bvh(wide, p)), "");
      }
}

// Coordinates near 1e20: surface areas overflow float (the encoder compares
// them in double), and the boxes still contain their triangles.
TEST(WideBvh, HugeCoordinatesEncode) {
  std::vector<vec3> p = test::random_triangles(3000, 17);
  for (vec3& v : p) v *= 1e20f;
  CpuBuildOptions big_leaves;
  big_leaves.max_leaf_size = 40;
  for (CpuBuilder builder : {CpuBuilder::SahSweep, CpuBuilder::MedianSpatial})
    for (uint32_t width : {4u, 8u}) {
      SCOPED_TRACE("width " + std::to_string(width));
      const Bvh binary = build_cpu_bvh(make_build_input(p), builder, big_leaves);
      EXPECT_EQ(joined(validate_wide_bvh(encode_wide_bvh(binary, p, width), p)), "");
    }
}

// The quantised box of a tiny triangle far from its node's origin is tight
// to a few grid steps, not the node's size.
TEST(WideBvh, TinyBoxFarFromTheOriginStaysTight) {
  std::vector<vec3> p = {{0, 0, 0}, {1000, 0, 0}, {0, 1000, 1000},
                         {900, 900, 900}, {900.001f, 900, 900}, {900, 900.001f, 900.001f}};
  CpuBuildOptions one_per_leaf;
  one_per_leaf.max_leaf_size = 1;
  const WideBvh wide = encode_wide_bvh(build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep, one_per_leaf), p, 8);
  ASSERT_EQ(wide.node_count, 1u);
  const float step = 1000.0f / 255.0f * 2.0f;  // the grid step is below twice extent / 255
  bool found = false;
  for (uint32_t s = 0; s < 8; ++s) {
    WideChild c = wide_child(wide, 0, s);
    if (c.kind != WideChild::Kind::Leaf || wide.prim_ids[c.first] != 1) continue;
    found = true;
    for (int k = 0; k < 3; ++k) EXPECT_LE(c.box.hi[k] - c.box.lo[k], 2.0f * step) << "axis " << k;
  }
  EXPECT_TRUE(found);
}

// The validator catches what it must: a box shrunk by one grid step, a
// triangle referenced twice.
TEST(WideBvh, ValidatorRejectsALostTriangleAndAShrunkBox) {
  const std::vector<vec3> p = test::random_triangles(200, 5);
  const WideBvh good = encode_wide_bvh(build_cpu_bvh(make_build_input(p), CpuBuilder::SahBinned), p, 8);
  ASSERT_EQ(joined(validate_wide_bvh(good, p)), "");
  WideBvh shrunk = good;
  // Word 6 + 4 * 2 = 14: qhi_x of slots 0-3 of the root (wide_node.h): lower them all by one.
  for (uint32_t s = 0; s < 4; ++s)
    if (((shrunk.words[14] >> (8 * s)) & 0xFFu) > 0) shrunk.words[14] -= 1u << (8 * s);
  EXPECT_NE(joined(validate_wide_bvh(shrunk, p)), "");
  WideBvh twice = good;
  twice.prim_ids[1] = twice.prim_ids[0];
  EXPECT_NE(joined(validate_wide_bvh(twice, p)), "");
}

// The GPU encoder on the LBVH of tiny trees: valid, and the host encoder's
// tree shape (node count, depth, leaves) for the same binary BVH.
TEST(WideBvh, GpuEncoderOnTreesOfZeroToNineLeaves) {
  WideEncodePass pass(test::context());
  for (uint32_t leaves : {0u, 1u, 2u, 3u, 9u, 100u})
    for (uint32_t width : {4u, 8u}) {
      SCOPED_TRACE(std::to_string(leaves) + " leaves, width " + std::to_string(width));
      Scene scene;
      scene.positions = spaced_triangles(leaves);
      scene.material_ids.assign(leaves, 0);
      BuiltBvh built = build_bvh(test::context(), scene, BuilderKind::Lbvh30);
      WideEncodeResult encoded = pass.encode(built.gpu, width);
      const WideBvh gpu = download_wide_bvh(test::context(), encoded.gpu, encoded.depth);
      EXPECT_EQ(joined(validate_wide_bvh(gpu, scene.positions)), "");
      const WideBvh host = encode_wide_bvh(download_bvh(test::context(), built.gpu), scene.positions, width);
      EXPECT_EQ(gpu.node_count, host.node_count);
      EXPECT_EQ(gpu.max_depth, host.max_depth);
      if (leaves > 0) EXPECT_EQ(census(gpu).leaves, census(host).leaves);
    }
}

// A binary BVH with leaves the GPU encoder cannot take whole: a clear
// refusal (encode_layout then encodes on the host).
TEST(WideBvh, GpuEncoderRefusesLeavesOfMoreThanEight) {
  const std::vector<vec3> p = test::random_triangles(500, 3);
  CpuBuildOptions big_leaves;
  big_leaves.max_leaf_size = 40;
  big_leaves.intersection_cost = 0.05f;
  const Bvh binary = build_cpu_bvh(make_build_input(p), CpuBuilder::SahSweep, big_leaves);
  const GpuAccel uploaded = upload_bvh(test::context(), p, binary);
  WideEncodePass pass(test::context());
  try {
    pass.encode(uploaded, 8);
    ADD_FAILURE() << "no refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 8 triangles"), std::string::npos) << e.what();
  }
}

// A render over the wide layouts is the binary layout's, bit for bit: the
// same triangles are hit with the same t, u, v (ties go to the lower id).
TEST(WideBvh, RenderIsTheBinaryLayoutsPixelForPixel) {
  const Scene scene = load_default_scene();
  RenderSettings s = test::small_settings(48, 36, 2, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.aovs = true;
  const test::GpuRender binary = test::render_gpu(scene, s, DEFAULT_BUILDER, uint64_t(1) << 21, Accel::Bvh2);
  for (Accel layout : {Accel::Bvh4, Accel::Bvh8}) {
    SCOPED_TRACE(accel_name(layout));
    const test::GpuRender wide = test::render_gpu(scene, s, DEFAULT_BUILDER, uint64_t(1) << 21, layout);
    ASSERT_EQ(wide.out.image.pixels.size(), binary.out.image.pixels.size());
    size_t differ = 0;
    for (size_t i = 0; i < binary.out.image.pixels.size(); ++i)
      differ += wide.out.image.pixels[i] != binary.out.image.pixels[i] || wide.out.aov[i].prim != binary.out.aov[i].prim;
    EXPECT_EQ(differ, 0u);
  }
}

}  // namespace
}  // namespace vkrt
