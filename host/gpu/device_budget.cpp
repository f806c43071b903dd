#include "gpu/device_budget.hpp"

#include <cstdio>

#include "bvh_node.h"
#include "check.hpp"
#include "instance.h"
#include "scene/instances.hpp"
#include "ray.h"
#include "triangle.h"

namespace vkrt {

namespace {

std::string mib(uint64_t bytes) {
  char s[48];
  std::snprintf(s, sizeof s, "%.1f MiB", double(bytes) / double(1 << 20));
  return s;
}

// "DEVICE has N MiB (B bytes) of device memory (VKRT_DEVICE_MEMORY_BUDGET)".
std::string available(const Context& context, uint64_t budget) {
  return context.info().name + " has " + mib(budget) + " (" + std::to_string(budget) + " bytes)" +
         (budget < context.info().device_local_bytes ? " (VKRT_DEVICE_MEMORY_BUDGET)" : "");
}

// What the scene's bytes are for, in the messages.
std::string geometry_words(const Scene& scene, bool two_levels) {
  if (two_levels && scene.instances)
    return std::to_string(scene.instances->meshes.size()) + " meshes' triangles and BVHs under " +
           std::to_string(scene.instances->instances.size()) + " instances";
  return std::to_string(scene.triangle_count()) + " triangles and their BVH";
}

}  // namespace

uint64_t render_target_bytes(uint32_t width, uint32_t height, bool aovs) {
  const uint64_t pixels = uint64_t(width) * height;
  return pixels * (16 + 4) + (aovs ? pixels * (16 + 16 + 16) : 3 * 16);
}

uint64_t scene_device_bytes(const Scene& scene, bool two_levels) {
  auto tree = [](uint64_t n) { return n * sizeof(gpu::GpuTriangle) + (n == 0 ? 1 : 2 * n - 1) * sizeof(gpu::BvhNode); };
  if (!two_levels || !scene.instances) return tree(scene.triangle_count());
  uint64_t bytes = 0;
  for (const auto& mesh : scene.instances->meshes) bytes += tree(mesh.size() / 3);
  const uint64_t instances = scene.instances->instances.size();
  return bytes + instances * (sizeof(gpu::GpuInstance) + sizeof(gpu::GpuInstanceShading) + sizeof(gpu::GpuTriangle) +
                              sizeof(gpu::BvhNode));
}

void check_render_fits(const Context& context, const std::string& what, uint32_t width, uint32_t height, bool aovs,
                       const Scene& scene, bool two_levels) {
  const uint32_t side = context.info().max_image_dimension_2d;
  if (width > side || height > side)
    throw Error(what + ": a " + std::to_string(width) + "x" + std::to_string(height) + " render is beyond " +
                context.info().name + "'s maxImageDimension2D of " + std::to_string(side) + " pixels a side");
  const uint64_t target = render_target_bytes(width, height, aovs), geometry = scene_device_bytes(scene, two_levels);
  const uint64_t budget = device_memory_budget(context);
  if (target + geometry > budget)
    throw Error(what + ": a " + std::to_string(width) + "x" + std::to_string(height) + " render needs " +
                mib(target + geometry) + " (" + std::to_string(target + geometry) + " bytes) of device memory (" +
                mib(target) + " for the image" + (aovs ? " and its AOVs" : "") + ", " + mib(geometry) + " for " +
                geometry_words(scene, two_levels) + "); " + available(context, budget));
}

void check_trace_fits(const Context& context, const std::string& what, uint64_t rays, const Scene& scene,
                      bool two_levels) {
  const uint64_t buffers = rays * (sizeof(gpu::Ray) + sizeof(gpu::Hit)), geometry = scene_device_bytes(scene, two_levels);
  const uint64_t budget = device_memory_budget(context);
  if (buffers + geometry > budget)
    throw Error(what + ": tracing " + std::to_string(rays) + " rays needs " + mib(buffers + geometry) + " (" +
                std::to_string(buffers + geometry) + " bytes) of device memory (" + mib(buffers) +
                " for the rays and hits, " + mib(geometry) + " for " + geometry_words(scene, two_levels) + "); " +
                available(context, budget));
}

}  // namespace vkrt
