#include "render_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "gpu/two_level_accel.hpp"
#include "render/camera_setup.hpp"
#include "render/shading_data.hpp"
#include "scene/load_scene.hpp"
#include "test_support.hpp"

namespace vkrt::test {

RenderSettings small_settings(uint32_t w, uint32_t h, uint32_t spp, uint32_t sampler, uint32_t filter) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.spp = spp;
  s.sampler = sampler;
  s.filter = filter;
  s.seed = 11;
  s.integrator = gpu::INTEGRATOR_DIRECT;  // the tests choose the path tracer where they mean it
  return s;
}

GpuRender render_gpu(const Scene& scene, const RenderSettings& s, BuilderKind builder, uint64_t budget,
                     Accel layout, bool two_levels) {
  Context& ctx = context();
  std::optional<BuiltBvh> bvh;
  std::optional<TwoLevelBuild> two;
  if (two_levels) {
    EXPECT_TRUE(scene.instances) << "the scene kept no instances";
    two = build_two_level(ctx, *scene.instances, builder, layout, true);
  } else {
    bvh = build_bvh(ctx, scene, builder);
    encode_layout(ctx, scene, *bvh, layout);
  }
  const GpuAccel& accel = two ? two->accel : bvh->gpu;
  GpuShading shading = upload_shading(ctx, scene, s, two_levels);
  gpu::RenderParams params =
      make_render_params(scene_camera(scene, s.width, s.height), s, world_bounds(scene), accel.node_count, shading.lighting);
  RenderPass pass(ctx);
  RenderOutput out = pass.render(accel, shading, params, budget);
  EXPECT_EQ(out.stats.stack_overflows, 0u);
  return {std::move(out), params};
}

CpuRender render_cpu(const Scene& scene, const RenderSettings& s, const gpu::RenderParams& params,
                     bool find_ambiguous) {
  CpuRenderOptions options;
  options.find_ambiguous = find_ambiguous;
  return render_reference(scene, make_shading_data(scene, s), params, options);
}

GpuRender expect_matches_cpu(const Scene& scene, const RenderSettings& s, float tolerance, bool two_levels,
                             Accel layout) {
  RenderSettings with_aov = s;
  with_aov.aovs = true;
  GpuRender gpu_render =
      render_gpu(scene, with_aov, DEFAULT_BUILDER, gpu::WAVEFRONT_DEFAULT_PATHS, layout, two_levels);
  CpuRender cpu = render_cpu(scene, with_aov, gpu_render.params);
  size_t mismatched = 0, ambiguous = 0, hits = 0;
  float worst = 0.0f;
  HitComparison cmp;
  for (size_t i = 0; i < cpu.image.pixels.size(); ++i) {
    ambiguous += cpu.ambiguous[i];
    const gpu::AovPixel& a = gpu_render.out.aov[i];
    hits += a.prim != gpu::HIT_NONE;
    compare_hit(scene.positions, camera_ray(gpu_render.params, uint32_t(i % s.width), uint32_t(i / s.width)),
                gpu::Hit{a.depth, a.prim, a.u, a.v}, cpu.centre_hits[i], cmp);
    if (cpu.ambiguous[i]) continue;
    float d = max_abs_diff(gpu_render.out.image.pixels[i], cpu.image.pixels[i]);
    if (!(d <= tolerance)) {
      if (mismatched++ < 5)
        ADD_FAILURE() << "pixel " << i % s.width << "," << i / s.width << ": GPU " << gpu_render.out.image.pixels[i].x
                      << " " << gpu_render.out.image.pixels[i].y << " " << gpu_render.out.image.pixels[i].z << ", CPU "
                      << cpu.image.pixels[i].x << " " << cpu.image.pixels[i].y << " " << cpu.image.pixels[i].z;
    } else {
      worst = std::max(worst, d);
    }
  }
  EXPECT_EQ(mismatched, 0u) << "pixels that differ from the CPU mirror by more than " << tolerance
                            << " with no ray near an edge (largest difference elsewhere " << worst << ")";
  EXPECT_LT(ambiguous, cpu.image.pixels.size() / 4) << "too many ambiguous pixels for the comparison to mean much";
  EXPECT_TRUE(cmp.exact()) << cmp.summary();
  EXPECT_GT(hits, cpu.image.pixels.size() / 10) << "the scene should cover part of the image";
  EXPECT_TRUE(all_finite(gpu_render.out.image));
  return gpu_render;
}

float max_abs_diff(const glm::vec4& a, const glm::vec4& b) {
  glm::vec4 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z, d.w});
}

double rmse(const Image& a, const Image& b) {
  double sum = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    glm::dvec3 d = glm::dvec3(glm::vec3(a.pixels[i])) - glm::dvec3(glm::vec3(b.pixels[i]));
    sum += glm::dot(d, d) / 3.0;
  }
  return std::sqrt(sum / double(a.pixels.size()));
}

double mean_rgb(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += (double(p.x) + p.y + p.z) / 3.0;
  return image.pixels.empty() ? 0.0 : sum / double(image.pixels.size());
}

testing::AssertionResult all_finite(const Image& image) {
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(image.pixels[i][c]))
        return testing::AssertionFailure() << "pixel " << i % image.width << "," << i / image.width << " channel " << c
                                           << " is " << image.pixels[i][c];
  return testing::AssertionSuccess();
}

}  // namespace vkrt::test
