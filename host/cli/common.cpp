#include "cli/common.hpp"

#include "structures.h"

#include <cstdarg>
#include <cstdio>
#include <utility>

#include "scene/load_scene.hpp"

namespace vkrt::cli {

ContextOptions context_options(const Args& args) {
  ContextOptions options;
  options.device = args.value_or("--device", "");
  options.validation = args.flag("--validation");
  return options;
}

GltfLoadOptions load_options(const Args& args, bool time_given) {
  GltfLoadOptions o;
  o.allow_external_paths = args.flag("--allow-external-paths");
  o.strict = args.flag("--strict");
  if (args.value("--time")) o.time = args.float_or("--time", 0.0f, -1e9f, 1e9f);
  o.animation = args.value_or("--animation", "");
  o.instances = parse_instances_mode(args.value_or("--instances", "auto"));
  if (!o.animation.empty() && !o.time && !time_given)
    throw Error("--animation chooses what --time (or render's --frames) poses: give --time too");
  return o;
}

namespace {
bool g_quiet = false;
}  // namespace

void apply_quiet(const Args& args) {
  g_quiet = args.flag("--quiet");
  if (g_quiet) {
    std::fflush(stdout);
    if (!std::freopen("/dev/null", "w", stdout)) throw Error("--quiet: cannot open /dev/null");
  }
}

bool quiet() { return g_quiet; }

FrameRange parse_frame_range(const std::string& value, bool count_allowed) {
  unsigned long long a = 0, b = 0;
  char colon = 0, rest = 0;
  const int n = std::sscanf(value.c_str(), "%llu%c%llu%c", &a, &colon, &b, &rest);
  const bool digits = !value.empty() && value.find_first_not_of("0123456789:") == std::string::npos;
  if (count_allowed && n == 1 && digits) std::swap(a, b);  // N: 0 to N
  else if (n != 3 || colon != ':' || !digits)
    throw Error(std::string("--frames must be ") + (count_allowed ? "N or " : "") +
                "A:B (frame numbers, A <= B), got '" + value + "'");
  if (a > b || b > 10000000) throw Error("--frames A:B needs A <= B <= 10000000, got '" + value + "'");
  return {uint32_t(a), uint32_t(b)};
}

void parse_size(const std::string& size, uint32_t max, uint32_t& width, uint32_t& height) {
  unsigned long long w = 0, h = 0;
  char x = 0, rest = 0;
  int n = std::sscanf(size.c_str(), "%llu%c%llu%c", &w, &x, &h, &rest);
  if (n == 1) h = w;
  const bool digits = !size.empty() && size.find_first_not_of("0123456789x") == std::string::npos;
  if (!digits || (n != 1 && (n != 3 || x != 'x')))
    throw Error("option --size must be W or WxH (pixels), got '" + size + "'");
  if (w < 1 || h < 1 || w > max || h > max)
    throw Error("option --size: W and H must be in [1, " + std::to_string(max) + "], got '" + size + "'");
  width = uint32_t(w);
  height = uint32_t(h);
}

void say(const char* format, ...) {
  if (g_quiet) return;
  char text[4096];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  std::fprintf(stderr, "vkrt: %s\n", text);
}

Scene load_scene_logged(const std::string& path, const Args& args, bool two_levels, std::optional<double> time) {
  Stopwatch watch;
  GltfLoadOptions options = load_options(args, time.has_value());
  if (time) options.time = time;
  if (!two_levels) {
    if (options.instances == InstancesMode::TwoLevel)
      throw Error("--instances two-level: this command reads the flattened scene (vkrt render, view, trace, bench "
                  "and build-stats take two levels)");
    options.instances = InstancesMode::Flatten;
  }
  Scene scene = load_scene(path, options);
  const uint64_t triangles = scene.instances ? scene.instances->triangle_count() : scene.triangle_count();
  char head[1024];
  std::snprintf(head, sizeof head, "loaded %s: %llu triangles, %u mesh instances, %zu materials in %.1f ms",
                scene.source.c_str(), (unsigned long long)triangles, scene.mesh_instances, scene.materials.size(),
                watch.ms());
  std::string line = head;
  if (scene.instances) {
    char levels[256];
    std::snprintf(levels, sizeof levels, "; two levels: %zu distinct meshes, %zu instances%s", scene.instances->meshes.size(),
                  scene.instances->instances.size(),
                  scene.positions.empty() ? " (not flattened: BVH structures only)" : "");
    line += levels;
  }
  if (scene.dropped_nonfinite)
    line += "; dropped " + std::to_string(scene.dropped_nonfinite) + " triangles with NaN/inf/huge coordinates";
  if (scene.skipped_points_lines)
    line += "; skipped " + std::to_string(scene.skipped_points_lines) + " point/line primitives";
  if (!scene.ignored_extensions.empty()) {
    std::string list;
    for (const std::string& e : scene.ignored_extensions) list += (list.empty() ? "" : ", ") + e;
    line += "; ignores the extensions it does not implement: " + list;
  }
  if (scene.lights.empty()) line += "; no punctual lights";
  else line += "; " + std::to_string(scene.lights.size()) + " punctual light" + (scene.lights.size() == 1 ? "" : "s");
  say("%s", line.c_str());
  // Then what went wrong and what vkrt did not apply (the loader says each once).
  for (const std::string& w : scene.warnings) say("warning: %s", w.c_str());
  for (const std::string& f : scene.ignored_features) say("note: %s", f.c_str());
  if (std::string why = nothing_to_render(scene); !why.empty()) {
    if (!args.flag("--allow-empty")) throw Error(why + " (--allow-empty renders it anyway)");
    say("warning: %s", why.c_str());
  }
  return scene;
}

IntersectTests intersect_tests(const Args& args) {
  IntersectTests tests;
  tests.triangle = parse_triangle_test(args.value_or("--tri-test", triangle_test_name(tests.triangle)));
  tests.box = parse_box_test(args.value_or("--box-test", box_test_name(tests.box)));
  return tests;
}

StructureOptions structure_options(const Args& args) {
  StructureOptions o;
  o.grid_lambda = args.float_or("--grid-lambda", o.grid_lambda, 0.01f, 64.0f);
  const std::string where = args.value_or("--grid-build", o.grid_on_gpu ? "gpu" : "cpu");
  if (where != "gpu" && where != "cpu") throw Error("--grid-build: '" + where + "' is neither gpu nor cpu");
  o.grid_on_gpu = where == "gpu";
  o.leaf_size = args.uint_or("--octree-leaf", o.leaf_size, 1, 1024);
  o.octree_depth = args.uint_or("--octree-depth", o.octree_depth, 1, gpu::OCTREE_MAX_DEPTH);
  return o;
}

Accel accel_of(const Args& args) { return parse_structure(args.value_or("--structure", "bvh"), args.value("--layout")); }

}  // namespace vkrt::cli
