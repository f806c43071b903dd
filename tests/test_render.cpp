// The render pass against its CPU reference (render/cpu_render.hpp), pixel
// by pixel: supersampling, filters, textures, normals, shadows; exactness
// of constant scenes; shadow acne; passes, tiles and determinism.
#include <cmath>
#include <cstring>
#include <tuple>

#include <gtest/gtest.h>

#include "check.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "render_helpers.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::GpuRender;
using test::render_gpu;
using test::small_settings;
using test::expect_matches_cpu;
using test::rmse;

// The built-in Cornell box without its ceiling light's emission: a file
// with no light, so the default directional light (with its shadow rays and
// ambient term) lights it.
Scene default_lit_box() {
  Scene box = load_default_scene();
  for (Material& m : box.materials) m.emissive = glm::vec3(0.0f);
  return box;
}

TEST(Render, DefaultSceneMatchesCpuReferencePerPixel) {
  expect_matches_cpu(load_default_scene(), small_settings(48, 36, 4, gpu::SAMPLER_STRATIFIED, gpu::FILTER_TENT));
}

TEST(Render, DefaultLightMatchesCpuReferencePerPixel) {
  expect_matches_cpu(default_lit_box(), small_settings(48, 36, 4, gpu::SAMPLER_STRATIFIED, gpu::FILTER_TENT));
}

