// The render pass against its CPU reference (render/cpu_render.hpp), pixel
// by pixel: supersampling, filters, textures, normals, shadows; exactness
// of constant scenes; shadow acne; passes, tiles and determinism.
#include <cmath>

#include <gtest/gtest.h>

#include "check.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

RenderSettings small_settings(uint32_t w, uint32_t h, uint32_t spp, uint32_t sampler, uint32_t filter) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.sampler = sampler;
  s.filter = filter;
  s.seed = 11;
  return s;
}

struct GpuRender {
  RenderOutput out;
  gpu::RenderParams params;
};

GpuRender render_gpu(const Scene& scene, const RenderSettings& s, BuilderKind builder = DEFAULT_BUILDER,
                     uint64_t budget = uint64_t(1) << 21) {
  Context& ctx = test::context();
  BuiltBvh bvh = build_bvh(ctx, scene, builder);
  gpu::RenderParams params = make_render_params(scene_camera(scene), s, scene.bounds(), bvh.gpu.node_count);
  RenderPass pass(ctx);
  RenderOutput out = pass.render(bvh.gpu, upload_shading(ctx, scene), params, budget);
  EXPECT_EQ(out.stats.stack_overflows, 0u);
  return {std::move(out), params};
}

float max_abs_diff(const glm::vec4& a, const glm::vec4& b) {
  glm::vec4 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z, d.w});
}

// Every pixel equals the CPU reference within 1e-4, except pixels where a
// ray of some sample passes within 1e-4 (barycentric) of a triangle edge,
// whose outcome float rounding may decide; those stay few. The pixel-centre
// hits (AOVs) agree per ray with the double-precision reference.
void expect_matches_cpu(const Scene& scene, const RenderSettings& s) {
  RenderSettings with_aov = s;
  with_aov.aovs = true;
  GpuRender gpu_render = render_gpu(scene, with_aov);
  CpuRenderOptions options;
  options.find_ambiguous = true;
  CpuRender cpu = render_reference(scene, gpu_render.params, options);
  size_t mismatched = 0, ambiguous = 0, hits = 0;
  HitComparison cmp;
  for (size_t i = 0; i < cpu.image.pixels.size(); ++i) {
    ambiguous += cpu.ambiguous[i];
    const gpu::AovPixel& a = gpu_render.out.aov[i];
    hits += a.prim != gpu::HIT_NONE;
    compare_hit(scene.positions, camera_ray(gpu_render.params, uint32_t(i % s.width), uint32_t(i / s.width)),
                gpu::Hit{a.depth, a.prim, a.u, a.v}, cpu.centre_hits[i], cmp);
    if (!cpu.ambiguous[i] && max_abs_diff(gpu_render.out.image.pixels[i], cpu.image.pixels[i]) > 1e-4f) ++mismatched;
  }
  EXPECT_EQ(mismatched, 0u) << "pixels that differ from the CPU reference with no ray near an edge";
  EXPECT_LT(ambiguous, cpu.image.pixels.size() / 4) << "too many ambiguous pixels for the comparison to mean much";
  EXPECT_TRUE(cmp.exact()) << cmp.summary();
  EXPECT_GT(hits, cpu.image.pixels.size() / 10) << "the scene should cover part of the image";
}

TEST(Render, DefaultSceneMatchesCpuReferencePerPixel) {
  expect_matches_cpu(load_default_scene(), small_settings(48, 36, 4, gpu::SAMPLER_STRATIFIED, gpu::FILTER_TENT));
}

