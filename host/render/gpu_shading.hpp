// A scene's shading data on the device (render/shading_data.hpp made on the
// host): the buffers the renderer binds (gpu/render_pass.hpp
// ShadingBuffers) and what make_render_params needs to know of the lights.
#pragma once
#include "gpu/render_pass.hpp"
#include "render/render_settings.hpp"
#include "render/shading_data.hpp"
#include "scene/scene.hpp"

namespace vkrt {

struct GpuShading : ShadingBuffers {
  LightingInfo lighting;
};

// `settings`: the integrator and the lighting options (render_settings.hpp);
// `two_levels`: the shading of the scene's instances (make_shading_data).
// Throws vkrt::Error naming the scene when its texels exceed maxStorageBufferRange.
GpuShading upload_shading(Context& context, const Scene& scene, const RenderSettings& settings = {},
                          bool two_levels = false);
GpuShading upload_shading(Context& context, const Scene& scene, const ShadingData& data);

}  // namespace vkrt