TEST(Render, AmbientOcclusionMatchesCpuReferencePerPixel) {
  RenderSettings s = small_settings(32, 24, 2, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.ao_samples = 3;
  expect_matches_cpu(default_lit_box(), s);
}

// Issue 22, item 6: depth of field. The thin lens's rays (camera.h) match
// the CPU mirror pixel by pixel, in both integrators, and the lens blurs:
// against the pinhole image of the same samples, pixels change away from
// the focus plane.
TEST(Render, ThinLensMatchesCpuReferencePerPixel) {
  const Scene box = load_default_scene();
  RenderSettings s = small_settings(40, 30, 6, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.aperture = 0.03f;
  s.focus_distance = 0.9f;  // the back wall of the 0.56-unit box, seen from its file camera
  GpuRender lens = expect_matches_cpu(box, s);
  s.integrator = gpu::INTEGRATOR_PATH;
  s.max_bounces = 2;
  expect_matches_cpu(box, s);
  RenderSettings pinhole = small_settings(40, 30, 6, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  GpuRender sharp = render_gpu(box, pinhole);
  EXPECT_GT(rmse(lens.out.image, sharp.out.image), 1e-3) << "the lens changes the image";
}

// The focus distance defaults to the scene centre's depth, and a focus
// distance of zero never reaches the kernel.
TEST(Render, ThinLensFocusDefaultsToTheSceneCentre) {
  const Scene box = load_default_scene();
  RenderSettings s = small_settings(8, 8, 1, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.aperture = 0.05f;
  const Camera camera = scene_camera(box, 8, 8);
  const gpu::RenderParams p = make_render_params(camera, s, box.bounds(), 0, LightingInfo{});
  EXPECT_NEAR(p.focus_distance, glm::dot(box.bounds().centre() - camera.position, camera.forward), 1e-5f);
  EXPECT_NEAR(p.right.w * glm::length(glm::vec3(p.right)), 0.05f, 1e-6f);
  EXPECT_NEAR(p.up.w * glm::length(glm::vec3(p.up)), 0.05f, 1e-6f);
  s.aperture = 0.0f;
  const gpu::RenderParams pin = make_render_params(camera, s, box.bounds(), 0, LightingInfo{});
  EXPECT_EQ(pin.right.w, 0.0f);
  // The pixel's ray finds the depth of what it hits: the box's back wall at the image centre.
  std::optional<float> d = focus_distance_at(box, camera, 64, 64, {32.0f, 32.0f});
  ASSERT_TRUE(d.has_value());
  EXPECT_GT(*d, 0.5f);
  EXPECT_LT(*d, 1.2f);
  EXPECT_FALSE(focus_distance_at(box, look_at_camera({0, 0, 5}, {0, 0, 10}, {0, 1, 0}, 0.5f), 8, 8, {4, 4}));
}

TEST(Render, TexturedSceneMatchesCpuReferencePerPixel) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  Scene scene = load_gltf(test::shared_scenes_dir() + "/khronos-BoxTextured/BoxTextured.glb");
  ASSERT_FALSE(scene.textures.empty());
  expect_matches_cpu(scene, small_settings(40, 30, 3, gpu::SAMPLER_R2, gpu::FILTER_BOX));
}

TEST(Render, NormalMappedTexturedDuckMatchesCpuReferencePerPixel) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  Scene scene = load_gltf(test::shared_scenes_dir() + "/khronos-Duck/Duck.glb");
  scene.cameras.clear();  // its own camera sees the duck small in a 4:3 image
  ASSERT_FALSE(scene.normals.empty());
  ASSERT_FALSE(scene.textures.empty());
  expect_matches_cpu(scene, small_settings(40, 30, 2, gpu::SAMPLER_RANDOM, gpu::FILTER_TENT));
}

// Shadows per pixel at one sample per pixel: a pixel is in shadow on the
// GPU (its colour changes when shadow rays are turned off) exactly where it
// is on the CPU, unless a ray passes near an edge.
TEST(Render, ShadowsMatchCpuVisibilityPerPixel) {
  Scene scene = default_lit_box();
  RenderSettings s = small_settings(64, 48, 1, gpu::SAMPLER_RANDOM, gpu::FILTER_BOX);
  GpuRender on = render_gpu(scene, s);
  s.shadows = false;
  GpuRender off = render_gpu(scene, s);
  CpuRenderOptions options;
  options.find_ambiguous = true;
  CpuRender cpu = render_reference(scene, on.params, options);
  CpuRender cpu_off = render_reference(scene, off.params, options);
  size_t shadowed = 0, lit = 0, disagree = 0;
  for (size_t i = 0; i < cpu.image.pixels.size(); ++i) {
    bool gpu_shadow = on.out.image.pixels[i] != off.out.image.pixels[i];
    bool cpu_shadow = cpu.image.pixels[i] != cpu_off.image.pixels[i];
    shadowed += gpu_shadow;
    lit += cpu.lit[i] > 0.5f;
    if (gpu_shadow != cpu_shadow && !cpu.ambiguous[i]) {
      ++disagree;
      ADD_FAILURE() << "pixel " << i % s.width << "," << i / s.width << ": shadowed on the GPU " << gpu_shadow;
    }
  }
  EXPECT_EQ(disagree, 0u);
  EXPECT_GT(shadowed, cpu.image.pixels.size() / 50) << "the default scene should cast shadows";
  EXPECT_GT(lit, cpu.image.pixels.size() / 10);
}

// A scene whose every sample has the same colour gives that colour, for
// every sampler and filter: exactly when the colour is a power of two (then
// sum(w c) = c sum(w) in float), within 2 ulps otherwise (sum(w c) / sum(w)
// rounds). Two scenes: no triangles (every sample sees the background), and
// the Cornell box with every material and the background at c, ambient 1
// (every hit shades to c * 1 exactly, shadows or not).
uint32_t ulps_apart(float a, float b) {
  return uint32_t(std::abs(int64_t(glm::floatBitsToInt(a)) - int64_t(glm::floatBitsToInt(b))));
}

TEST(Render, ConstantSceneMeanIsExact) {
  Scene empty;
  empty.source = "empty";
  empty.materials.push_back({});
  Scene box = default_lit_box();
  Context& ctx = test::context();
  RenderPass pass(ctx);
  for (const glm::vec3 colour : {glm::vec3(0.5f, 0.25f, 1.0f), glm::vec3(0.3f, 0.7f, 0.1f)}) {
    bool powers_of_two = colour.x == 0.5f;
    for (Material& m : box.materials) m.base_color = glm::vec4(colour, 1.0f);
    for (const Scene* scene : {&empty, &box}) {
      BuiltBvh bvh = build_bvh(ctx, *scene, DEFAULT_BUILDER);
      GpuShading shading = upload_shading(ctx, *scene);
      for (uint32_t sampler : {gpu::SAMPLER_RANDOM, gpu::SAMPLER_STRATIFIED, gpu::SAMPLER_R2, gpu::SAMPLER_SOBOL})
        for (uint32_t filter : {gpu::FILTER_BOX, gpu::FILTER_TENT, gpu::FILTER_GAUSSIAN}) {
          SCOPED_TRACE(testing::Message() << "sampler " << sampler << " filter " << filter << " colour " << colour.x
                                          << " scene " << scene->source);
          RenderSettings s = small_settings(13, 7, 5, sampler, filter);
          s.light.background = colour;
          s.light.ambient = 1.0f;
          RenderOutput out = pass.render(
              bvh.gpu, shading,
              make_render_params(scene_camera(*scene, s.width, s.height), s, scene->bounds(), bvh.gpu.node_count, shading.lighting));
          for (const glm::vec4& p : out.image.pixels) {
            if (powers_of_two) ASSERT_EQ(p, glm::vec4(colour, 1.0f));
            for (int c = 0; c < 3; ++c) ASSERT_LE(ulps_apart(p[c], colour[c]), 2u) << p[c] << " vs " << colour[c];
          }
        }
    }
  }
}

// A plane lit at a grazing angle (2 degrees), at the origin and far from it,
// flat (z = 0: the offset works on z alone) and tilted (every coordinate far
// from 0: the integer-ulp offset): every pixel that sees the plane is as
// bright as without shadow rays (ambient 0); one shadowed sample of a
// pixel's two would give half of it.
struct AcneCase {
  glm::vec3 origin;
  float tilt;
};
class ShadowAcne : public testing::TestWithParam<AcneCase> {};

TEST_P(ShadowAcne, GrazingLightLeavesEveryPixelLit) {
  glm::vec3 o = GetParam().origin;
  glm::vec3 n = glm::normalize(glm::vec3(GetParam().tilt, 0.2f * GetParam().tilt, 1.0f));
  glm::vec3 t = glm::normalize(glm::cross(glm::vec3(0, 1, 0), n)), bt = glm::cross(n, t);
  Scene plane;
  plane.source = "plane";
  plane.materials.push_back({});
  glm::vec3 a = o - 10.0f * t - 10.0f * bt, b = o + 10.0f * t - 10.0f * bt, c = o + 10.0f * t + 10.0f * bt,
            d = o - 10.0f * t + 10.0f * bt;
  plane.positions = {a, b, c, a, c, d};
  plane.material_ids = {0, 0};
  Camera cam;
  cam.position = o - 1.0f * bt + 3.0f * n;
  cam.forward = glm::normalize(0.3f * bt - n);
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, bt), cam.forward));
  plane.cameras = {{cam, "test"}};
  RenderSettings s = small_settings(64, 48, 2, gpu::SAMPLER_RANDOM, gpu::FILTER_BOX);
  float elevation = glm::radians(2.0f);
  s.light.towards_light = std::cos(elevation) * t + std::sin(elevation) * n;
  s.light.ambient = 0.0f;
  s.aovs = true;
  GpuRender r = render_gpu(plane, s);
  s.shadows = false;
  GpuRender unshadowed = render_gpu(plane, s);
  size_t seen = 0, dark = 0;
  for (size_t i = 0; i < r.out.image.pixels.size(); ++i) {
    if (r.out.aov[i].prim == gpu::HIT_NONE) continue;
    ++seen;
    EXPECT_GT(unshadowed.out.image.pixels[i].x, 0.0f) << "the light should reach the plane";
    dark += r.out.image.pixels[i].x < 0.999f * unshadowed.out.image.pixels[i].x;
  }
  EXPECT_GT(seen, r.out.image.pixels.size() / 2);
  EXPECT_EQ(dark, 0u) << "pixels with shadow acne";
}