TEST(Render, AmbientOcclusionMatchesCpuReferencePerPixel) {
  RenderSettings s = small_settings(32, 24, 2, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.ao_samples = 3;
  expect_matches_cpu(load_default_scene(), s);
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
  scene.camera.reset();  // its own camera sees the duck small in a 4:3 image
  ASSERT_FALSE(scene.normals.empty());
  ASSERT_FALSE(scene.textures.empty());
  expect_matches_cpu(scene, small_settings(40, 30, 2, gpu::SAMPLER_RANDOM, gpu::FILTER_TENT));
}

// Shadows per pixel at one sample per pixel: a pixel is in shadow on the
// GPU (its colour changes when shadow rays are turned off) exactly where it
// is on the CPU, unless a ray passes near an edge.
TEST(Render, ShadowsMatchCpuVisibilityPerPixel) {
  Scene scene = load_default_scene();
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

// A scene whose every sample has the same colour (the background: no
// triangles) gives that colour exactly, for every sampler and filter.
TEST(Render, ConstantSceneMeanIsExact) {
  Scene empty;
  empty.source = "empty";
  empty.materials.push_back({});
  for (uint32_t sampler : {gpu::SAMPLER_RANDOM, gpu::SAMPLER_STRATIFIED, gpu::SAMPLER_R2, gpu::SAMPLER_SOBOL})
    for (uint32_t filter : {gpu::FILTER_BOX, gpu::FILTER_TENT, gpu::FILTER_GAUSSIAN}) {
      RenderSettings s = small_settings(13, 7, 5, sampler, filter);
      s.light.background = glm::vec3(0.5f, 0.25f, 1.0f);
      GpuRender r = render_gpu(empty, s);
      for (const glm::vec4& p : r.out.image.pixels)
        ASSERT_EQ(p, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f)) << "sampler " << sampler << " filter " << filter;
    }
}

double rmse(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    glm::dvec3 d = glm::dvec3(glm::vec3(a.pixels[i])) - glm::dvec3(glm::vec3(b.pixels[i]));
    sum += glm::dot(d, d) / 3.0;
  }
  return std::sqrt(sum / double(a.pixels.size()));
}

// At high spp the GPU image converges to the CPU reference rendered with a
// different sampler and 4x the samples: RMSE below 0.01 (measured: ~0.004),
// while 1 spp is far off (> 0.03).
TEST(Render, HighSppConvergesToCpuReference) {
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(32, 24, 256, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  GpuRender gpu_high = render_gpu(scene, s);
  RenderSettings ref = s;
  ref.sampler = gpu::SAMPLER_RANDOM;
  ref.spp = 1024;
  ref.seed = 99;
  CpuRender cpu = render_reference(scene, make_render_params(scene_camera(scene), ref, scene.bounds(), 0));
  s.spp = 1;
  GpuRender gpu_low = render_gpu(scene, s);
  double high = rmse(gpu_high.out.image, cpu.image), low = rmse(gpu_low.out.image, cpu.image);
  EXPECT_LT(high, 0.01);
  EXPECT_GT(low, 0.03);
  EXPECT_LT(high, 0.25 * low);
}

// A plane lit at a grazing angle (2 degrees), at the origin and far from it:
// every pixel that sees the plane is lit (its shadow rays never re-hit it).
class ShadowAcne : public testing::TestWithParam<glm::vec3> {};

TEST_P(ShadowAcne, GrazingLightLeavesEveryPixelLit) {
  glm::vec3 o = GetParam();
  Scene plane;
  plane.source = "plane";
  plane.materials.push_back({});
  glm::vec3 a = o + glm::vec3(-10, -10, 0), b = o + glm::vec3(10, -10, 0), c = o + glm::vec3(10, 10, 0),
            d = o + glm::vec3(-10, 10, 0);
  plane.positions = {a, b, c, a, c, d};
  plane.material_ids = {0, 0};
  Camera cam;
  cam.position = o + glm::vec3(0.0f, -1.0f, 3.0f);
  cam.forward = glm::normalize(glm::vec3(0.0f, 0.3f, -1.0f));
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 1, 0)), cam.forward));
  plane.camera = cam;
  RenderSettings s = small_settings(64, 48, 2, gpu::SAMPLER_RANDOM, gpu::FILTER_BOX);
  float elevation = glm::radians(2.0f);
  s.light.towards_light = glm::vec3(std::cos(elevation), 0.0f, std::sin(elevation));
  s.light.ambient = 0.0f;
  s.aovs = true;
  GpuRender r = render_gpu(plane, s);
  size_t seen = 0, dark = 0;
  for (size_t i = 0; i < r.out.image.pixels.size(); ++i) {
    if (r.out.aov[i].prim == gpu::HIT_NONE) continue;
    ++seen;
    dark += r.out.image.pixels[i].x < 0.5f * std::sin(elevation);
  }
  EXPECT_GT(seen, r.out.image.pixels.size() / 2);
  EXPECT_EQ(dark, 0u) << "pixels with shadow acne";
}

