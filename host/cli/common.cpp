#include "cli/common.hpp"

#include <cstdio>
#include <utility>

#include "scene/load_scene.hpp"

namespace vkrt::cli {

std::set<std::string> with_common_valued(std::set<std::string> valued) {
  valued.insert("--device");
  return valued;
}

std::set<std::string> with_load_flags(std::set<std::string> flags) {
  flags.insert("--allow-external-paths");
  flags.insert("--strict");
  return flags;
}

std::set<std::string> with_common_flags(std::set<std::string> flags) {
  flags.insert("--validation");
  return with_load_flags(std::move(flags));
}

ContextOptions context_options(const Args& args) {
  ContextOptions options;
  options.device = args.value_or("--device", "");
  options.validation = args.flag("--validation");
  return options;
}

GltfLoadOptions load_options(const Args& args) {
  GltfLoadOptions o;
  o.allow_external_paths = args.flag("--allow-external-paths");
  o.strict = args.flag("--strict");
  return o;
}

Scene load_scene_logged(const std::string& path, const Args& args) {
  Stopwatch watch;
  Scene scene = load_scene(path, load_options(args));
  std::fprintf(stderr, "vkrt: loaded %s: %u triangles, %u mesh instances, %zu materials in %.1f ms",
               scene.source.c_str(), scene.triangle_count(), scene.mesh_instances, scene.materials.size(),
               watch.ms());
  if (scene.dropped_nonfinite) std::fprintf(stderr, "; dropped %u triangles with NaN/inf/huge coordinates",
                                            scene.dropped_nonfinite);
  if (scene.skipped_points_lines)
    std::fprintf(stderr, "; skipped %u point/line primitives", scene.skipped_points_lines);
  if (!scene.ignored_extensions.empty()) {
    std::string list;
    for (const std::string& e : scene.ignored_extensions) list += (list.empty() ? "" : ", ") + e;
    std::fprintf(stderr, "; ignores the extensions it does not implement: %s", list.c_str());
  }
  if (scene.lights.empty()) std::fprintf(stderr, "; no punctual lights");
  else std::fprintf(stderr, "; %zu punctual light%s", scene.lights.size(), scene.lights.size() == 1 ? "" : "s");
  std::fprintf(stderr, "\n");
  // Then what went wrong and what vkrt did not apply (the loader says each once).
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "vkrt: warning: %s\n", w.c_str());
  for (const std::string& f : scene.ignored_features) std::fprintf(stderr, "vkrt: note: %s\n", f.c_str());
  return scene;
}

}  // namespace vkrt::cli
