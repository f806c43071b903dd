#include "cli/options.hpp"

#include <cstdio>

#include "accel/accel.hpp"
#include "structures.h"

#include <cstdio>
#include <sstream>

#include "render/render_settings.hpp"

namespace vkrt::cli {

namespace {

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

// Words of `text` in lines of at most `width` characters.
std::vector<std::string> wrap(const std::string& text, size_t width) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string line, word;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::string spaced_list(const std::string& comma_list) {
  std::string out;
  for (char c : comma_list) out += c == ',' ? std::string(", ") : std::string(1, c);
  return out;
}

std::vector<Option> operator+(std::vector<Option> a, const std::vector<Option>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Option> device_option_group() {
  return {{"--device", "NAME|INDEX", "the Vulkan device: an index of `vkrt info` or part of its name",
           "a discrete GPU, then an integrated one, then any usable device"},
          {"--validation", "", "enable the Vulkan validation layers; any message they print fails the command (exit 3)",
           "", true}};
}

std::vector<Option> quiet_option() {
  return {{"--quiet", "", "print only errors: no progress, log or summary lines (the output files are written)", ""}};
}

std::vector<Option> structure_option_group(bool structure) {
  const StructureOptions d;
  std::vector<Option> out;
  if (structure) {
    std::string kinds = "bvh: the BVH of --builder in the layout --layout names";
    for (const AccelInfo& a : accel_registry()) kinds += std::string("; ") + a.name + ": " + a.what;
    out.push_back({"--structure", "S", "acceleration structure (docs/structures.md): " + kinds, "bvh"});
  }
  char lambda[32];
  std::snprintf(lambda, sizeof lambda, "%g", d.grid_lambda);
  out.push_back({"--grid-lambda", "X", "grid: about X cells per triangle, 0.01 to 64", lambda});
  out.push_back({"--grid-build", "WHERE", "grid: built on the gpu (count, scan, scatter passes) or the cpu (the same cells)",
                 d.grid_on_gpu ? "gpu" : "cpu"});
  out.push_back({"--octree-leaf", "N", "octree: cells holding more than N triangles are split, 1 to 1024",
                 std::to_string(d.leaf_size)});
  out.push_back({"--octree-depth", "D", "octree: the deepest level (root = 1), 1 to " +
                 std::to_string(gpu::OCTREE_MAX_DEPTH), std::to_string(d.octree_depth)});
  return out;
}

std::vector<Option> load_option_group() {
  return {{"--allow-external-paths", "",
           "let a scene's references (glTF URIs, OBJ mtllib and map_Kd) name files outside its folder (refused by "
           "default: a scene cannot read other files)",
           ""},
          {"--strict", "", "a texture that cannot be read or decoded is an error, not a warning", ""},
          {"--time", "T", "pose the scene as its animation is at T seconds (node transforms, skins and morph "
           "weights; vkrt view: the time it starts playing at)", "none: as the file's nodes are"},
          {"--animation", "NAME|INDEX|all", "the animation --time poses (vkrt view: the one it plays; all: every "
           "animation at once)", "the first"},
          {"--instances", "MODE", "how instanced meshes are traced: two-level (a BVH per mesh under a BVH of "
           "instances), flatten (one BVH over every instance's triangles), or auto (two levels when some mesh is "
           "drawn more than once, or view and bench --animation play an animation that moves instances only); two "
           "levels with the BVH structures, the others flatten (a scene whose animation deforms meshes plays one "
           "level)",
           "auto"},
          {"--allow-empty", "",
           "accept a scene from which no triangle loads (an image of the background) instead of exit 1", ""}};
}

std::vector<Option> intersect_option_group() {
  return {{"--tri-test", "T",
           "ray/triangle test: watertight (Woop et al.: no ray leaks through a shared edge) or moller "
           "(Moller-Trumbore: faster, leaks; for measuring, docs/robustness.md)",
           "watertight"},
          {"--box-test", "T",
           "ray/box test: robust (Ize: rounding cannot cull a box the ray touches) or fast (the plain slab "
           "test: NaN on slab planes, no margin; for measuring)",
           "robust"}};
}

std::vector<Option> render_option_group() {
  const RenderSettings d;
  return {{"--spp", "N", "samples per pixel, 1 to 1048576", std::to_string(d.spp)},
          {"--sampler", "S", "sample sequence: random, stratified, r2, sobol", sampler_name(d.sampler)},
          {"--filter", "F", "pixel filter: box, tent, gaussian", filter_name(d.filter)},
          {"--seed", "N", "the samplers' seed, 0 to 4294967295", std::to_string(d.seed)},
          {"--integrator", "I", "direct (one bounce of light: every light, shadow rays) or path (path tracing)",
           integrator_name(d.integrator)},
          {"--bounces", "N", "path: bounces after the camera ray, 0 to 1024", std::to_string(d.max_bounces)},
          {"--rr-depth", "N", "path: Russian roulette from this bounce on, 0 to 1024", std::to_string(d.rr_depth)},
          {"--env", "FILE", "environment map (equirectangular .exr, .hdr or .pfm) that lights the scene and is seen",
           "none"},
          {"--sky", "R,G,B", "a constant sky of this linear radiance instead of --env", "none"},
          {"--env-strength", "S", "multiplies the environment or the sky", number(d.lighting.env_strength)},
          {"--no-shadows", "", "trace no shadow rays (every light is unoccluded)", ""},
          {"--ao", "N", "the default light's ambient-occlusion rays per sample, 0 to 1024",
           std::to_string(d.ao_samples)},
          {"--ao-distance", "D", "length of the AO rays, scene units", "0.2 x the scene's bounding-box diagonal"},
          {"--view", "MODE", "what a pixel shows: " + all_view_mode_names(), view_mode_name(d.view_mode)},
          {"--aperture", "R", "depth of field: the thin lens's radius, scene units (0: a pinhole, all sharp)", "0"},
          {"--focus-distance", "D", "depth of field: the distance along the view that is sharp, scene units",
           "the scene centre's"},
          {"--focus-on", "X,Y", "depth of field: focus where the ray through pixel X,Y (from the top left) hits",
           "none"},
          {"--paths", "N",
           "paths in flight, 1024 to 524288: the size of the wavefront's queues in device memory "
           "(docs/rendering.md)",
           std::to_string(d.paths_in_flight), true}};
}

std::vector<Option> advanced(std::vector<Option> options) {
  for (Option& o : options) o.advanced = true;
  return options;
}

std::string help_text(const Command& c, bool all) {
  constexpr size_t NAME_COLUMN = 28, WIDTH = 100;
  std::string out = "usage: vkrt " + c.name + (c.operands.empty() ? "" : " " + c.operands) + "\n";
  for (const std::string& line : wrap(c.summary, WIDTH)) out += line + "\n";
  if (!c.details.empty()) out += c.details + (c.details.back() == '\n' ? "" : "\n");
  auto option_line = [&](const std::string& head_text, const std::string& text) {
    std::string head = head_text;
    std::vector<std::string> lines = wrap(text, WIDTH - NAME_COLUMN);
    if (head.size() + 1 > NAME_COLUMN) {
      out += head + "\n";
      head.clear();
    }
    for (size_t i = 0; i < lines.size(); ++i) {
      std::string left = i == 0 ? head : "";
      out += left + std::string(NAME_COLUMN - left.size(), ' ') + lines[i] + "\n";
    }
  };
  auto list = [&](bool advanced_ones) {
    for (const Option& o : c.options)
      if (o.advanced == advanced_ones)
        option_line("  " + o.name + (o.value.empty() ? "" : " " + o.value),
                    o.help + (o.fallback.empty() ? "" : " (default: " + o.fallback + ")"));
  };
  out += "options:\n";
  list(false);
  size_t advanced_count = 0;
  for (const Option& o : c.options) advanced_count += o.advanced ? 1 : 0;
  option_line("  -h, --help", "this text");
  if (advanced_count > 0 && !all)
    option_line("  --help-all", "this text and the " + std::to_string(advanced_count) +
                                    " advanced options (for measuring and development)");
  if (advanced_count > 0 && all) {
    out += "advanced options (for measuring and development):\n";
    list(true);
  }
  if (!c.footer.empty()) out += c.footer + (c.footer.back() == '\n' ? "" : "\n");
  return out;
}

int print_help(const Command& command, bool all) {
  std::fputs(help_text(command, all).c_str(), stdout);
  return 0;
}

}  // namespace vkrt::cli
