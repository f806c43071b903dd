// Pieces every command shares: options common to all, scene loading with
// its log line, and timing.
#pragma once
#include <chrono>
#include <set>
#include <optional>
#include <string>

#include "accel/accel.hpp"
#include "check.hpp"
#include "cli/args.hpp"
#include "gpu/intersect_tests.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"
#include "vk/context.hpp"

namespace vkrt::cli {

// --quiet (quiet_option()): print only errors. apply_quiet sends stdout to
// /dev/null and silences say(); every log line goes through say().
void apply_quiet(const Args& args);
bool quiet();
// A log line on stderr ("vkrt: " + text + newline) unless --quiet.
void say(const char* format, ...) __attribute__((format(printf, 1, 2)));

// The --size of every command (render, view, bench, rays): "W" (square) or
// "WxH", each in [1, max]; throws vkrt::Error naming the option otherwise.
void parse_size(const std::string& size, uint32_t max, uint32_t& width, uint32_t& height);

// --frames A:B (render sequences, bench --animation): frame numbers, A <= B
// <= 10000000, digits and one colon only; with `count_allowed`, also N
// meaning 0:N. Throws vkrt::Error quoting the value otherwise.
struct FrameRange {
  uint32_t first = 0, last = 0;
};
FrameRange parse_frame_range(const std::string& value, bool count_allowed = false);

// --device, --validation (device_option_group()) as ContextOptions.
ContextOptions context_options(const Args& args);

// Loads SCENE: a glTF file, a procedural: spec (scene/procedural.hpp), or
// the built-in default scene for an empty path; logs its triangle count,
// drops, ignored extensions, lights and load time to stderr on one line,
// then each warning ("vkrt: warning: ...") and each feature the file has
// that vkrt does not apply ("vkrt: note: ...") on its own. `args`: for
// --allow-external-paths (URIs outside the scene's folder) and --strict
// (a texture that cannot be read or decoded is an error).
// With `two_levels`, the command traces two-level structures: --instances
// (default auto) keeps the scene's instances (Scene::instances; docs/bvh.md
// "Two levels" gives the rule), and the load line says which it traces.
// Without, the scene is flattened and --instances two-level is refused.
// `time`: the pose's time in place of --time's (vkrt render --frames).
Scene load_scene_logged(const std::string& path, const Args& args, bool two_levels = false,
                        std::optional<double> time = std::nullopt);
// `time_given`: the caller sets the time (render --frames), so --animation
// needs no --time.
GltfLoadOptions load_options(const Args& args, bool time_given = false);
// --tri-test and --box-test (intersect_option_group()).
IntersectTests intersect_tests(const Args& args);

// The structures' parameters from --grid-lambda, --octree-leaf, --octree-depth
// (structure_option_group()).
StructureOptions structure_options(const Args& args);
// The acceleration structure --structure (default bvh) and --layout (its
// alias for the BVH's layout, default bvh2) name together.
Accel accel_of(const Args& args);

class Stopwatch {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace vkrt::cli
