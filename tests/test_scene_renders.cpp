// The shared scenes through both integrators: every one renders without
// error and without a NaN or infinite pixel, at one sample per pixel and at
// many; MetalRoughSpheres shows its grid of metalness and roughness
// (measured per sphere, not by eye).
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <gtest/gtest.h>

#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "render/camera_setup.hpp"
#include "render_helpers.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// Spearman's rank correlation of x and y (no ties expected to matter: mean ranks).
double rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  auto ranks = [](const std::vector<double>& v) {
    std::vector<size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < order.size();) {
      size_t j = i;
      while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
      for (size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);
      i = j + 1;
    }
    return r;
  };
  std::vector<double> rx = ranks(x), ry = ranks(y);
  double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / rx.size(), my = std::accumulate(ry.begin(), ry.end(), 0.0) / ry.size();
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

struct Sphere {
  double metallic, roughness, mean, stddev;
};

// The grey 7 x 7 grid in front (base colour 0.6, metallic and roughness in
// steps of 1/6), per sphere: the mean and standard deviation of the
// luminance of the pixels whose centre ray hits it (at least 30 pixels).
std::vector<Sphere> grey_spheres(const Scene& scene, const test::GpuRender& r) {
  std::map<uint32_t, std::vector<double>> lum;
  for (size_t i = 0; i < r.out.aov.size(); ++i) {
    uint32_t prim = r.out.aov[i].prim;
    if (prim == gpu::HIT_NONE) continue;
    glm::vec4 p = r.out.image.pixels[i];
    lum[scene.material_ids[prim]].push_back(0.2126 * p.x + 0.7152 * p.y + 0.0722 * p.z);
  }
  std::vector<Sphere> out;
  for (const auto& [m, v] : lum) {
    const Material& mat = scene.materials[m];
    if (v.size() < 30 || std::abs(mat.base_color.x - 0.6f) > 0.01f || std::abs(mat.base_color.z - 0.6f) > 0.01f) continue;
    double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()), var = 0;
    for (double l : v) var += (l - mean) * (l - mean);
    out.push_back({mat.metallic, mat.roughness, mean, std::sqrt(var / double(v.size()))});
  }
  return out;
}

// MetalRoughSpheres under the default light, its own camera: the grid is
// not 49 alike spheres. Per sphere the spread of its pixels' luminance
// (standard deviation) varies across the grid by more than 10x (measured
// 88x: a smooth metal mirrors the constant sky, a slightly rough one a
// bright highlight, a rough one a dim wide lobe; a Lambert-only renderer
// gives about 1.2x); metalness darkens the spheres (rank correlation of
// metallic and mean luminance <= -0.6, measured -0.83), and among the
// metals (metallic >= 2/3) of roughness >= 1/3 the highlight spreads out
// with roughness (rank correlation of roughness and spread <= -0.8,
// measured -0.88).
TEST(MetalRoughSpheres, GridShowsMetalnessAndRoughness) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  Scene scene = load_gltf(test::shared_scenes_dir() +
                          "/khronos-MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb");
  RenderSettings s = test::small_settings(160, 160, 8, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.aovs = true;
  // The light from behind the camera, upper left (the default light before
  // issue 22), which the figures above were measured with: a light along
  // the view shows every sphere's highlight. (With the key light from the
  // side the metallic rank correlation is -0.60.)
  const Camera view = scene_camera(scene, 160, 160);
  const glm::vec3 right = glm::normalize(glm::cross(view.forward, view.up));
  s.light.towards_light = glm::normalize(-view.forward + 0.6f * view.up - 0.4f * right);
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  std::vector<Sphere> grid = grey_spheres(scene, r);
  ASSERT_EQ(grid.size(), 49u) << "the 7 x 7 grey spheres, each seen by 30 pixels or more";
  double lo = 1e30, hi = 0;
  std::vector<double> metallic, mean, rough_metal, spread_metal;
  for (const Sphere& g : grid) {
    lo = std::min(lo, g.stddev);
    hi = std::max(hi, g.stddev);
    metallic.push_back(g.metallic);
    mean.push_back(g.mean);
    if (g.metallic >= 0.66 && g.roughness >= 0.33) {
      rough_metal.push_back(g.roughness);
      spread_metal.push_back(g.stddev);
    }
  }
  EXPECT_GT(hi / lo, 10.0) << "per-sphere spread from " << lo << " to " << hi;
  EXPECT_LE(rank_correlation(metallic, mean), -0.6);
  ASSERT_EQ(rough_metal.size(), 15u);
  EXPECT_LE(rank_correlation(rough_metal, spread_metal), -0.8);
}

// Every shared scene, each integrator, 1 and 16 samples per pixel: it
// renders, no pixel is NaN or infinite, something is lit, and the counters
// add up (one camera ray per sample).
class SceneRenders : public testing::TestWithParam<test::SharedScene> {};

TEST_P(SceneRenders, BothIntegratorsGiveFinitePixels) {
  const test::SharedScene& shared = GetParam();
  if (shared.path.empty()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  Scene scene = load_gltf(shared.path);
  Context& ctx = test::context();
  BuiltBvh bvh = build_bvh(ctx, scene, DEFAULT_BUILDER);
  RenderPass pass(ctx);
  for (uint32_t integrator : {gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH}) {
    RenderSettings s = test::small_settings(32, 24, 1, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
    s.integrator = integrator;
    GpuShading shading = upload_shading(ctx, scene, s);
    for (uint32_t spp : {1u, 16u}) {
      SCOPED_TRACE(testing::Message() << integrator_name(integrator) << ", " << spp << " spp");
      s.spp = spp;
      gpu::RenderParams params =
          make_render_params(scene_camera(scene, s.width, s.height), s, scene.bounds(), bvh.gpu.node_count, shading.lighting);
      RenderOutput out = pass.render(bvh.gpu, shading, params);
      EXPECT_TRUE(test::all_finite(out.image));
      EXPECT_EQ(out.stats.stack_overflows, 0u);
      EXPECT_EQ(out.primary_rays(), uint64_t(32) * 24 * spp);
      EXPECT_GT(test::mean_rgb(out.image), 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shared, SceneRenders, testing::ValuesIn(test::shared_scenes_or_placeholder()),
                         [](const testing::TestParamInfo<test::SharedScene>& info) { return info.param.name; });

}  // namespace
}  // namespace vkrt