INSTANTIATE_TEST_SUITE_P(Offsets, ShadowAcne,
                         testing::Values(AcneCase{glm::vec3(0.0f), 0.0f}, AcneCase{glm::vec3(1e5f, 1e5f, 0.0f), 0.0f},
                                         AcneCase{glm::vec3(0.0f), 0.4f}, AcneCase{glm::vec3(1e5f, 1e5f, 0.0f), 0.4f}),
                         [](const testing::TestParamInfo<AcneCase>& info) {
                           return std::string(info.param.origin.x == 0.0f ? "Origin" : "Far") +
                                  (info.param.tilt == 0.0f ? "Flat" : "Tilted");
                         });

// 1024 samples per pixel in many small dispatches finish, and the image does
// not depend on the split: bit-identical across runs and budgets.
TEST(Render, ThousandSppInPassesIsBitIdentical) {
  Scene scene = default_lit_box();
  RenderSettings s = small_settings(24, 16, 1024, gpu::SAMPLER_SOBOL, gpu::FILTER_TENT);
  GpuRender a = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 12);
  GpuRender b = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 12);
  EXPECT_EQ(a.out.dispatches, 103u);  // 4096 samples per call: 10 of each of the 384 pixels
  EXPECT_EQ(a.out.primary_rays(), uint64_t(24) * 16 * 1024);
  EXPECT_EQ(a.out.image.pixels, b.out.image.pixels);
  GpuRender c = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 21);
  EXPECT_EQ(c.out.dispatches, 1024u / MAX_SAMPLES_PER_PASS);
  EXPECT_EQ(a.out.image.pixels, c.out.image.pixels) << "the split into passes changed the image";
}

