// The structure a render traces (vkrt render, the viewer): one level, any
// kind (build_structure), or two levels over the scene's instances
// (build_two_level: a BVH layout under a binary top level), shaded with the
// meshes' attributes (upload_shading's two_levels). Which: the scene's
// instances when its load kept them (the --instances rule, docs/bvh.md
// "Two levels") and the structure is a BVH; the cell structures trace the
// flattened scene.
#pragma once
#include <optional>
#include <string>

#include "gpu/build_structure.hpp"
#include "gpu/two_level_accel.hpp"

namespace vkrt {

struct RenderStructure {
  BuiltStructure one;               // one level (empty with two)
  std::optional<TwoLevelBuild> two;  // two levels
  const GpuAccel& device() const { return two ? two->accel : one.device(); }
  bool two_level() const { return two.has_value(); }
  double build_ms() const;          // wall time of the build (both levels)
  uint64_t bytes() const;           // as StructureStats::bytes (both levels)
};

// Whether a render of `scene` with `kind` traces two levels. Throws when
// the scene has no flattened form and `kind` is not a BVH.
bool renders_two_levels(const Scene& scene, Accel kind);

RenderStructure build_render_structure(Context& context, const Scene& scene, Accel kind, BuilderKind builder,
                                       const StructureOptions& options = {});

// "built sah-binned bvh4 bottom levels under a bvh2 of 12 instances: 1234
// + 11 nodes, 1.2 MiB, in 45.6 ms".
std::string describe_two_levels(const TwoLevelBuild& built, BuilderKind builder, Accel layout);

}  // namespace vkrt
