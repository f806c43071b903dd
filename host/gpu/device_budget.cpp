#include "gpu/device_budget.hpp"

#include <cstdio>

#include "bvh_node.h"
#include "check.hpp"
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

}  // namespace

uint64_t render_target_bytes(uint32_t width, uint32_t height, bool aovs) {
  const uint64_t pixels = uint64_t(width) * height;
  return pixels * (16 + 4) + (aovs ? pixels * (16 + 16 + 16) : 3 * 16);
}

uint64_t scene_device_bytes(const Scene& scene) {
  const uint64_t n = scene.triangle_count();
  return n * sizeof(gpu::GpuTriangle) + (n == 0 ? 1 : 2 * n - 1) * sizeof(gpu::BvhNode);
}

void check_render_fits(const Context& context, const std::string& what, uint32_t width, uint32_t height, bool aovs,
                       const Scene& scene) {
  const uint32_t side = context.info().max_image_dimension_2d;
  if (width > side || height > side)
    throw Error(what + ": a " + std::to_string(width) + "x" + std::to_string(height) + " render is beyond " +
                context.info().name + "'s maxImageDimension2D of " + std::to_string(side) + " pixels a side");
  const uint64_t target = render_target_bytes(width, height, aovs), geometry = scene_device_bytes(scene);
  const uint64_t budget = device_memory_budget(context);
  if (target + geometry > budget)
    throw Error(what + ": a " + std::to_string(width) + "x" + std::to_string(height) + " render needs " +
                mib(target + geometry) + " (" + std::to_string(target + geometry) + " bytes) of device memory (" +
                mib(target) + " for the image" + (aovs ? " and its AOVs" : "") + ", " + mib(geometry) + " for " +
                std::to_string(scene.triangle_count()) + " triangles and their BVH); " + available(context, budget));
}

void check_trace_fits(const Context& context, const std::string& what, uint64_t rays, const Scene& scene) {
  const uint64_t buffers = rays * (sizeof(gpu::Ray) + sizeof(gpu::Hit)), geometry = scene_device_bytes(scene);
  const uint64_t budget = device_memory_budget(context);
  if (buffers + geometry > budget)
    throw Error(what + ": tracing " + std::to_string(rays) + " rays needs " + mib(buffers + geometry) + " (" +
                std::to_string(buffers + geometry) + " bytes) of device memory (" + mib(buffers) +
                " for the rays and hits, " + mib(geometry) + " for " + std::to_string(scene.triangle_count()) +
                " triangles and their BVH); " + available(context, budget));
}

}  // namespace vkrt