TEST(Render, TilesGiveTheSameImageAsOneDispatch) {
  Scene scene = default_lit_box();
  RenderSettings s = small_settings(40, 30, 6, gpu::SAMPLER_STRATIFIED, gpu::FILTER_GAUSSIAN);
  s.aovs = true;
  // 37 samples per call: tiles of 37 pixels across row ends, the last one shorter.
  GpuRender tiled = render_gpu(scene, s, DEFAULT_BUILDER, 37);
  GpuRender whole = render_gpu(scene, s);
  EXPECT_EQ(whole.out.dispatches, 1u);
  EXPECT_EQ(tiled.out.dispatches, 33u * 6u);  // ceil(1200 / 37) tiles x 6 passes
  EXPECT_EQ(tiled.out.image.pixels, whole.out.image.pixels);
  for (size_t i = 0; i < whole.out.aov.size(); ++i) ASSERT_EQ(tiled.out.aov[i].prim, whole.out.aov[i].prim);
}

// The same for the path tracer in the emissive box: a path's random numbers
// depend on its pixel and sample alone, not on the dispatch it ran in.
TEST(Render, PathTilesGiveTheSameImageAsOneDispatch) {
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(40, 30, 6, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.integrator = gpu::INTEGRATOR_PATH;
  s.max_bounces = 5;
  GpuRender tiled = render_gpu(scene, s, DEFAULT_BUILDER, 300);
  GpuRender whole = render_gpu(scene, s);
  EXPECT_EQ(whole.out.dispatches, 1u);
  EXPECT_GT(tiled.out.dispatches, 6u);
  EXPECT_EQ(tiled.out.image.pixels, whole.out.image.pixels);
  EXPECT_EQ(tiled.out.rays(), whole.out.rays());
}

// A tile larger than the paths in flight is rendered in waves
// (RenderPass::record): the same image, AOVs and ray counts, bit for bit,
// down to a capacity of 7 paths, where a pixel's 9 samples take two waves.
// The Cornell box, path traced with AOVs: its BVH, shading and parameters.
struct PathTracedBox {
  BuiltBvh bvh;
  GpuShading shading;
  gpu::RenderParams params;
};

PathTracedBox path_traced_box(uint32_t width, uint32_t height, uint32_t spp, uint32_t bounces, uint32_t filter) {
  Context& ctx = test::context();
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(width, height, spp, gpu::SAMPLER_SOBOL, filter);
  s.integrator = gpu::INTEGRATOR_PATH;
  s.max_bounces = bounces;
  s.aovs = true;
  PathTracedBox box{build_bvh(ctx, scene, DEFAULT_BUILDER), upload_shading(ctx, scene, s), {}};
  box.params = make_render_params(scene_camera(scene, width, height), s, scene.bounds(), box.bvh.gpu.node_count,
                                  box.shading.lighting);
  return box;
}

TEST(Render, WavesGiveTheSameImageAsOneWave) {
  Context& ctx = test::context();
  const PathTracedBox box = path_traced_box(20, 15, 9, 4, gpu::FILTER_GAUSSIAN);
  RenderPass one_wave(ctx), small(ctx, {}, 7);
  const RenderOutput a = one_wave.render(box.bvh.gpu, box.shading, box.params);
  const RenderOutput b = small.render(box.bvh.gpu, box.shading, box.params);
  EXPECT_EQ(a.waves, 1u);
  EXPECT_EQ(b.waves, 20u * 15u * 2u);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.rays(), b.rays());
  EXPECT_EQ(a.nodes_visited(), b.nodes_visited());
  ASSERT_EQ(a.aov.size(), b.aov.size());
  for (size_t i = 0; i < a.aov.size(); ++i) ASSERT_EQ(std::memcmp(&a.aov[i], &b.aov[i], sizeof(gpu::AovPixel)), 0) << i;
}

