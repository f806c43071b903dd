// CPU reference of the renderer: the same camera samples, filter and
// shading as the wavefront stages (wf_generate.comp, wf_shade.comp,
// wf_resolve.comp, wf_accumulate.comp; the shared headers camera.h,
// sampling.h, filter.h, shading.h), with every ray's visibility from the
// double-precision reference (ref/brute_force.hpp). Used by the image tests.
#pragma once
#include <vector>

#include "image/image.hpp"
#include "ref/brute_force.hpp"
#include "render/shading_data.hpp"
#include "render_push.h"
#include "scene/scene.hpp"

namespace vkrt {

// The primary ray through image position `pos` (pixels from the top left),
// as wf_generate.comp computes it.
Ray camera_ray(const gpu::RenderParams& params, glm::vec2 pos);
// The ray through the centre of pixel (x, y).
Ray camera_ray(const gpu::RenderParams& params, uint32_t x, uint32_t y);
// Every pixel's centre ray, row by row from the top.
std::vector<Ray> camera_rays(const gpu::RenderParams& params);

struct CpuRenderOptions {
  // Flag pixels where some ray of a sample passes within edge_epsilon
  // (barycentric) of a triangle's edge, so that float rounding may decide
  // its outcome: brute force over every triangle, for small scenes only.
  bool find_ambiguous = false;
  double edge_epsilon = 1e-4;
  unsigned threads = 2;
};

struct CpuRender {
  Image image;
  std::vector<RefHit> centre_hits;  // the pixel-centre ray's hit, per pixel
  std::vector<uint8_t> ambiguous;   // per pixel, with find_ambiguous
  std::vector<float> lit;           // per pixel: the share of samples whose hit is lit (shadow ray escapes)
};

// With the default lighting (make_shading_data(scene)), or with `data`.
CpuRender render_reference(const Scene& scene, const gpu::RenderParams& params, const CpuRenderOptions& options = {});
CpuRender render_reference(const Scene& scene, const ShadingData& data, const gpu::RenderParams& params,
                           const CpuRenderOptions& options = {});

}  // namespace vkrt
