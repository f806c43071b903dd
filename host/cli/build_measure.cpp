#include "cli/build_measure.hpp"

#include "check.hpp"
#include "cli/common.hpp"
#include "util/split_list.hpp"

namespace vkrt::cli {

std::vector<BuilderKind> parse_builder_list(const std::string& list) {
  std::vector<BuilderKind> out;
  for (const std::string& name : split_list(list)) out.push_back(parse_builder(name));
  if (out.empty()) throw Error("--builder needs at least one builder");
  return out;
}

BuildMeasurement measure_build(Context& context, const Scene& scene, BuilderKind kind, uint32_t reps,
                               bool keep_last) {
  BuildMeasurement r;
  r.scene = scene.source;
  r.builder = builder_name(kind);
  r.triangles = scene.triangle_count();
  std::vector<double> gpu, host;
  std::map<std::string, std::vector<double>> passes;
  for (uint32_t rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
    Stopwatch watch;
    BuiltBvh built = build_bvh(context, scene, kind);
    if (rep == 0) {
      r.metrics = built.host ? compute_metrics(*built.host) : compute_metrics(download_bvh(context, built.gpu));
      // The time left: the warm-up's wall time per timed build.
      if (watch.ms() * reps > 2000.0)
        say("%s: warm-up build %.1f s; %u timed builds, about %.0f s", r.builder.c_str(), watch.ms() / 1e3, reps,
            watch.ms() * reps / 1e3);
      continue;
    }
    gpu.push_back(built.gpu_ms);
    host.push_back(built.host_ms);
    for (const auto& [name, ms] : built.passes) passes[name].push_back(ms);
    if (keep_last && rep == reps) r.last = std::move(built);
  }
  r.gpu_ms = summarize(gpu);
  r.host_ms = summarize(host);
  for (auto& [name, values] : passes) r.passes[name] = summarize(values).median;
  return r;
}

}  // namespace vkrt::cli