// With stage timing (vkrt render --profile) a render reports every stage's
// GPU time; they add up to the render's, and the image is the same.
TEST(Render, StageTimesCoverEveryStageAndAddUpToTheGpuTime) {
  Context& ctx = test::context();
  const PathTracedBox box = path_traced_box(16, 12, 4, 3, gpu::FILTER_BOX);
  RenderPass timed(ctx), plain(ctx);
  timed.set_stage_timing(true);
  const RenderOutput a = timed.render(box.bvh.gpu, box.shading, box.params);
  const RenderOutput b = plain.render(box.bvh.gpu, box.shading, box.params);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_TRUE(b.stage_ms.empty());
  if (ctx.info().timestamp_valid_bits == 0) GTEST_SKIP() << "the device has no timestamps";
  double sum = 0;
  for (const char* stage : {"aov", "generate", "trace", "shade", "queue", "shadow", "resolve", "accumulate"}) {
    ASSERT_TRUE(a.stage_ms.count(stage)) << stage;
    EXPECT_GE(a.stage_ms.at(stage), 0.0) << stage;
  }
  for (const auto& [name, ms] : a.stage_ms) sum += ms;
  EXPECT_NEAR(sum, a.gpu_ms, 1e-6 * a.gpu_ms + 1e-9);
}

// Every call renders at most the budget's camera samples (paths), its tile
// holds at most 2^20 pixels and at most 64 samples of each, from a 1x1
// image at 2^20 spp to 16384^2 with 1024 AO rays per sample.
TEST(Render, PlanBoundsEveryDispatch) {
  const uint64_t budget = gpu::WAVEFRONT_DEFAULT_PATHS;
  for (auto [w, h, spp, ao] : {std::tuple{16384u, 16384u, 4096u, 8u}, std::tuple{16384u, 16384u, 16u, 1024u},
                               std::tuple{1u, 1u, 1u << 20, 0u}, std::tuple{7u, 3u, 1000u, 3u}}) {
    RenderSettings s = small_settings(w, h, spp, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
    s.ao_samples = ao;
    gpu::RenderParams p = make_render_params(Camera{}, s, Bounds{}, 1, LightingInfo{});
    RenderPlan plan = plan_render(p, budget);
    SCOPED_TRACE(testing::Message() << w << "x" << h << " spp " << spp << " ao " << ao);
    EXPECT_LE(uint64_t(plan.tile_pixels) * plan.samples_per_pass, budget);
    EXPECT_GE(plan.tile_pixels, 1u);
    EXPECT_LE(plan.tile_pixels, MAX_TILE_PIXELS);
    EXPECT_LE(plan.samples_per_pass, MAX_SAMPLES_PER_PASS);
    uint64_t pixels = uint64_t(w) * h;
    EXPECT_EQ(plan.dispatches, (pixels + plan.tile_pixels - 1) / plan.tile_pixels *
                                   ((spp + plan.samples_per_pass - 1) / plan.samples_per_pass));
  }
}

// A scene compiles in only the features it has; the buffers of the others
// are 16-byte placeholders.
TEST(Render, SceneWithoutTexturesOrNormalsCompilesNeither) {
  Context& ctx = test::context();
  Scene plain = load_default_scene();
  ASSERT_TRUE(plain.normals.empty() && plain.textures.empty());
  GpuShading shading = upload_shading(ctx, plain);
  EXPECT_FALSE(shading.has(gpu::RENDER_FEATURE_NORMALS));
  EXPECT_FALSE(shading.has(gpu::RENDER_FEATURE_TEXTURES));
  EXPECT_EQ(shading.texcoords.size(), 16u);
  EXPECT_EQ(shading.texels.size(), 16u);
  if (!test::shared_scenes_present()) GTEST_SKIP() << "the Duck's half needs ../shared/scenes, which is absent";
  GpuShading duck = upload_shading(ctx, load_gltf(test::shared_scenes_dir() + "/khronos-Duck/Duck.glb"));
  EXPECT_TRUE(duck.has(gpu::RENDER_FEATURE_NORMALS));
  EXPECT_TRUE(duck.has(gpu::RENDER_FEATURE_TEXTURES));
  EXPECT_FALSE(duck.has(gpu::RENDER_FEATURE_ALPHA));
}

TEST(Render, InvalidParametersAreRefused) {
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(8, 8, 0, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  EXPECT_THROW(render_gpu(scene, s), Error);
  s.spp = 1;
  s.width = 0;
  EXPECT_THROW(render_gpu(scene, s), Error);
}

}  // namespace
}  // namespace vkrt
