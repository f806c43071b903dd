// The integrators converge to the CPU mirror's reference: on the built-in
// Cornell box (its ceiling light the only light), the GPU image's RMSE
// against a CPU render of 8x the samples (another sampler and seed) falls
// at least as fast as spp^-1/2 from 4 to 256 samples per pixel, and the
// high-spp image has the reference's mean; path tracing brings light the
// direct integrator does not (the ceiling, lit only by bounces).
#include <cmath>

#include <gtest/gtest.h>

#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "render_helpers.hpp"
#include "scene/default_scene.hpp"

namespace vkrt {
namespace {

class Convergence : public testing::TestWithParam<uint32_t> {};

// RMSE at 4, 16, 64, 256 spp: each 4x step divides it by 1.67 or more
// (2 for spp^-1/2, the reference's own noise included; measured 3.8, 2.4
// and 2.2 for both integrators: Sobol points do better), and at 256 spp the image mean is the reference's within 1%.
TEST_P(Convergence, RmseFallsAsSppToTheMinusHalf) {
  Scene scene = load_default_scene();
  RenderSettings s = test::small_settings(24, 16, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.integrator = GetParam();
  s.max_bounces = 6;
  RenderSettings ref = s;
  ref.sampler = gpu::SAMPLER_RANDOM;
  ref.seed = 99;
  ref.spp = 2048;
  CpuRender cpu = test::render_cpu(scene, ref, make_render_params(scene_camera(scene, ref.width, ref.height), ref, scene.bounds(), 0,
                                                                 make_shading_data(scene, ref).lighting.info),
                                   false);
  ASSERT_TRUE(test::all_finite(cpu.image));
  double previous = 0;
  for (uint32_t spp : {4u, 16u, 64u, 256u}) {
    s.spp = spp;
    test::GpuRender r = test::render_gpu(scene, s);
    ASSERT_TRUE(test::all_finite(r.out.image));
    double e = test::rmse(r.out.image, cpu.image);
    SCOPED_TRACE(testing::Message() << spp << " spp: RMSE " << e << " after " << previous);
    if (previous > 0) EXPECT_LT(e, previous / 1.67);
    previous = e;
    if (spp == 256) EXPECT_NEAR(test::mean_rgb(r.out.image) / test::mean_rgb(cpu.image), 1.0, 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, Convergence, testing::Values(gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH),
                         [](const testing::TestParamInfo<uint32_t>& info) {
                           return std::string(info.param == gpu::INTEGRATOR_PATH ? "Path" : "Direct");
                         });

// The Cornell box's ceiling sees no direct light (the light faces down,
// just below it): black with `direct`, lit with `path`; and the path image
// is brighter everywhere on average (indirect light adds).
TEST(Integrators, PathTracingLightsWhatDirectCannot) {
  Scene scene = load_default_scene();
  RenderSettings s = test::small_settings(32, 32, 16, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  test::GpuRender direct = test::render_gpu(scene, s);
  s.integrator = gpu::INTEGRATOR_PATH;
  test::GpuRender path = test::render_gpu(scene, s);
  // Ceiling pixels: the whole footprint (its corners' rays) meets the
  // ceiling (y = 0.5488 m) inside the room, 1 cm away from the walls and
  // from the light (x 0.213-0.343 m, z 0.227-0.332 m).
  auto on_ceiling = [&](glm::vec2 pos) {
    Ray r = camera_ray(direct.params, pos);
    glm::vec3 o(r.origin_tmin), d(r.dir_tmax);
    if (!(d.y > 0)) return false;
    glm::vec3 q = o + ((0.5488f - o.y) / d.y) * d;
    bool room = q.x > 0.01f && q.x < 0.546f && q.z > 0.01f && q.z < 0.549f;
    bool light = q.x > 0.203f && q.x < 0.353f && q.z > 0.217f && q.z < 0.342f;
    return room && !light;
  };
  size_t ceiling = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      bool all = true;
      for (glm::vec2 o : {glm::vec2(0.0f), glm::vec2(1.0f), glm::vec2(0, 1), glm::vec2(1, 0)})
        all &= on_ceiling(glm::vec2(x, y) + o);
      if (!all) continue;
      size_t i = y * s.width + x;
      ++ceiling;
      EXPECT_EQ(direct.out.image.pixels[i].x, 0.0f) << "ceiling pixel " << x << "," << y;
      EXPECT_GT(path.out.image.pixels[i].x, 0.01f) << "ceiling pixel " << x << "," << y;
    }
  EXPECT_GT(ceiling, 20u);
  EXPECT_GT(test::mean_rgb(path.out.image), 1.2 * test::mean_rgb(direct.out.image));
}

}  // namespace
}  // namespace vkrt
