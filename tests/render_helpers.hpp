// What the image tests share: settings for small renders, a GPU render with
// its parameters, the per-pixel comparison with the CPU mirror
// (render/cpu_render.hpp), and image error measures.
#pragma once
#include <cstdint>

#include <gtest/gtest.h>

#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "render/cpu_render.hpp"
#include "render/render_settings.hpp"
#include "scene/scene.hpp"

namespace vkrt::test {

RenderSettings small_settings(uint32_t w, uint32_t h, uint32_t spp, uint32_t sampler, uint32_t filter);

struct GpuRender {
  RenderOutput out;
  gpu::RenderParams params;
};

// Builds the BVH, uploads the shading data for `s` and renders; expects no
// traversal stack overflow. `two_levels`: the scene's instances in two
// levels (build_two_level, the two-level shading) instead of its flattened
// triangles.
GpuRender render_gpu(const Scene& scene, const RenderSettings& s, BuilderKind builder = DEFAULT_BUILDER,
                     uint64_t budget = gpu::WAVEFRONT_DEFAULT_PATHS, Accel layout = DEFAULT_ACCEL,
                     bool two_levels = false);

// The CPU mirror of the same render (the lighting of `s`).
CpuRender render_cpu(const Scene& scene, const RenderSettings& s, const gpu::RenderParams& params,
                     bool find_ambiguous = true);

// Every pixel of the GPU render of `scene` with `s` equals the CPU
// mirror's within `tolerance` (largest channel difference), except pixels
// where some ray of some sample passes within 1e-4 (barycentric) of a
// triangle edge, whose outcome float rounding may decide; those stay under
// a quarter. The pixel-centre hits (AOVs) agree per ray with the
// double-precision reference. Returns the GPU render. `two_levels`: the GPU
// renders the scene's instances in two levels (render_gpu), the CPU mirror
// its flattened triangles, and the AOVs' hits name flattened primitives.
GpuRender expect_matches_cpu(const Scene& scene, const RenderSettings& s, float tolerance = 1e-4f,
                             bool two_levels = false, Accel layout = DEFAULT_ACCEL);

float max_abs_diff(const glm::vec4& a, const glm::vec4& b);
// Root mean square of the RGB difference over every pixel and channel.
double rmse(const Image& a, const Image& b);
// The mean of the RGB channels over every pixel.
double mean_rgb(const Image& image);
// Whether every channel of every pixel is finite; names the first that is not.
testing::AssertionResult all_finite(const Image& image);

}  // namespace vkrt::test
