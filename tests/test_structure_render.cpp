// vkrt render over every acceleration structure (--structure): the same
// image and primitive AOV as over the BVH, pixel for pixel (every
// structure finds the same closest hits, ties to the lower id).
#include <gtest/gtest.h>

#include "gpu/build_structure.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "render/camera_setup.hpp"
#include "render_helpers.hpp"
#include "scene/default_scene.hpp"
#include "scene/procedural.hpp"
#include "structure_helpers.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

RenderOutput render_structure(const Scene& scene, const RenderSettings& s, Accel kind) {
  Context& ctx = test::context();
  const BuiltStructure built = build_structure(ctx, scene, kind, DEFAULT_BUILDER);
  const GpuAccel& traced = built.bvh ? built.bvh->gpu : built.gpu;
  GpuShading shading = upload_shading(ctx, scene, s);
  const gpu::RenderParams params =
      make_render_params(scene_camera(scene, s.width, s.height), s, scene.bounds(), traced.node_count, shading.lighting);
  RenderPass pass(ctx);
  RenderOutput out = pass.render(traced, shading, params);
  EXPECT_EQ(out.stats.stack_overflows, 0u);
  return out;
}

TEST(StructureRender, EveryStructureRendersTheBvhsImage) {
  for (const Scene& scene : {load_default_scene(), make_procedural_scene("procedural:spheres:5000")}) {
    SCOPED_TRACE(scene.source);
    RenderSettings s = test::small_settings(48, 36, 2, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
    s.aovs = true;
    const RenderOutput bvh = render_structure(scene, s, Accel::Bvh2);
    for (Accel kind : test::cell_structures()) {
      SCOPED_TRACE(accel_name(kind));
      const RenderOutput other = render_structure(scene, s, kind);
      ASSERT_EQ(other.image.pixels.size(), bvh.image.pixels.size());
      size_t differ = 0;
      for (size_t i = 0; i < bvh.image.pixels.size(); ++i)
        differ += other.image.pixels[i] != bvh.image.pixels[i] || other.aov[i].prim != bvh.aov[i].prim;
      EXPECT_EQ(differ, 0u);
      EXPECT_EQ(other.rays(), bvh.rays());
    }
  }
}

}  // namespace
}  // namespace vkrt