INSTANTIATE_TEST_SUITE_P(Offsets, ShadowAcne, testing::Values(glm::vec3(0.0f), glm::vec3(1e5f, 1e5f, 0.0f)));

// 1024 samples per pixel in many small dispatches finish, and the image does
// not depend on the split: bit-identical across runs and budgets.
TEST(Render, ThousandSppInPassesIsBitIdentical) {
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(24, 16, 1024, gpu::SAMPLER_SOBOL, gpu::FILTER_TENT);
  GpuRender a = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 16);
  GpuRender b = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 16);
  EXPECT_GT(a.out.dispatches, 10u);
  EXPECT_EQ(a.out.primary_rays(), uint64_t(24) * 16 * 1024);
  EXPECT_EQ(a.out.image.pixels, b.out.image.pixels);
  GpuRender c = render_gpu(scene, s, DEFAULT_BUILDER, 1u << 21);
  EXPECT_LT(c.out.dispatches, a.out.dispatches);
  EXPECT_EQ(a.out.image.pixels, c.out.image.pixels) << "the split into passes changed the image";
}

TEST(Render, TilesGiveTheSameImageAsOneDispatch) {
  Scene scene = load_default_scene();
  RenderSettings s = small_settings(40, 30, 6, gpu::SAMPLER_STRATIFIED, gpu::FILTER_GAUSSIAN);
  s.aovs = true;
  GpuRender tiled = render_gpu(scene, s, DEFAULT_BUILDER, 100);  // 50 samples per dispatch: 1-row tiles
  GpuRender whole = render_gpu(scene, s);
  EXPECT_EQ(whole.out.dispatches, 1u);
  EXPECT_EQ(tiled.out.dispatches, 30u * 6u);
  EXPECT_EQ(tiled.out.image.pixels, whole.out.image.pixels);
  for (size_t i = 0; i < whole.out.aov.size(); ++i) ASSERT_EQ(tiled.out.aov[i].prim, whole.out.aov[i].prim);
}

TEST(Render, PlanBoundsEveryDispatch) {
  RenderSettings s = small_settings(16384, 16384, 4096, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.ao_samples = 8;
  gpu::RenderParams p = make_render_params(Camera{}, s, Bounds{}, 1);
  RenderPlan plan = plan_render(p, uint64_t(1) << 21);
  EXPECT_LE(uint64_t(plan.tile_rows) * p.width * plan.samples_per_pass * 10, uint64_t(1) << 21);
  EXPECT_GE(plan.tile_rows, 1u);
  EXPECT_LE(uint64_t(plan.tile_rows) * p.width, uint64_t(1) << 20);
}

TEST(Render, SceneWithoutTexturesOrNormalsBindsNone) {
  Context& ctx = test::context();
  Scene plain = load_default_scene();
  ASSERT_TRUE(plain.normals.empty() && plain.textures.empty());
  GpuShading shading = upload_shading(ctx, plain);
  EXPECT_FALSE(shading.has_normals());
  EXPECT_FALSE(shading.has_textures());
  EXPECT_FALSE(shading.texcoords || shading.texels);
  if (!test::shared_scenes_present()) return;
  GpuShading duck = upload_shading(ctx, load_gltf(test::shared_scenes_dir() + "/khronos-Duck/Duck.glb"));
  EXPECT_TRUE(duck.has_normals());
  EXPECT_TRUE(duck.has_textures());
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
