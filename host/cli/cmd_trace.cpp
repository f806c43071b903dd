// vkrt trace: binary rays in, binary hits out (docs/formats.md);
// vkrt export-triangles: the scene's triangles in primitive id order.
#include <cstdio>
#include <fstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/device_budget.hpp"
#include "gpu/build_structure.hpp"
#include "gpu/trace_pass.hpp"
#include "gpu/two_level_accel.hpp"
#include "io/binary_files.hpp"
#include "io/output_path.hpp"

namespace vkrt::cli {

Command trace_command() {
  return {"trace", "SCENE --rays FILE --hits FILE [options]",
          "Trace a file of rays through a scene's BVH (or another structure); write the hits.",
          "Rays are 32-byte records, hits 16-byte records, one per ray (docs/formats.md).",
          std::vector<Option>{{"--rays", "FILE", "the rays to trace (required)", ""},
                              {"--hits", "FILE", "where the hits go (required)", ""},
                              {"--builder", "B", "BVH builder: " + spaced_list(all_builder_names()), builder_name(DEFAULT_BUILDER)},
                              {"--layout", "L", "node layout: " + spaced_list(bvh_layout_names()) +
                               " (binary, or 4-/8-wide with quantised boxes, encoded from the builder's BVH; "
                               "--structure bvh only)",
                               accel_name(DEFAULT_ACCEL)},
                              {"--access", "A", "how the kernel reads nodes and triangles: bindings (descriptors), "
                               "addresses (buffer device addresses) or auto (addresses where the device has them)", "auto"},
                              {"--kernel", "K", "the traversal: ray (one path per ray) or packet (the lanes of a "
                               "subgroup walk one path; coherent rays; bvh2 only)", "ray"},
                              {"--any-hit", "", "stop at the first hit within each ray's range (shadow rays)", ""}} +
              intersect_option_group() + structure_option_group() + quiet_option() + load_option_group() +
                  device_option_group(),
          ""};
}

Command export_triangles_command() {
  return {"export-triangles", "SCENE FILE [options]",
          "Write a scene's triangles to a binary file.",
          "36-byte records in primitive id order (docs/formats.md).",
          quiet_option() + load_option_group(), ""};
}

int run_trace(int argc, char** argv) {
  Args args(argc, argv, 2, trace_command());
  if (args.help()) return print_help(trace_command(), args.help_all());
  apply_quiet(args);
  if (args.positional().size() != 1) throw Error("trace needs exactly one SCENE");
  auto rays_path = args.value("--rays");
  auto hits_path = args.value("--hits");
  if (!rays_path || !hits_path) throw Error("trace needs --rays FILE and --hits FILE");
  prepare_output_file(*hits_path);
  BuilderKind builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));
  const IntersectTests tests = intersect_tests(args);
  const Accel accel = accel_of(args);
  const StructureOptions structure_opts = structure_options(args);
  if (!is_bvh(accel) && args.value("--kernel")) throw Error("--kernel applies to --structure bvh only");
  if (!is_bvh(accel) && (args.value("--tri-test") || args.value("--box-test")))
    throw Error("--tri-test and --box-test apply to --structure bvh only (the other structures trace with the exact tests)");

  std::vector<Ray> rays = read_rays(*rays_path);
  Scene scene = load_scene_logged(args.positional()[0], args, true);
  const bool two_level = scene.instances && is_bvh(accel);
  if (scene.instances && !two_level) {
    if (scene.positions.empty())
      throw Error(scene.source + ": too large to flatten; trace it in two levels (--structure bvh)");
    say("note: --structure %s traces the flattened scene (two levels are for the BVH structures)",
        accel_name(accel).c_str());
  }
  if (two_level && args.value("--kernel") && parse_kernel(*args.value("--kernel")) == TraceKernel::Packet)
    throw Error("--kernel packet traces one level: give --instances flatten too");
  Context context(context_options(args));
  check_trace_fits(context, scene.source, rays.size(), scene, two_level);  // before GPU work
  if (!tests.exact())
    say("traversal tests: %s triangles, %s boxes (not the exact ones: rays may leak)",
        triangle_test_name(tests.triangle).c_str(), box_test_name(tests.box).c_str());
  const TraceAccess access = parse_access(args.value_or("--access", "auto"), context);
  const TraceKernel kernel = parse_kernel(args.value_or("--kernel", "ray"));
  TracePass pass(context, tests);
  TraceResult result;
  double build_ms = 0;
  std::string built_as;
  if (two_level) {
    const TwoLevelBuild built = build_two_level(context, *scene.instances, builder, accel);
    result = pass.trace(built.accel, rays, args.flag("--any-hit"), access, kernel);
    build_ms = built.bottom_host_ms + built.gather_ms + built.top_host_ms;
    built_as = builder_name(builder) + ", " + accel_name(accel) + " under a bvh2 of " +
               std::to_string(built.accel.top->instance_count) + " instances";
  } else {
    const BuiltStructure built = build_structure(context, scene, accel, builder, structure_opts);
    result = pass.trace(built.device(), rays, args.flag("--any-hit"), access, kernel);
    build_ms = built.bvh ? built.bvh->host_ms + built.bvh->gpu_ms + built.bvh->encode_ms : built.stats.build_ms;
    built_as = built.bvh ? builder_name(builder) + ", " + accel_name(accel) : accel_name(accel);
  }
  if (result.stats.stack_overflows)
    throw Error(std::to_string(result.stats.stack_overflows) + " rays overflowed the traversal stack");
  write_hits(*hits_path, result.hits);
  size_t hit_count = 0;
  for (const auto& h : result.hits) hit_count += h.prim != gpu::HIT_NONE;
  std::printf("%s: %zu rays, %zu hits, build %.1f ms (%s), trace %.2f ms GPU (%s, %.2f Mrays/s), %.1f nodes/ray\n",
              hits_path->c_str(), rays.size(), hit_count, build_ms, built_as.c_str(), result.gpu_ms,
              access_name(access).c_str(),
              result.gpu_ms > 0 ? rays.size() / (result.gpu_ms * 1e3) : 0.0,
              result.nodes_per_ray());
  return 0;
}

int run_export_triangles(int argc, char** argv) {
  Args args(argc, argv, 2, export_triangles_command());
  if (args.help()) return print_help(export_triangles_command(), args.help_all());
  apply_quiet(args);
  if (args.positional().size() != 2) throw Error("export-triangles needs SCENE FILE");
  prepare_output_file(args.positional()[1]);
  Scene scene = load_scene_logged(args.positional()[0], args);
  write_triangles(args.positional()[1], scene.positions);
  std::printf("%s: %u triangles\n", args.positional()[1].c_str(), scene.triangle_count());
  return 0;
}

}  // namespace vkrt::cli
