// The render pass's inspection views (render_push.h VIEW_*) and the display
// pass (display.comp) against references, pixel by pixel: each view's value
// is what the trace pass (the same traversal, single rays) or the host
// computes for the same camera sample; the display pass's 8-bit output is
// the CPU tone map's, code for code.
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "colour_scale.h"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "gpu/trace_pass.hpp"
#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "render/tone_map.hpp"
#include "scene/default_scene.hpp"
#include "shading.h"
#include "test_support.hpp"

namespace vkrt {
namespace {

// One sample per pixel with the box filter: every weight is 1, so a pixel's
// value (sums / w) is exactly the sample's value.
RenderSettings one_sample(uint32_t w, uint32_t h, uint32_t view_mode) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.spp = 1;
  s.sampler = gpu::SAMPLER_SOBOL;
  s.filter = gpu::FILTER_BOX;
  s.seed = 5;
  s.view_mode = view_mode;
  s.integrator = gpu::INTEGRATOR_DIRECT;
  return s;
}

// The built-in scene on the device, ready to render.
struct DefaultSceneOnGpu {
  Scene scene = load_default_scene();
  BuiltBvh bvh;
  GpuShading shading;
  RenderPass pass;
  explicit DefaultSceneOnGpu(BuilderKind builder = DEFAULT_BUILDER)
      : bvh(build_bvh(test::context(), scene, builder)), shading(upload_shading(test::context(), scene)),
        pass(test::context()) {}
  gpu::RenderParams params(const RenderSettings& s) const {
    return make_render_params(scene_camera(scene, s.width, s.height), s, scene.bounds(), bvh.gpu.node_count, shading.lighting);
  }
  RenderOutput render(const gpu::RenderParams& p, const gpu::DisplayPush* display = nullptr) {
    return pass.render(bvh.gpu, shading, p, uint64_t(1) << 21, {}, display);
  }
};

// The camera ray of sample 0 of `pixel`, as wf_generate.comp makes it.
Ray sample_ray(const gpu::RenderParams& p, glm::uvec2 pixel) {
  glm::vec2 offset = gpu::filter_offset(p.filter_kind, gpu::sample_point(p.sampler_kind, p.seed, pixel, 0, p.spp, 0));
  return camera_ray(p, glm::vec2(pixel) + 0.5f + offset);
}

struct RayTruth {
  Hit hit;
  uint64_t nodes = 0, tris = 0;
};

// Each ray traced alone by the trace pass, for its own counters.
std::vector<RayTruth> trace_one_by_one(const GpuAccel& bvh, const std::vector<Ray>& rays) {
  TracePass pass(test::context());
  std::vector<RayTruth> out;
  for (const Ray& r : rays) {
    TraceResult t = pass.trace(bvh, std::span<const Ray>(&r, 1), false);
    out.push_back({t.hits[0], nodes_visited(t.stats), tris_tested(t.stats)});
  }
  return out;
}

// For each leaf-ordered triangle, the depth (root = 1) of the node whose leaf
// child holds it.
std::vector<uint32_t> leaf_parent_depths(const Bvh& bvh) {
  std::vector<uint32_t> depth_of_slot(bvh.prim_ids.size(), 0);
  std::vector<std::pair<uint32_t, uint32_t>> stack = {{0u, 1u}};
  while (!stack.empty()) {
    auto [node, depth] = stack.back();
    stack.pop_back();
    for (const ChildBox& c : bvh.nodes[node].child) {
      if (c.count > 0)
        for (uint32_t i = c.ref; i < c.ref + c.count; ++i) depth_of_slot[i] = depth;
      else if (c.ref != gpu::BVH_EMPTY) stack.push_back({c.ref, depth + 1});
    }
  }
  return depth_of_slot;
}

class InspectionViews : public ::testing::TestWithParam<BuilderKind> {};

TEST_P(InspectionViews, MatchTheTracePassPerPixel) {
  DefaultSceneOnGpu gpu_scene(GetParam());
  const Scene& scene = gpu_scene.scene;
  const uint32_t w = 24, h = 18;
  gpu::RenderParams base = gpu_scene.params(one_sample(w, h, gpu::VIEW_SHADED));
  std::vector<Ray> rays;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) rays.push_back(sample_ray(base, {x, y}));
  std::vector<RayTruth> truth = trace_one_by_one(gpu_scene.bvh.gpu, rays);
  Bvh host = download_bvh(test::context(), gpu_scene.bvh.gpu);
  std::vector<uint32_t> depth_of_slot = leaf_parent_depths(host);
  std::map<uint32_t, uint32_t> slot_of_prim;
  for (uint32_t i = 0; i < host.prim_ids.size(); ++i) slot_of_prim[host.prim_ids[i]] = i;

