// vkrt rays: the ray sets of `vkrt bench` (and random rays) for a scene as
// ray files for `vkrt trace` (docs/formats.md), so that nobody writes the
// 32-byte records by hand.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "io/binary_files.hpp"
#include "io/output_path.hpp"
#include "render/bench_rays.hpp"
#include "util/split_list.hpp"
#include "util/nearest_name.hpp"

namespace vkrt::cli {

namespace {
constexpr const char* DEFAULT_SETS = "primary,closeup,shadow,diffuse,ao,random,edges,nonfinite";
constexpr uint32_t DEFAULT_COUNT = 100000;
}  // namespace

Command rays_command() {
  return {"rays", "SCENE -o PREFIX [options]",
          "Write the bench's ray sets of a scene as ray files for vkrt trace.",
          "PREFIX.SET.rays for each set: primary (one ray per pixel of the bench's frontal camera, rows from the\n"
          "top), closeup (the same camera's centre, its field of view narrowed: most rays hit), shadow (any-hit:\n"
          "from each primary hit towards the default light; trace with --any-hit), diffuse (a cosine-weighted\n"
          "bounce from each primary hit), ao (any-hit: a cosine-weighted ray of 0.2 x the scene's diagonal from\n"
          "each primary hit), random (between random points of the grown bounds: a quarter of the primary count,\n"
          "or --count), and two hard cases (../shared/HARD_CASES.md): edges (from the camera's eye exactly through triangle\n"
          "corners and edge midpoints) and nonfinite (NaN or infinite origins and directions: all must miss).\n"
          "The same rays, bit for bit, as `vkrt bench --size` traces (docs/benchmarks.md).",
          std::vector<Option>{{"-o", "PREFIX", "where the files go: PREFIX.primary.rays, ... (folders are made)", ""},
                              {"--sets", "LIST", "comma-separated: primary, closeup, shadow, diffuse, ao, random, edges, "
                               "nonfinite", DEFAULT_SETS},
                              {"--size", "W[xH]", "the camera's resolution, as vkrt bench --size", "1024"},
                              {"--count", "N", "rays in each of the edges and nonfinite sets (and random, then "
                               "not the bench's), 1 to 2^26", std::to_string(DEFAULT_COUNT)},
                              {"--seed", "S", "seed of the diffuse, random and edges rays", "1"}} +
              quiet_option() + load_option_group(),
          ""};
}

int run_rays(int argc, char** argv) {
  Args args(argc, argv, 2, rays_command());
  if (args.help()) return print_help(rays_command(), args.help_all());
  apply_quiet(args);
  if (args.positional().size() != 1) throw Error("rays needs exactly one SCENE");
  auto prefix = args.value("-o");
  if (!prefix) throw Error("rays needs -o PREFIX");
  uint32_t w = 1024, h = 1024;
  if (auto size = args.value("--size")) parse_size(*size, 8192, w, h);
  const uint32_t count = args.uint_or("--count", DEFAULT_COUNT, 1, 1u << 26);
  const uint32_t seed = args.uint_or("--seed", 1, 0, UINT32_MAX);
  std::vector<std::string> sets = split_list(args.value_or("--sets", DEFAULT_SETS));
  const std::vector<std::string> known_sets{"primary", "closeup", "shadow", "diffuse",
                                            "ao",      "random",  "edges",  "nonfinite"};
  for (const std::string& s : sets)
    if (std::find(known_sets.begin(), known_sets.end(), s) == known_sets.end())
      throw Error("--sets: " + unknown_name_message("ray set", s, known_sets));
  for (const std::string& s : sets) prepare_output_file(*prefix + "." + s + ".rays");

  Scene scene = load_scene_logged(args.positional()[0], args);
  bool camera_sets = false;
  const bool bench_random = !args.value("--count");
  for (const std::string& s : sets)
    camera_sets |= s == "primary" || s == "closeup" || s == "shadow" || s == "diffuse" || s == "ao" ||
                   (s == "random" && bench_random);
  BenchRays bench;
  if (camera_sets) {
    Stopwatch watch;
    bench = make_bench_rays(scene, w, h, seed);
    say("made the bench's rays of a %ux%u camera in %.0f ms", w, h, watch.ms());
  }
  for (const std::string& s : sets) {
    const std::string path = *prefix + "." + s + ".rays";
    std::vector<Ray> generated;
    if (s == "random" && !bench_random) generated = random_rays(scene.bounds(), count, seed);
    if (s == "edges") generated = edge_rays(scene, w, h, count, seed);
    if (s == "nonfinite") generated = nonfinite_rays(count);
    const std::vector<Ray>& rays = s == "primary"                    ? bench.primary
                                   : s == "closeup"                  ? bench.closeup
                                   : s == "shadow"                   ? bench.shadow
                                   : s == "diffuse"                  ? bench.diffuse
                                   : s == "ao"                       ? bench.ao
                                   : s == "random" && bench_random   ? bench.random
                                                                     : generated;
    write_rays(path, rays);
    std::printf("%s: %zu rays (vkrt trace %s --rays %s --hits HITS%s)\n", path.c_str(), rays.size(),
                scene.source.c_str(), path.c_str(), s == "shadow" || s == "ao" ? " --any-hit" : "");
  }
  return 0;
}

}  // namespace vkrt::cli
