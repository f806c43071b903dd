#include "cli/common.hpp"

#include <cstdio>

#include "scene/load_scene.hpp"

namespace vkrt::cli {

std::set<std::string> with_common_valued(std::set<std::string> valued) {
  valued.insert("--device");
  return valued;
}

std::set<std::string> with_common_flags(std::set<std::string> flags) {
  flags.insert("--validation");
  return flags;
}

ContextOptions context_options(const Args& args) {
  ContextOptions options;
  options.device = args.value_or("--device", "");
  options.validation = args.flag("--validation");
  return options;
}

Scene load_scene_logged(const std::string& path) {
  Stopwatch watch;
  Scene scene = load_scene(path);
  std::fprintf(stderr, "vkrt: loaded %s: %u triangles, %u mesh instances, %zu materials in %.1f ms",
               scene.source.c_str(), scene.triangle_count(), scene.mesh_instances, scene.materials.size(),
               watch.ms());
  if (scene.dropped_nonfinite) std::fprintf(stderr, "; dropped %u triangles with NaN/inf/huge coordinates",
                                            scene.dropped_nonfinite);
  if (scene.skipped_points_lines)
    std::fprintf(stderr, "; skipped %u point/line primitives", scene.skipped_points_lines);
  std::fprintf(stderr, "\n");
  return scene;
}

}  // namespace vkrt::cli
