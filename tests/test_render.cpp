// The render pass against its CPU reference, pixel by pixel, and the
// default scene render.
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/camera_setup.hpp"
#include "render/cpu_render.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// Every pixel: the same primitive as the reference (or a tie the comparison
// accepts) and, where the primitive is the same, the same colour within 1e-4.
void expect_render_matches_reference(const Scene& scene, uint32_t width, uint32_t height) {
  Context& ctx = test::context();
  gpu::RenderPush push = make_render_push(scene_camera(scene), width, height, {}, 0);
  for (BuilderKind b : all_builders()) {
    SCOPED_TRACE(builder_name(b));
    BuiltBvh bvh = build_bvh(ctx, scene, b);
    push.node_count = bvh.gpu.node_count;
    RenderOutput gpu_out = RenderPass(ctx).render(bvh.gpu, upload_shading(ctx, scene), push);
    CpuRender cpu = render_reference(scene, push);
    HitComparison cmp;
    size_t colour_mismatches = 0, hit_pixels = 0;
    for (size_t i = 0; i < cpu.hits.size(); ++i) {
      compare_hit(scene.positions, camera_ray(push, uint32_t(i % width), uint32_t(i / width)), gpu_out.hits[i],
                  cpu.hits[i], cmp);
      hit_pixels += gpu_out.hits[i].prim != gpu::HIT_NONE;
      if (gpu_out.hits[i].prim != cpu.hits[i].prim) continue;
      glm::vec4 d = glm::abs(gpu_out.image.pixels[i] - cpu.image.pixels[i]);
      if (std::max({d.x, d.y, d.z, d.w}) > 1e-4f) ++colour_mismatches;
    }
    EXPECT_TRUE(cmp.exact()) << cmp.summary();
    EXPECT_EQ(colour_mismatches, 0u);
    EXPECT_GT(hit_pixels, cpu.hits.size() / 20) << "the scene should cover part of the image";
  }
}

TEST(Render, DefaultSceneMatchesCpuReference) {
  expect_render_matches_reference(load_default_scene(), 96, 72);
}

TEST(Render, SharedSceneMatchesCpuReference) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  expect_render_matches_reference(load_gltf(test::shared_scenes_dir() + "/khronos-Duck/Duck.glb"), 80, 60);
}

TEST(Render, DefaultSceneImageIsNotBlank) {
  Scene scene = load_default_scene();
  Context& ctx = test::context();
  BuiltBvh bvh = build_bvh(ctx, scene, DEFAULT_BUILDER);
  RenderOutput out = RenderPass(ctx).render(
      bvh.gpu, upload_shading(ctx, scene), make_render_push(scene_camera(scene), 64, 48, {}, bvh.gpu.node_count));
  // Most pixels see the box, and the walls give several distinct colours.
  size_t hits = 0;
  std::set<std::tuple<int, int, int>> colours;
  for (size_t i = 0; i < out.hits.size(); ++i) {
    hits += out.hits[i].prim != gpu::HIT_NONE;
    glm::vec4 c = out.image.pixels[i];
    colours.insert({int(c.x * 50), int(c.y * 50), int(c.z * 50)});
  }
  EXPECT_GT(hits, out.hits.size() * 6 / 10);
  EXPECT_GE(colours.size(), 5u);
}

}  // namespace
}  // namespace vkrt
