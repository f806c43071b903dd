#include "gpu/render_structure.hpp"

#include <cstdio>

#include "check.hpp"

namespace vkrt {

double RenderStructure::build_ms() const {
  if (two) return two->bottom_host_ms + two->gather_ms + two->top_host_ms;
  return one.stats.build_ms;
}

uint64_t RenderStructure::bytes() const {
  if (two) return bottom_level_bytes(*two) + top_level_bytes(*two);
  return one.stats.bytes;
}

bool renders_two_levels(const Scene& scene, Accel kind) {
  if (!scene.instances) return false;
  if (is_bvh(kind)) return true;
  if (scene.positions.empty())
    throw Error(scene.source + ": too large to flatten; render it in two levels (--structure bvh)");
  return false;
}

RenderStructure build_render_structure(Context& context, const Scene& scene, Accel kind, BuilderKind builder,
                                       const StructureOptions& options) {
  RenderStructure out;
  if (renders_two_levels(scene, kind)) out.two = build_two_level(context, *scene.instances, builder, kind, true);
  else out.one = build_structure(context, scene, kind, builder, options);
  return out;
}

std::string describe_two_levels(const TwoLevelBuild& built, BuilderKind builder, Accel layout) {
  char text[512];
  std::snprintf(text, sizeof text,
                "built %s %s bottom levels under a bvh2 of %u instances: %u + %u nodes, %.1f MiB, in %.1f ms",
                builder_name(builder).c_str(), accel_name(layout).c_str(),
                built.accel.top ? built.accel.top->instance_count : 0u, built.accel.node_count,
                built.accel.top ? built.accel.top->node_count : 0u,
                double(bottom_level_bytes(built) + top_level_bytes(built)) / (1 << 20),
                built.bottom_host_ms + built.gather_ms + built.top_host_ms);
  return text;
}

}  // namespace vkrt
