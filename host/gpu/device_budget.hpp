// What a render or a trace needs on the device, checked before any GPU work
// against the device's limits and device_memory_budget (vk/context.hpp:
// the device-local heaps, or VKRT_DEVICE_MEMORY_BUDGET). The GPU BVH build
// checks its own buffers (build_bvh.cpp).
#pragma once
#include <cstdint>
#include <string>

#include "scene/scene.hpp"
#include "vk/context.hpp"

namespace vkrt {

// The device bytes of a RenderTarget of width x height (render_target.hpp):
// rgba32f sums and the rgba8 display, 20 bytes a pixel; with AOVs 48 more.
uint64_t render_target_bytes(uint32_t width, uint32_t height, bool aovs);

// The device bytes a scene keeps for a render or a trace, estimated from
// below: its triangles (48 bytes each) and a binary BVH of 2n - 1 nodes;
// `two_levels`: those of its distinct meshes (Scene::instances), and per
// instance its record, shading record, box and top-level node.
uint64_t scene_device_bytes(const Scene& scene, bool two_levels = false);

// Refuses a render of width x height (`what` starts the message, e.g. the
// scene's path): a side beyond maxImageDimension2D, or the target plus the
// scene beyond the memory budget; the message names the limit, the bytes
// needed and the bytes available.
void check_render_fits(const Context& context, const std::string& what, uint32_t width, uint32_t height, bool aovs,
                       const Scene& scene, bool two_levels = false);

// Refuses tracing `rays` rays (a ray and a hit each on the device, and the
// scene) beyond the memory budget.
void check_trace_fits(const Context& context, const std::string& what, uint64_t rays, const Scene& scene,
                      bool two_levels = false);

}  // namespace vkrt
