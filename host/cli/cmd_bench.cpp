// vkrt bench: every builder through the same scenes, the same rays and the
// same traversal kernel, beside the references a user would pick instead
// (Embree 3, the Vulkan driver's acceleration structures), in one run.
//
// Per scene: the rays are made once (bench_rays.hpp) with their
// double-precision reference hits; per builder: build times (median and
// min-max of --reps after a warm-up), memory, nodes, depth, SAH cost and its
// ratio to the sweep SAH; then the trace of each ray set by the GPU
// traversal kernel (Mrays/s from timestamps, nodes and triangles per ray)
// and its agreement with the reference, ray by ray.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "bvh/metrics.hpp"
#include "cli/bench_records.hpp"
#include "cli/bench_numerics.hpp"
#include "cli/bench_animation.hpp"
#include "cli/bench_refit.hpp"
#include "cli/bench_references.hpp"
#include "cli/bench_structures.hpp"
#include "cli/build_measure.hpp"
#include "cli/camera_options.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "vk/vk_check.hpp"
#include "io/output_path.hpp"
#include "gpu/trace_pass.hpp"
#include "gpu/two_level_accel.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "gpu/wide_encode_pass.hpp"
#include "render/camera_setup.hpp"
#include "render/render_settings.hpp"
#include "render/bench_rays.hpp"
#include "util/split_list.hpp"
#include "util/nearest_name.hpp"

