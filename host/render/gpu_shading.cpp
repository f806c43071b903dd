#include "render/gpu_shading.hpp"

#include <string>

#include "check.hpp"
#include "scene/instances.hpp"

namespace vkrt {

namespace {

// A storage buffer of `data`, or a 16-byte placeholder for a binding the
// scene does not use (its feature is compiled out).
template <typename T>
Buffer storage_or_placeholder(Context& context, const std::vector<T>& data) {
  if (data.empty()) return Buffer(context, 16, STORAGE_USAGE, MemoryKind::DeviceLocal);
  return make_storage_buffer(context, std::span<const T>(data));
}

}  // namespace

GpuShading upload_shading(Context& context, const Scene& scene, const RenderSettings& settings, bool two_levels) {
  return upload_shading(context, scene, make_shading_data(scene, settings, two_levels));
}

GpuShading upload_shading(Context& context, const Scene& scene, const ShadingData& data) {
  uint64_t texel_bytes = uint64_t(data.texels.size()) * 4, limit = context.info().max_storage_buffer_range;
  if (texel_bytes > limit)
    throw Error(scene.source + ": its textures (with their mip levels) need " + std::to_string(texel_bytes) +
                " bytes, more than the device's maxStorageBufferRange of " + std::to_string(limit));
  GpuShading out;
  out.features = data.features;
  const bool two_levels = data.features & gpu::RENDER_FEATURE_INSTANCES;
  out.material_ids = storage_or_placeholder(context, two_levels ? scene.instances->attributes.material_ids
                                                                : scene.material_ids);
  out.materials = storage_or_placeholder(context, data.materials);
  out.normals = storage_or_placeholder(context, data.normals);
  out.tangents = storage_or_placeholder(context, data.tangents);
  out.texcoords = storage_or_placeholder(context, data.texcoords);
  out.colors = storage_or_placeholder(context, data.colors);
  out.textures = storage_or_placeholder(context, data.textures);
  out.texels = storage_or_placeholder(context, data.texels);
  const LightingData& l = data.lighting;
  out.lights = storage_or_placeholder(context, l.lights);
  out.emitters = storage_or_placeholder(context, l.emitters);
  out.emitter_table = storage_or_placeholder(context, l.distribution.table);
  out.env_texels = storage_or_placeholder(context, l.environment.texels);
  out.env_marginal = storage_or_placeholder(context, l.environment.marginal_cdf);
  out.env_conditional = storage_or_placeholder(context, l.environment.conditional_cdf);
  out.lighting = l.info;
  return out;
}

}  // namespace vkrt
