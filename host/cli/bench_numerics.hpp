// `vkrt bench --numerics` (docs/robustness.md, docs/formats.md): the
// traversal's exact tests against the fast ones, speed against error. For
// each numerical hard case (ref/numerics_cases.hpp) and each SCENE given
// (its primary and diffuse bench rays), each builder of the list (30- and
// 63-bit Morton codes by default) is built once, and its tree is traced
// with every combination of --tri-test watertight|moller and --box-test
// robust|fast: Mrays/s (median of the repetitions), the leak rate (per
// million rays: misses of rays that pass through the interior of a closed
// surface, NumericsCase::must_hit, or hit a triangle well inside, the
// bench's false miss), edge misses (the other misses of a reference hit:
// silhouette grazes), and the per-ray agreement of every bench record.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gpu/build_bvh.hpp"
#include "scene/gltf_loader.hpp"
#include "vk/context.hpp"

namespace vkrt::cli {

struct NumericsOptions {
  std::vector<std::string> cases;   // names of numerics_cases() to run (empty: all)
  std::vector<std::string> scenes;  // SCENE operands, after the hard cases
  std::vector<BuilderKind> builders;
  uint32_t reps = 5;
  uint32_t width = 512, height = 512;  // the scenes' bench camera
  GltfLoadOptions load;
};

std::vector<nlohmann::json> bench_numerics(Context& context, const NumericsOptions& options);

}  // namespace vkrt::cli
