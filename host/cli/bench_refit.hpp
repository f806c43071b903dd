// `vkrt bench --refit` (docs/benchmarks.md, docs/formats.md): refit against
// rebuild on a deforming terrain, per GPU builder. A tree built on frame 0
// is refitted to each later frame (refit only, never rebuilt: its SAH
// growth), every frame is also built afresh (rebuild time, and the SAH a
// rebuild would give), and a third tree follows the rebuild rule live:
// refit each frame, rebuild when the refitted tree's SAH cost exceeds
// rebuild_at times the SAH cost it had when last built.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/build_bvh.hpp"
#include "vk/context.hpp"

namespace vkrt::cli {

// `spec`: a procedural:terrain scene (it moves; other scenes do not).
// `frames`: frames after frame 0, spanning the terrain's time 0 to 1.
std::vector<nlohmann::json> bench_refit(Context& context, const std::string& spec,
                                        const std::vector<BuilderKind>& builders, uint32_t frames, double rebuild_at);

}  // namespace vkrt::cli
