// `vkrt bench SCENE --animation A` (docs/benchmarks.md, docs/formats.md):
// a glTF file's animation played frame by frame through the per-frame
// update (gpu/deforming_accel.hpp): per frame the host's evaluation of the
// animation, the GPU pose (skin and morph) and refit, the rebuild rule's
// choice and the SAH drift, against a full LBVH rebuild of the same posed
// triangles; the primary rays' Mrays/s through the updated tree and the
// rebuilt one, and whether they hit alike; and the pose's error against
// the CPU's double-precision pose.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/build_bvh.hpp"
#include "scene/instances.hpp"
#include "vk/context.hpp"

namespace vkrt::cli {

struct AnimationBench {
  std::string path;
  std::string animation;        // as --animation takes it
  BuilderKind builder = DEFAULT_BUILDER;
  uint32_t first_frame = 0, last_frame = 60;
  double fps = 24;
  double rebuild_ratio = 1.2;
  uint32_t width = 256, height = 256;  // the primary rays
  bool check_pose = true;              // the pose against the double one, every frame (one level)
  bool rule_given = false;             // --rebuild-at given (one level's rule)
  // --instances: auto plays a file that moves instances only in two levels
  // (by the top level); flatten plays every file as one level.
  InstancesMode instances = InstancesMode::Auto;
};

nlohmann::json bench_animation(Context& context, const AnimationBench& b);

}  // namespace vkrt::cli
