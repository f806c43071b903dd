#include "cli/bench_refit.hpp"

#include <cstdio>
#include <optional>

#include "bvh/metrics.hpp"
#include "cli/bench_records.hpp"
#include "cli/common.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/refit_pass.hpp"
#include "scene/procedural.hpp"
#include "util/summary.hpp"

namespace vkrt::cli {
namespace {

using nlohmann::json;

double sah_cost(Context& context, const GpuAccel& bvh) { return compute_metrics(download_bvh(context, bvh)).sah_cost; }

// The builder's tree of one frame, refittable, and its SAH cost.
struct FrameTree {
  BuiltBvh built;
  double built_sah = 0;  // when it was built
};

FrameTree build_frame(Context& context, const Scene& scene, BuilderKind kind) {
  FrameTree t{build_bvh(context, scene, kind, nullptr, true)};
  t.built_sah = sah_cost(context, t.built.gpu);
  return t;
}

json bench_builder(Context& context, const std::string& spec, BuilderKind kind, uint32_t frames, double rebuild_at) {
  RefitPass& refit = context.per_context<RefitPass>();
  const Scene frame0 = make_procedural_scene(spec, 0.0f);
  build_bvh(context, frame0, kind);  // warm-up
  FrameTree refit_only = build_frame(context, frame0, kind);
  FrameTree ruled = build_frame(context, frame0, kind);
  json per_frame = json::array();
  std::vector<double> refit_ms, rebuild_ms, ruled_ms;
  uint32_t rebuilds = 0;
  double ruled_over_fresh = 0;
  for (uint32_t f = 1; f <= frames; ++f) {
    say("%s: frame %u of %u", builder_name(kind).c_str(), f, frames);
    const Scene scene = make_procedural_scene(spec, float(f) / float(frames));
    Buffer input = upload_lbvh_input(context, scene.positions);
    const RefitTiming refit_timing = refit.refit(refit_only.built.gpu, *refit_only.built.refit_topology, input);
    const double refit_sah = sah_cost(context, refit_only.built.gpu);
    FrameTree fresh = build_frame(context, scene, kind);
    refit_ms.push_back(refit_timing.gpu_ms);
    rebuild_ms.push_back(fresh.built.gpu_ms);
    // The rule, live: refit; if the SAH grew past rebuild_at times its value
    // at the last build, this frame rebuilds instead.
    const RefitTiming ruled_timing = refit.refit(ruled.built.gpu, *ruled.built.refit_topology, input);
    double ruled_sah = sah_cost(context, ruled.built.gpu);
    const bool rebuild = ruled_sah > rebuild_at * ruled.built_sah;
    double ruled_frame_ms = ruled_timing.gpu_ms;  // a rebuild frame pays the refit that decided it too
    if (rebuild) {
      ++rebuilds;
      ruled_frame_ms += fresh.built.gpu_ms;
      ruled = std::move(fresh);
      ruled_sah = ruled.built_sah;
    }
    ruled_ms.push_back(ruled_frame_ms);
    const double fresh_sah = rebuild ? ruled.built_sah : fresh.built_sah;
    ruled_over_fresh += ruled_sah / fresh_sah;
    per_frame.push_back({{"frame", f}, {"refit_ms", refit_timing.gpu_ms}, {"rebuild_ms", rebuild_ms.back()},
                         {"refit_sah", refit_sah}, {"rebuild_sah", fresh_sah},
                         {"sah_growth", refit_sah / fresh_sah}, {"ruled", rebuild ? "rebuild" : "refit"},
                         {"ruled_sah", ruled_sah}, {"ruled_ms", ruled_frame_ms}});
  }
  const Summary refit_s = summarize(refit_ms), rebuild_s = summarize(rebuild_ms);
  double ruled_total = 0, rebuild_total = 0;
  for (double v : ruled_ms) ruled_total += v;
  for (double v : rebuild_ms) rebuild_total += v;
  json r = base_record(frame0, builder_name(kind), "gpu", context);
  r["mode"] = "refit";
  r["frames"] = frames;
  r["rebuild_at"] = rebuild_at;
  r["refit_ms"] = refit_s.median;
  r["refit_ms_min"] = refit_s.min;
  r["refit_ms_max"] = refit_s.max;
  r["rebuild_ms"] = rebuild_s.median;
  r["rebuild_ms_min"] = rebuild_s.min;
  r["rebuild_ms_max"] = rebuild_s.max;
  r["refit_over_rebuild"] = rebuild_s.median > 0 ? refit_s.median / rebuild_s.median : 0.0;
  r["frame0_sah"] = refit_only.built_sah;
  r["final_sah_growth"] = per_frame.back()["sah_growth"];
  r["rule"] = {{"rebuilds", rebuilds},
               {"update_ms_total", ruled_total},
               {"always_rebuild_ms_total", rebuild_total},
               {"mean_sah_over_rebuild", ruled_over_fresh / frames}};
  r["per_frame"] = std::move(per_frame);
  return r;
}

}  // namespace

std::vector<json> bench_refit(Context& context, const std::string& spec, const std::vector<BuilderKind>& builders,
                              uint32_t frames, double rebuild_at) {
  if (spec.rfind("procedural:terrain:", 0) != 0)
    throw Error(spec + ": --refit needs a deforming scene, procedural:terrain:N[:SEED] (its waves move)");
  std::vector<json> out;
  std::printf("%s: refit of the frame-0 tree against a rebuild, %u frames; rule: rebuild when the SAH cost "
              "exceeds %.2fx its value at the last build\n",
              spec.c_str(), frames, rebuild_at);
  std::printf("%-12s %10s %10s %8s %12s %10s %9s %14s %14s\n", "builder", "refit ms", "rebuild ms", "ratio",
              "SAH growth", "rebuilds", "rule SAH", "rule ms total", "rebuild total");
  for (BuilderKind kind : builders) {
    if (!is_gpu_builder(kind)) {
      say("%s: skipped (refit is for the GPU builders' trees)", builder_name(kind).c_str());
      continue;
    }
    json r = bench_builder(context, spec, kind, frames, rebuild_at);
    std::printf("%-12s %10.2f %10.2f %8.3f %12.3f %10u %9.3f %14.1f %14.1f\n", builder_name(kind).c_str(),
                r["refit_ms"].get<double>(), r["rebuild_ms"].get<double>(), r["refit_over_rebuild"].get<double>(),
                r["final_sah_growth"].get<double>(), r["rule"]["rebuilds"].get<uint32_t>(),
                r["rule"]["mean_sah_over_rebuild"].get<double>(), r["rule"]["update_ms_total"].get<double>(),
                r["rule"]["always_rebuild_ms_total"].get<double>());
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace vkrt::cli