  size_t hits = 0;
  for (uint32_t mode = gpu::VIEW_BASE_COLOUR; mode < gpu::VIEW_MODE_COUNT; ++mode) {
    gpu::RenderParams p = base;
    p.view_mode = mode;
    RenderOutput out = gpu_scene.render(p);
    EXPECT_EQ(out.primary_rays(), uint64_t(w) * h);
    EXPECT_EQ(out.shadow_rays(), 0u) << "inspection views trace camera rays only";
    size_t wrong = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      glm::vec3 got(out.image.pixels[i]);
      const RayTruth& t = truth[i];
      bool hit = t.hit.prim != gpu::HIT_NONE;
      if (mode == gpu::VIEW_BASE_COLOUR) hits += hit;
      glm::vec3 want(0.0f);
      float tolerance = 0.0f;
      if (mode == gpu::VIEW_HEAT_NODES) want = {float(t.nodes), 1.0f, 0.0f};
      else if (mode == gpu::VIEW_HEAT_TRIANGLES) want = {float(t.tris), 1.0f, 0.0f};
      else if (mode == gpu::VIEW_DEPTH) want = hit ? glm::vec3(t.hit.t, 1.0f, 0.0f) : glm::vec3(0.0f);
      else if (mode == gpu::VIEW_BVH_DEPTH)
        want = hit ? glm::vec3(float(depth_of_slot[slot_of_prim.at(t.hit.prim)]), 1.0f, 0.0f) : glm::vec3(0.0f);
      else if (!hit) want = glm::vec3(p.background);
      else if (mode == gpu::VIEW_PRIMITIVE) want = gpu::primitive_colour(t.hit.prim);
      else if (mode == gpu::VIEW_BASE_COLOUR) want = glm::vec3(scene.materials[scene.material_ids[t.hit.prim]].base_color);
      else if (mode == gpu::VIEW_NORMALS) {
        const glm::vec3* v = &scene.positions[3 * size_t(t.hit.prim)];
        glm::vec3 n = gpu::facing_geometric_normal(v[0], v[1], v[2], glm::vec3(rays[i].dir_tmax));
        if (!scene.normals.empty()) {
          const glm::vec3* vn = &scene.normals[3 * size_t(t.hit.prim)];
          n = gpu::facing_shading_normal(vn[0], vn[1], vn[2], t.hit.u, t.hit.v, n);
        }
        n = n * 0.5f + 0.5f;
        want = {gpu::srgb_to_linear(n.x), gpu::srgb_to_linear(n.y), gpu::srgb_to_linear(n.z)};
        tolerance = 2e-5f;  // pow() on the GPU is not correctly rounded
      }
      glm::vec3 d = glm::abs(got - want);
      if (std::max({d.x, d.y, d.z}) > tolerance) {
        if (wrong++ < 5)
          ADD_FAILURE() << view_mode_name(mode) << " pixel " << i << ": got (" << got.x << ", " << got.y << ", "
                        << got.z << "), want (" << want.x << ", " << want.y << ", " << want.z << ")";
      }
    }
    EXPECT_EQ(wrong, 0u) << view_mode_name(mode);
    if (mode == gpu::VIEW_HEAT_NODES || mode == gpu::VIEW_HEAT_TRIANGLES) {
      uint64_t most = 0;
      for (const RayTruth& t : truth) most = std::max(most, mode == gpu::VIEW_HEAT_NODES ? t.nodes : t.tris);
      EXPECT_EQ(out.stats.max_count, most) << "the heat view's maximum, for its colour scale";
    } else {
      EXPECT_EQ(out.stats.max_count, 0u);
    }
  }
  EXPECT_GT(hits, rays.size() / 4) << "the camera should see the scene";
}