namespace vkrt::cli {
namespace {

using nlohmann::json;

constexpr const char* BENCH_RAY_SETS = "primary,closeup,shadow,diffuse,ao,random";

struct Options {
  std::vector<Accel> structures;  // Bvh2: the BVH rows (the builders of --builders in the --layouts)
  StructureOptions structure_options;
  std::vector<BuilderKind> builders;
  bool embree = true, driver = true;
  std::vector<std::string> ray_sets;
  std::vector<Accel> layouts;
  std::vector<std::string> accesses;  // parsed with the context (parse_access)
  std::vector<TraceKernel> kernels;
  bool render_frame = true;
  uint32_t reps = 5, width = 1024, height = 1024;
};

Options parse_options(const Args& args) {
  Options o;
  for (const std::string& name : split_list(args.value_or("--structures", "bvh"))) {
    const Accel a = name == "bvh" ? Accel::Bvh2 : parse_accel(name);
    if (name != "bvh" && is_bvh(a))
      throw Error("--structures: bvh stands for the BVH in every layout of --layouts, not '" + name + "'");
    o.structures.push_back(a);
  }
  if (o.structures.empty()) throw Error("--structures needs at least one of " + all_structure_names(", "));
  o.structure_options = structure_options(args);
  std::string builders;
  o.embree = o.driver = false;
  for (const std::string& name : split_list(args.value_or("--builders", all_builder_names() + ",embree,driver-as"))) {
    if (name == "embree") o.embree = true;
    else if (name == "driver-as") o.driver = true;
    else builders += name + ",";
  }
  if (!builders.empty()) o.builders = parse_builder_list(builders);
  for (const std::string& name : split_list(args.value_or("--rays", BENCH_RAY_SETS))) {
    if (name != "primary" && name != "closeup" && name != "shadow" && name != "diffuse" && name != "ao" &&
        name != "random")
      throw Error("--rays: " + unknown_name_message("ray set", name, split_list(BENCH_RAY_SETS)));
    o.ray_sets.push_back(name);
  }
  for (const std::string& name : split_list(args.value_or("--layouts", bvh_layout_names())))
    o.layouts.push_back(parse_bvh_layout(name));
  if (o.layouts.empty()) throw Error("--layouts needs at least one layout");
  o.accesses = split_list(args.value_or("--access", "auto"));
  if (o.accesses.empty()) throw Error("--access needs at least one of auto, bindings, addresses");
  for (const std::string& k : split_list(args.value_or("--kernels", "ray"))) o.kernels.push_back(parse_kernel(k));
  if (o.kernels.empty()) throw Error("--kernels needs at least one of ray, packet");
  o.reps = args.uint_or("--reps", 5, 1, 1000);
  o.render_frame = !args.flag("--no-render-frame");
  parse_size(args.value_or("--size", "1024"), 8192, o.width, o.height);
  return o;
}

std::vector<RaySet> ray_sets(const BenchRays& rays, const Options& o) {
  std::vector<RaySet> out;
  for (const std::string& name : o.ray_sets) {
    if (name == "primary") out.push_back({"primary", &rays.primary, &rays.primary_ref, false});
    if (name == "shadow") out.push_back({"shadow", &rays.shadow, &rays.shadow_ref, true});
    if (name == "diffuse") out.push_back({"diffuse", &rays.diffuse, &rays.diffuse_ref, false});
    if (name == "closeup") out.push_back({"closeup", &rays.closeup, &rays.closeup_ref, false});
    if (name == "ao") out.push_back({"ao", &rays.ao, &rays.ao_ref, true});
    if (name == "random") out.push_back({"random", &rays.random, &rays.random_ref, false});
  }
  return out;
}

// Rays where our hit differs from Embree's (another primitive, or for shadow
// rays occluded or not), and how many of them the double-precision
// reference decides for us.
void add_second_reference(json& r, const RaySet& set, const std::vector<Hit>& ours, const std::vector<Hit>& embree) {
  uint64_t differ = 0, ours_right = 0;
  for (size_t i = 0; i < ours.size(); ++i) {
    const bool o = ours[i].prim != gpu::HIT_NONE, e = embree[i].prim != gpu::HIT_NONE;
    const bool same = set.any_hit ? o == e : ours[i].prim == embree[i].prim;
    if (same) continue;
    ++differ;
    const uint32_t ref = (*set.ref)[i].prim;
    if (set.any_hit ? o == (ref != gpu::HIT_NONE) : ours[i].prim == ref) ++ours_right;
  }
  r["per_rays"][set.name]["embree_differs"] = differ;
  r["per_rays"][set.name]["embree_differs_ours_right"] = ours_right;
}

void set_metrics(json& r, const BvhMetrics& metrics, double sweep_cost) {
  r["bytes"] = metrics.bytes;
  r["nodes"] = metrics.nodes;
  r["depth"] = metrics.max_depth;
  r["sah_cost"] = metrics.sah_cost;
  r["sah_ratio"] = sweep_cost > 0 ? metrics.sah_cost / sweep_cost : 0.0;
}

// A CPU build whose upload failed (a device limit): its build figures still,
// without a trace.
void add_cpu_build_only(json& r, const Scene& scene, BuilderKind kind, uint32_t reps, double sweep_cost) {
  const BuildInput input = make_build_input(scene.positions);
  std::vector<double> ms;
  BvhMetrics metrics;
  for (uint32_t rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
    Stopwatch watch;
    Bvh bvh = build_cpu_bvh(input, cpu_builder(kind));
    if (rep == 0) metrics = compute_metrics(bvh);
    else ms.push_back(watch.ms());
  }
  set_build(r, summarize(ms));
  r["host_ms"] = r["build_ms"];
  set_metrics(r, metrics, sweep_cost);
}

// --- vkrt builders: build timing, then the traversal kernel of each layout --
// `reps` traces of each set (the build's warm-up compiled what they need):
// the median and the spread; the hits of the last (all are the same).
void trace_sets(json& r, TracePass& tracer, const Scene& scene, const GpuAccel& bvh, TraceAccess access,
                TraceKernel kernel, const std::vector<RaySet>& sets, uint32_t reps,
                const std::vector<std::vector<Hit>>& second) {
  for (size_t k = 0; k < sets.size(); ++k) {
    std::vector<double> trace_ms;
    TraceResult t;
    for (uint32_t rep = 0; rep < reps; ++rep) {
      t = tracer.trace(bvh, *sets[k].rays, sets[k].any_hit, access, kernel);
      trace_ms.push_back(t.gpu_ms);
    }
    if (t.stats.stack_overflows)
      throw Error(std::to_string(t.stats.stack_overflows) + " " + sets[k].name + " rays overflowed the traversal stack");
    add_trace(r, scene, sets[k], t.hits, trace_ms, t.nodes_per_ray(), t.tris_per_ray(),
              bvh.two_level() && scene.instances ? two_level_deviation(*scene.instances) : TwoLevelDeviation{});
    if (k < second.size()) add_second_reference(r, sets[k], t.hits, second[k]);
  }
}

// A real frame of `vkrt render` over the same BVH: the render's defaults
// (direct lighting with shadows, the scene's camera or the framed one) at
// the bench's size, 1 sample per pixel, after a warm-up frame (pipelines);
// every ray the shader traced (camera, shadow, AO) over the frame's GPU time.
struct RenderFrame {
  RenderPass& pass;
  const GpuShading& shading;
  RenderSettings settings;
  const Scene& scene;
};

void add_render_frame(json& r, RenderFrame& frame, const GpuAccel& bvh) {
  const gpu::RenderParams params =
      make_render_params(scene_camera(frame.scene, frame.settings.width, frame.settings.height), frame.settings,
                         frame.scene.bounds(), bvh.node_count, frame.shading.lighting);
  frame.pass.render(bvh, frame.shading, params);  // warm-up
  const RenderOutput out = frame.pass.render(bvh, frame.shading, params);
  if (out.stats.stack_overflows) throw Error("render frame: rays overflowed the traversal stack");
  r["render_frame"] = {{"spp", frame.settings.spp}, {"rays", out.rays()}, {"gpu_ms", out.gpu_ms},
                       {"mrays", out.gpu_ms > 0 ? double(out.rays()) / (out.gpu_ms * 1e3) : 0.0}};
}

// Two levels (gpu/two_level_accel.hpp): per layout, the build of both
// levels with `kind` (`reps` timed after a warm-up; build_ms, bytes and
// gpu_ms the totals, each level beside them under "levels"), then the same
// ray sets per access, their hits against the same reference on the
// flattened triangles. Records "instances_mode": "two-level" (rows "... 2L").
std::vector<json> bench_two_level(Context& context, TracePass& tracer, const Scene& scene, BuilderKind kind,
                                  const std::vector<Accel>& layouts, const std::vector<TraceAccess>& accesses,
                                  const std::vector<RaySet>& sets, uint32_t reps) {
  std::vector<json> out;
  const InstancedGeometry& g = *scene.instances;
  for (Accel layout : layouts) {
    json r = base_record(scene, builder_name(kind), is_gpu_builder(kind) ? "gpu" : "cpu", context);
    r["structure"] = "bvh";
    r["built_on"] = is_gpu_builder(kind) ? "gpu" : "cpu";
    r["layout"] = accel_name(layout);
    r["instances_mode"] = "two-level";
    try {
      std::vector<double> total, bottom, top;
      std::optional<TwoLevelBuild> built;
      for (uint32_t rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
        built = build_two_level(context, g, kind, layout);
        if (rep == 0) continue;
        const bool gpu = is_gpu_builder(kind);
        const double b = gpu ? built->bottom_gpu_ms : built->bottom_host_ms + built->gather_ms;
        bottom.push_back(b);
        top.push_back(built->top_gpu_ms);
        total.push_back(b + built->top_gpu_ms);
      }
      set_build(r, summarize(total));
      r["gpu_timestamps"] = is_gpu_builder(kind);
      r["bytes"] = bottom_level_bytes(*built) + top_level_bytes(*built);
      r["device_bytes"] = built->bytes();
      r["nodes"] = built->accel.node_count + built->accel.top->node_count;
      r["sah_ratio"] = nullptr;
      r["levels"] = {{"bottom", {{"build_ms", summarize(bottom).median}, {"bytes", bottom_level_bytes(*built)},
                                 {"nodes", built->accel.node_count}, {"triangles", built->accel.triangle_count},
                                 {"meshes", g.meshes.size()}}},
                     {"top", {{"build_ms", summarize(top).median}, {"gpu_ms", summarize(top).median},
                              {"bytes", top_level_bytes(*built)}, {"nodes", built->accel.top->node_count},
                              {"instances", built->accel.top->instance_count}}}};
      for (TraceAccess access : accesses) {
        json ar = r;
        ar["access"] = access_name(access);
        ar["kernel"] = kernel_name(TraceKernel::PerRay);
        try {
          trace_sets(ar, tracer, scene, built->accel, access, TraceKernel::PerRay, sets, reps, {});
        } catch (const DeviceFault&) {
          throw;
        } catch (const Error& e) {
          ar["trace_skipped"] = e.what();
        }
        out.push_back(ar);
      }
    } catch (const DeviceFault&) {
      throw;
    } catch (const Error& e) {
      r["skipped"] = e.what();
      out.push_back(r);
    }
  }
  return out;
}

// One record per layout, access and kernel: the builder's build figures (and
// its binary tree's SAH cost) in each; bytes, nodes and depth of the layout;
// for a wide layout the encoder (a GPU builder's: the GPU encoder, its
// timestamps in encode_gpu_ms; a CPU builder's: the host) and encode_ms,
// the wall time to encode it from the binary BVH.
std::vector<json> bench_builder(Context& context, TracePass& tracer, WideEncodePass& wide_pass,
                                std::optional<RenderFrame>& frame, const Scene& scene, BuilderKind kind,
                                const std::vector<Accel>& layouts, const std::vector<TraceAccess>& accesses,
                                const std::vector<TraceKernel>& kernels,
                                const std::vector<RaySet>& sets, uint32_t reps, double sweep_cost,
                                const std::vector<std::vector<Hit>>& second) {
  std::vector<json> out;
  json r = base_record(scene, builder_name(kind), is_gpu_builder(kind) ? "gpu" : "cpu", context);
  r["structure"] = "bvh";
  r["built_on"] = is_gpu_builder(kind) ? "gpu" : "cpu";
  r["layout"] = accel_name(Accel::Bvh2);
  try {
    BuildMeasurement m = measure_build(context, scene, kind, reps, true);
    const bool gpu = is_gpu_builder(kind);
    set_build(r, gpu ? m.gpu_ms : m.host_ms);
    r["gpu_timestamps"] = gpu;
    r["host_ms"] = m.host_ms.median;
    r["host_ms_min"] = m.host_ms.min;
    r["host_ms_max"] = m.host_ms.max;
    r["passes"] = m.passes;
    set_metrics(r, m.metrics, sweep_cost);
    r["refs"] = scene.triangle_count();
    r["refs_per_triangle"] = scene.triangle_count() ? 1.0 : 0.0;
    r["bytes_per_triangle"] = scene.triangle_count() ? double(m.metrics.bytes) / scene.triangle_count() : 0.0;
    for (Accel layout : layouts) {
      json lr = r;
      lr["layout"] = accel_name(layout);
      std::optional<GpuAccel> wide_gpu;
      try {
        if (layout != Accel::Bvh2 && !m.last->host) {
          // A GPU builder's BVH: the GPU encoder, timed after a warm-up (its
          // pipeline is made on first use).
          std::optional<WideEncodeResult> encoded;
          try {
            wide_pass.encode(m.last->gpu, bvh_width(layout));
            encoded = wide_pass.encode(m.last->gpu, bvh_width(layout));
          } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
            throw;
          } catch (const Error& e) {
            lr["gpu_encoder_refused"] = e.what();
          }
          if (encoded) {
            lr["encoder"] = "gpu";
            lr["encode_ms"] = encoded->host_ms;
            lr["encode_gpu_ms"] = encoded->gpu_ms;
            lr["bytes"] = layout_bytes(encoded->gpu);
            lr["nodes"] = encoded->gpu.node_count;
            lr["depth"] = encoded->depth;
            wide_gpu = std::move(encoded->gpu);
          }
        }
        if (layout != Accel::Bvh2 && !wide_gpu) {
          Stopwatch watch;
          const WideBvh wide = wide_bvh_of(context, scene, *m.last, layout);
          lr["encoder"] = "host";
          lr["encode_ms"] = watch.ms();
          lr["bytes"] = wide.bytes();
          lr["nodes"] = wide.node_count;
          lr["depth"] = wide.max_depth;
          wide_gpu = upload_wide_bvh(context, scene.positions, wide);
        }
      } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
        throw;
      } catch (const Error& e) {
        lr["trace_skipped"] = e.what();
        out.push_back(lr);
        continue;
      }
      for (TraceAccess access : accesses)
        for (TraceKernel kernel : kernels) {
          if (kernel == TraceKernel::Packet && layout != Accel::Bvh2) continue;  // binary layout only
          json ar = lr;
          ar["access"] = access_name(access);
          ar["kernel"] = kernel_name(kernel);
          try {
            const GpuAccel& traced = wide_gpu ? *wide_gpu : m.last->gpu;
            trace_sets(ar, tracer, scene, traced, access, kernel, sets, reps, second);
            // The render pass reads as `auto` would: its frame goes with that record.
            if (frame && kernel == TraceKernel::PerRay && access == default_access(context))
              add_render_frame(ar, *frame, traced);
          } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
            throw;
          } catch (const Error& e) {
            ar["trace_skipped"] = e.what();
          }
          out.push_back(ar);
        }
    }
  } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
    throw;
  } catch (const Error& e) {  // e.g. a GPU buffer limit: record it and go on
    if (is_gpu_builder(kind)) {
      r["skipped"] = e.what();
    } else {
      r["trace_skipped"] = e.what();
      add_cpu_build_only(r, scene, kind, reps, sweep_cost);
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

Command bench_command() {
  return {"bench", "SCENE... [options]",
          "Benchmark every builder and the references on the same rays.",
          "Per SCENE: build times, BVH quality, trace speed and agreement with the double-precision reference,\n"
          "for vkrt's builders, Embree and the driver's acceleration structures (docs/benchmarks.md).",
          std::vector<Option>{
              {"--structures", "LIST", std::string("comma-separated acceleration structures: bvh, none, grid, octree, ") +
               "kdtree, kdtree-ropes (bvh: the builders of --builders with the references; the others: a record each on the same rays, "
               "docs/structures.md; none traces a prefix of each ray set beyond " +
               std::to_string(uint64_t(BRUTE_FORCE_TEST_LIMIT / 1e8)) + "e8 ray-triangle tests)", "bvh"},
              {"--builders", "LIST", "comma-separated: the builders " + spaced_list(all_builder_names()) +
               " and the references embree (Embree, when built with it) and driver-as (the driver's ray query)",
               "all of them"},
              {"--rays", "LIST", "ray sets: primary (frontal camera), closeup (its centre: most rays hit), shadow, "
               "diffuse, ao (bounded any-hit), random (docs/benchmarks.md)", BENCH_RAY_SETS},
              {"--layouts", "LIST", "node layouts each vkrt builder's BVH is traced in: " +
               spaced_list(bvh_layout_names()) + " (a record per layout)", bvh_layout_names()},
              {"--access", "LIST", "how the trace kernel reads nodes and triangles: auto, bindings, addresses "
               "(a record per entry; auto = addresses where the device has them)", "auto"},
              {"--no-render-frame", "", "leave out the frame of vkrt render (1 spp at --size, direct lighting) "
               "traced over each builder's BVH in each layout", ""},
              {"--kernels", "LIST", "traversal kernels: ray (one path per ray), packet (subgroup packets, bvh2 "
               "only); a record per entry", "ray"},
              {"--reps", "R", "timed repetitions of each build and trace (medians), 1 to 1000", "5"},
              {"--size", "W[xH]", "camera resolution of the ray sets, 1 to 8192 each", "1024"},
              {"--json", "FILE", "also write every record as JSON (docs/formats.md)", "none"},
              {"--slow-references", "", "also trace with the driver's ray query on a CPU device (lavapipe) where "
               "that takes more than about 20 s (skipped by default, with the reason in the record)", ""},
              {"--refit", "", "instead: refit against rebuild for the GPU builders of --builders on a deforming "
               "SCENE (procedural:terrain:N, whose waves move): per frame the refit and rebuild times and SAH "
               "costs, and the rebuild rule run live", ""},
              {"--frames", "N|A:B", "--refit: frames after frame 0, spanning the terrain's motion, 1 to 1000; "
               "--animation: frames A to B (N: 0 to N), each after A updated from the one before", "60"},
              {"--fps", "F", "--animation: frames per second (frame f is posed at f / F seconds), 0.001 to 10000",
               "24"},
              {"--rebuild-at", "X", "--refit and --animation: the rule rebuilds when the refitted tree's SAH cost "
               "exceeds X times its cost when built, 1 to 100", "1.2"},
              {"--no-pose-check", "", "--animation: leave out the pose's comparison with the CPU's double-precision "
               "pose (a read-back and a CPU pose per frame)", ""},
              {"--numerics", "", "instead: speed against error of the traversal tests, every --tri-test x "
               "--box-test on each builder of --builders (default here: lbvh,lbvh63), on the hard cases of "
               "HARD_CASES.md and each SCENE given (optional; its primary and diffuse rays at --size, default "
               "here 512): Mrays/s and leaks per million rays (docs/robustness.md)", ""},
              {"--cases", "LIST", "--numerics: the hard cases to run, of split-square, split-square-1e4, far-sphere, "
               "cube-planes, cube-planes-1e5, face-plane; none for only the SCENEs", "all of them"}} +
              camera_option_group() + structure_option_group(false) + intersect_option_group() + quiet_option() + load_option_group() + device_option_group(),
          ""};
}

int run_bench(int argc, char** argv) {
  Args args(argc, argv, 2, bench_command());
  if (args.help()) return print_help(bench_command(), args.help_all());
  apply_quiet(args);
  const bool numerics = args.flag("--numerics");
  if (args.positional().empty() && !numerics) throw Error("bench needs at least one SCENE");
  if (auto json_path = args.value("--json")) prepare_output_file(*json_path);
  if (numerics) {
    if (args.value("--tri-test") || args.value("--box-test"))
      throw Error("--numerics measures every --tri-test and --box-test: leave them out");
    NumericsOptions n;
    n.scenes = args.positional();
    if (auto cases = args.value("--cases")) {
      n.cases = split_list(*cases);
      if (n.cases.empty()) throw Error("--cases needs at least one case, or none");
    }
    n.builders = parse_builder_list(args.value_or("--builders", "lbvh,lbvh63"));
    n.reps = args.uint_or("--reps", 5, 1, 1000);
    parse_size(args.value_or("--size", "512"), 8192, n.width, n.height);
    n.load = load_options(args);
    Context context(context_options(args));
    std::printf("device: %s (%s %s)\n", context.info().name.c_str(), context.info().driver_name.c_str(),
                context.info().driver_info.c_str());
    std::vector<json> records = bench_numerics(context, n);
    for (json& r : records) r["reps"] = n.reps;
    if (auto path = args.value("--json")) write_text_file(*path, json(records).dump(1) + "\n");
    return 0;
  }
  // --animation without --time: the animation played (bench_animation.hpp);
  // with --time, the scene is benchmarked at that one pose, as below.
  if (args.value("--animation") && !args.value("--time")) {
    if (args.positional().size() != 1) throw Error("bench --animation plays one SCENE (a glTF file)");
    AnimationBench b;
    b.path = args.positional()[0];
    const std::string ext = b.path.size() >= 4 ? b.path.substr(b.path.rfind('.') == std::string::npos ? 0 : b.path.rfind('.')) : "";
    if (ext != ".gltf" && ext != ".glb" && ext != ".GLTF" && ext != ".GLB")
      throw Error(b.path + ": bench --animation plays a glTF file's animation (.gltf or .glb)");
    b.animation = *args.value("--animation");
    b.builder = parse_builder(args.value_or("--builders", builder_name(DEFAULT_BUILDER)));
    const std::string frames = args.value_or("--frames", "60");
    const FrameRange range = parse_frame_range(frames, true);
    if (range.last == range.first) throw Error("bench --animation --frames A:B needs A < B, got '" + frames + "'");
    b.first_frame = range.first;
    b.last_frame = range.last;
    b.fps = args.float_or("--fps", 24.0f, 0.001f, 10000.0f);
    b.rebuild_ratio = args.float_or("--rebuild-at", 1.2f, 1.0f, 100.0f);
    b.rule_given = args.value("--rebuild-at").has_value();
    b.check_pose = !args.flag("--no-pose-check");
    b.instances = parse_instances_mode(args.value_or("--instances", "auto"));
    if (b.instances == InstancesMode::TwoLevel)
      throw Error("bench --animation: --instances two-level: a file that moves instances only plays in two levels "
                  "with auto; one that deforms meshes plays as one level");
    parse_size(args.value_or("--size", "256"), 8192, b.width, b.height);
    Context context(context_options(args));
    std::printf("device: %s (%s %s)\n", context.info().name.c_str(), context.info().driver_name.c_str(),
                context.info().driver_info.c_str());
    const json record = bench_animation(context, b);
    if (auto path = args.value("--json")) write_text_file(*path, json::array({record}).dump(1) + "\n");
    return 0;
  }
  if (args.value("--fps") || args.flag("--no-pose-check")) throw Error("--fps and --no-pose-check apply to --animation");
  const IntersectTests tests = intersect_tests(args);
  const Options o = parse_options(args);
  ContextOptions copts = context_options(args);
  copts.ray_query = o.driver;
  Context context(copts);
  TracePass tracer(context, tests);
  WideEncodePass wide_pass(context);
  RenderPass render_pass(context, tests);
  std::vector<TraceAccess> accesses;
  for (const std::string& a : o.accesses) accesses.push_back(parse_access(a, context));
  std::printf("device: %s (%s %s)%s\n", context.info().name.c_str(), context.info().driver_name.c_str(),
              context.info().driver_info.c_str(),
              context.info().type == "cpu" ? (" on " + host_cpu_model() + ", " +
                                              std::to_string(std::thread::hardware_concurrency()) + " threads")
                                                 .c_str()
                                           : "");
#ifndef VKRT_HAVE_EMBREE
  if (o.embree) std::printf("embree: skipped (not built with Embree)\n");
#endif
  std::vector<json> records;
  if (args.flag("--refit")) {
    const uint32_t frames = args.uint_or("--frames", 60, 1, 1000);
    const double rebuild_at = args.float_or("--rebuild-at", 1.2f, 1.0f, 100.0f);
    for (const std::string& spec : args.positional())
      for (json& r : bench_refit(context, spec, o.builders, frames, rebuild_at)) records.push_back(std::move(r));
    if (auto path = args.value("--json")) write_text_file(*path, json(records).dump(1) + "\n");
    return 0;
  }
  for (const std::string& path : args.positional()) {
    const size_t first_record = records.size();
    Scene scene = load_scene_logged(path, args, true);
    if (scene.positions.empty())
      throw Error(scene.source + ": bench compares every ray with the reference on the flattened triangles, and "
                  "this scene is too large to flatten (vkrt trace and build-stats take it in two levels)");
    // An instanced scene: flattened and two levels side by side (auto), or one.
    const bool flattened = !scene.instances || load_options(args).instances != InstancesMode::TwoLevel;
    Stopwatch watch;
    say("making %ux%u camera rays, their shadow, diffuse and AO rays, close-up and random rays, and the "
        "double-precision reference hits", o.width, o.height);
    // A camera given by the camera options (e.g. close to a small object),
    // else the frontal framing of the scene's box.
    std::optional<CameraChoice> camera;
    for (const char* flag : {"--camera", "--eye", "--look-at", "--up", "--fov"})
      if (args.value(flag) && !camera) camera = choose_camera(args, scene, o.width, o.height);
    if (camera) say("camera (%s): %s", camera->source.c_str(), describe_camera(*camera).c_str());
    const BenchRays rays = make_bench_rays(scene, o.width, o.height, 1, camera ? &camera->camera : nullptr);
    std::optional<GpuShading> shading;
    std::optional<RenderFrame> frame;
    if (o.render_frame) {
      RenderSettings s;
      s.width = o.width;
      s.height = o.height;
      s.spp = 1;
      s.integrator = gpu::INTEGRATOR_DIRECT;  // a frame of camera, shadow and AO rays
      shading.emplace(upload_shading(context, scene, s));
      frame.emplace(RenderFrame{render_pass, *shading, s, scene});
    }
    const std::vector<RaySet> sets = ray_sets(rays, o);
    const bool with_bvh = std::find(o.structures.begin(), o.structures.end(), Accel::Bvh2) != o.structures.end();
    const std::vector<std::vector<Hit>> second =
        with_bvh && o.embree ? second_reference(scene, sets) : decltype(second){};
    const double sweep_cost =
        with_bvh ? compute_metrics(build_cpu_bvh(make_build_input(scene.positions), CpuBuilder::SahSweep)).sah_cost : 0.0;
    std::printf("%s: %u triangles\n  rays: primary %zu, closeup %zu, shadow %zu, diffuse %zu, ao %zu, random %zu\n"
                "  (a %ux%u camera; rays and reference hits made in %.0f ms)\n",
                scene.source.c_str(), scene.triangle_count(), rays.primary.size(), rays.closeup.size(),
                rays.shadow.size(), rays.diffuse.size(), rays.ao.size(), rays.random.size(), o.width, o.height,
                watch.ms());
    print_record_header();
    for (Accel structure : o.structures) {
      if (!is_bvh(structure)) {
        say("%s: %u timed builds after a warm-up, then %zu ray sets", accel_name(structure).c_str(), o.reps,
            sets.size());
        records.push_back(bench_structure(context, tracer, scene, structure, o.structure_options, sets, o.reps,
                                          accesses.front()));
        print_record(records.back());
        continue;
      }
      for (size_t i = 0; i < o.builders.size(); ++i) {
        const BuilderKind kind = o.builders[i];
        say("[%zu/%zu] %s: %u timed builds after a warm-up, then %zu ray sets in %zu layout%s", i + 1,
            o.builders.size(), builder_name(kind).c_str(), o.reps, sets.size(), o.layouts.size(),
            o.layouts.size() == 1 ? "" : "s");
        if (flattened)
          for (json& r : bench_builder(context, tracer, wide_pass, frame, scene, kind, o.layouts, accesses, o.kernels,
                                       sets, o.reps, sweep_cost, second)) {
            if (scene.instances) r["instances_mode"] = "flatten";
            records.push_back(std::move(r));
            print_record(records.back());
          }
        if (scene.instances)
          for (json& r : bench_two_level(context, tracer, scene, kind, o.layouts, accesses, sets, o.reps)) {
            records.push_back(std::move(r));
            print_record(records.back());
          }
      }
      if (o.embree) bench_embree(records, context, scene, sets, o.reps);
      if (o.driver) bench_driver(records, context, scene, sets, o.reps, args.flag("--slow-references"));
    }
    print_bench_summary(records, first_record, std::thread::hardware_concurrency());
    for (size_t k = first_record; k < records.size(); ++k)
      records[k]["camera"] = camera ? json(describe_camera(*camera)) : json(nullptr);
  }
  for (json& r : records) {
    // vkrt's BVH kernels; the references test with their own, and the other
    // structures' kernels always with the exact pair.
    if (r["kind"] != "reference" && r.value("structure", "bvh") == "bvh") {
      r["tri_test"] = triangle_test_name(tests.triangle);
      r["box_test"] = box_test_name(tests.box);
    }
    r["reps"] = o.reps;
    if (!r.contains("camera")) r["camera"] = nullptr;
    r["ray_size"] = std::to_string(o.width) + "x" + std::to_string(o.height);
  }
  if (auto path = args.value("--json")) {
    write_text_file(*path, json(records).dump(1) + "\n");
  }
  return 0;
}

}  // namespace vkrt::cli