INSTANTIATE_TEST_SUITE_P(Builders, InspectionViews, ::testing::Values(BuilderKind::Lbvh30, BuilderKind::SahBinned),
                         [](const auto& info) {
                           std::string n = builder_name(info.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// True when linear value v lies within 4 ulps of an sRGB threshold, where a
// GPU division that GLSL allows to be 2.5 ulps off may tip the code.
bool near_a_threshold(float v) {
  for (float t : srgb8_thresholds())
    if (std::abs(v - t) <= 4.0f * (std::nextafter(std::abs(t), 2.0f) - std::abs(t))) return true;
  return false;
}

// The display pass's 8-bit codes equal the CPU tone map of the same sums
// (tone_map_rgba8 of the linear image the host divides), for both curves
// and several exposures: code for code, except where the value lies within
// 4 ulps of a threshold and the codes differ by one (counted; none on
// lavapipe, whose division is correctly rounded).
TEST(DisplayPass, ToneMapEqualsTheCpuToneMapCodeForCode) {
  DefaultSceneOnGpu gpu_scene;
  RenderSettings s = one_sample(40, 30, gpu::VIEW_SHADED);
  s.spp = 6;
  s.filter = gpu::FILTER_GAUSSIAN;
  s.light.ambient = 0.35f;
  gpu::RenderParams p = gpu_scene.params(s);
  for (ToneMap tone : {ToneMap{ToneMap::Clamp, 0.0f}, ToneMap{ToneMap::Clamp, 1.5f}, ToneMap{ToneMap::Reinhard, 2.0f},
                       ToneMap{ToneMap::Reinhard, -1.0f}, ToneMap{ToneMap::Aces, 0.0f}, ToneMap{ToneMap::Aces, 3.0f}}) {
    gpu::DisplayPush push = tone_map_push(tone);
    RenderOutput out = gpu_scene.render(p, &push);
    std::vector<uint32_t> want = tone_map_rgba8(out.image, tone);
    Image mapped = apply_tone_map(out.image, tone);
    ASSERT_EQ(out.display.size(), want.size());
    size_t wrong = 0, tipped = 0;
    std::map<uint32_t, int> codes;
    for (size_t i = 0; i < want.size(); ++i) {
      codes[want[i]]++;
      for (int c = 0; c < 4; ++c) {
        int got = int(out.display[i] >> (8 * c) & 255u), expected = int(want[i] >> (8 * c) & 255u);
        if (got == expected) continue;
        if (c < 3 && std::abs(got - expected) == 1 && near_a_threshold(mapped.pixels[i][c])) {
          ++tipped;
        } else if (wrong++ < 5) {
          ADD_FAILURE() << "pixel " << i << " channel " << c << ": GPU " << got << ", CPU " << expected;
        }
      }
    }
    EXPECT_EQ(wrong, 0u) << "exposure " << tone.exposure;
    EXPECT_LE(tipped, want.size() / 100) << "codes tipped by the GPU's division near a threshold";
    if (tipped) std::printf("note: %zu codes tipped near a threshold (GPU division not correctly rounded)\n", tipped);
    EXPECT_GT(codes.size(), 20u) << "the image should have many colours for the comparison to mean much";
  }
}

// The scalar modes map value / range through the colour scale (GPU and CPU
// evaluate the scale's blend with different roundings: 1 code).
TEST(DisplayPass, ScalarViewsUseTheColourScale) {
  DefaultSceneOnGpu gpu_scene;
  gpu::RenderParams p = gpu_scene.params(one_sample(24, 18, gpu::VIEW_DEPTH));
  gpu::DisplayPush push{};
  push.mode = gpu::DISPLAY_SCALAR_HITS;
  push.range_max = 7.0f;
  push.miss_colour = glm::vec4(0.25f, 0.5f, 0.75f, 1.0f);
  RenderOutput out = gpu_scene.render(p, &push);
  size_t misses = 0, checked = 0;
  for (size_t i = 0; i < out.display.size(); ++i) {
    glm::vec4 v = out.image.pixels[i];  // (t, hit, 0)
    glm::vec3 want = v.y > 0 ? gpu::colour_scale(v.x / push.range_max) : glm::vec3(push.miss_colour);
    misses += v.y == 0;
    for (int c = 0; c < 3; ++c) {
      int got = int((out.display[i] >> (8 * c)) & 255u);
      EXPECT_NEAR(got, want[c] * 255.0f, 1.0f) << "pixel " << i << " channel " << c;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0u);
  EXPECT_LT(misses, out.display.size()) << "some pixels should hit";
}

// Crafted sums through the display pass alone: every sRGB threshold and the
// float just below it (w = 1) give codes k + 1 and k, for the tone-mapped
// and the colour modes; the scalar modes blend a partly covered pixel with
// the miss colour by its coverage.
TEST(DisplayPass, EveryThresholdAndTheFloatBelowItEncodeExactly) {
  Context& ctx = test::context();
  const auto& t = srgb8_thresholds();
  RenderTarget target(ctx, 255, 2, false);
  std::vector<gpu::AccumPixel> sums(255 * 2);
  for (size_t k = 0; k < 255; ++k) {
    float below = std::nextafter(t[k], 0.0f);
    sums[k].weighted = glm::vec4(t[k], below, t[k], 1.0f);
    sums[255 + k].weighted = glm::vec4(below, t[k], below, 1.0f);
  }
  target.upload_sums(ctx, sums);
  DisplayPass pass(ctx);
  DescriptorSet set = pass.bind(target);
  for (uint32_t mode : {gpu::DISPLAY_TONE_MAPPED, gpu::DISPLAY_COLOUR}) {
    gpu::DisplayPush push = tone_map_push(ToneMap{ToneMap::Clamp, 0.0f});  // the identity below 1
    push.mode = mode;
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { pass.record(cmd, target, set, push); });
    std::vector<uint32_t> codes = target.download_display(ctx);
    size_t wrong = 0;
    for (uint32_t k = 0; k < 255; ++k) {
      uint32_t up = k + 1, down = k;
      wrong += codes[k] != (up | down << 8 | up << 16 | 255u << 24);
      wrong += codes[255 + k] != (down | up << 8 | down << 16 | 255u << 24);
    }
    EXPECT_EQ(wrong, 0u) << "mode " << mode;
  }
}

TEST(DisplayPass, ScalarModesBlendPartialCoverageWithTheMissColour) {
  Context& ctx = test::context();
  RenderTarget target(ctx, 4, 1, false);
  // (sum of w * value, sum of w * hit, 0, sum of w): 4 samples of weight 1.
  std::vector<gpu::AccumPixel> sums = {{glm::vec4(6.0f, 2.0f, 0.0f, 4.0f)},    // half hit, mean hit value 3
                                       {glm::vec4(0.0f, 0.0f, 0.0f, 4.0f)},    // no hit
                                       {glm::vec4(28.0f, 4.0f, 0.0f, 4.0f)},   // all hit, value 7 = range
                                       {glm::vec4(0.0f, 0.0f, 0.0f, 0.0f)}};   // no samples: black
  target.upload_sums(ctx, sums);
  DisplayPass pass(ctx);
  DescriptorSet set = pass.bind(target);
  gpu::DisplayPush push{};
  push.range_max = 7.0f;
  push.miss_colour = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
  auto codes_of = [](glm::vec3 c) { return glm::uvec3(glm::round(glm::clamp(c, 0.0f, 1.0f) * 255.0f)); };
  for (uint32_t mode : {gpu::DISPLAY_SCALAR_HITS, gpu::DISPLAY_SCALAR}) {
    push.mode = mode;
    ctx.submit_and_wait([&](VkCommandBuffer cmd) { pass.record(cmd, target, set, push); });
    std::vector<uint32_t> got = target.download_display(ctx);
    glm::vec3 miss(push.miss_colour);
    std::vector<glm::vec3> want;
    if (mode == gpu::DISPLAY_SCALAR_HITS)
      want = {glm::mix(miss, gpu::colour_scale(3.0f / 7.0f), 0.5f), miss, gpu::colour_scale(1.0f), glm::vec3(0.0f)};
    else  // the mean over all samples, hit or not
      want = {gpu::colour_scale(1.5f / 7.0f), gpu::colour_scale(0.0f), gpu::colour_scale(1.0f), glm::vec3(0.0f)};
    for (size_t i = 0; i < want.size(); ++i) {
      glm::uvec3 w = codes_of(want[i]);
      for (int c = 0; c < 3; ++c)  // GPU and CPU may round the blend's last bit differently: 1 code
        EXPECT_NEAR(double((got[i] >> (8 * c)) & 255u), double(w[c]), 1.0) << "mode " << mode << " pixel " << i;
      EXPECT_EQ(got[i] >> 24, 255u);
    }
  }
}

}  // namespace
}  // namespace vkrt
