#include "view/viewer_scene.hpp"

#include "vk/vk_check.hpp"

#include <chrono>

#include "scene/load_scene.hpp"
#include "triangle.h"

namespace vkrt::view {

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

bool traces_two_levels(const Scene& scene) {
  return scene.instances && (!scene.deformation || scene.deformation->rigid());
}

PreparedScene prepare_build(std::shared_ptr<const Scene> scene, BuilderKind builder, const Context* context,
                            std::vector<PipelineDesc> gpu_pipelines) {
  PreparedScene out;
  out.scene = std::move(scene);
  out.builder = builder;
  if (context && !gpu_pipelines.empty()) warm_up_pipelines(*context, gpu_pipelines, 0, true);
  // Two levels: the meshes' builds run on the main thread (finish_scene).
  if (!is_gpu_builder(builder) && !traces_two_levels(*out.scene)) {
    auto start = std::chrono::steady_clock::now();
    out.cpu_bvh = build_cpu_bvh(make_build_input(out.scene->positions), cpu_builder(builder));
    out.cpu_build_ms = ms_since(start);
  }
  return out;
}

PreparedScene prepare_scene(const std::string& path, BuilderKind builder, const GltfLoadOptions& options) {
  return prepare_build(std::make_shared<const Scene>(load_scene(path, options)), builder);
}

ViewerScene finish_scene(Context& context, LbvhBuilder& lbvh, PreparedScene prepared, const ViewerScene& current,
                         const RenderSettings& settings, uint64_t generation, Accel layout) {
  ViewerScene out;
  out.scene = prepared.scene;
  out.bounds = world_bounds(*out.scene);
  out.builder = prepared.builder;
  out.generation = generation;
  const bool two_levels = traces_two_levels(*out.scene);
  out.shading = prepared.shading                                   ? prepared.shading
                 : current.scene == out.scene && current.shading ? current.shading
                                                                 : std::make_shared<const GpuShading>(upload_shading(
                                                                       context, *out.scene, settings, two_levels));
  if (two_levels) {
    auto two = std::make_shared<TwoLevelBuild>(build_two_level(context, *out.scene->instances, out.builder, layout, true));
    BvhReadout& r = out.readout;
    r.builder = builder_name(out.builder) + "/" + accel_name(layout);
    r.build_ms = two->bottom_host_ms + two->gather_ms + two->top_host_ms;
    r.gpu_ms = two->gpu_ms();
    r.nodes = two->accel.node_count + (two->accel.top ? two->accel.top->node_count : 0);
    r.bytes = two->bytes();
    r.levels = "two levels: " + std::to_string(out.scene->instances->meshes.size()) + " distinct meshes, " +
               std::to_string(out.scene->instances->instances.size()) + " instances";
    out.bvh.host_ms = r.build_ms;
    out.two = std::move(two);
    return out;
  }
  if (prepared.cpu_bvh) {
    out.bvh.gpu = upload_bvh(context, out.scene->positions, *prepared.cpu_bvh);
    out.host_bvh = std::make_shared<const Bvh>(std::move(*prepared.cpu_bvh));
    out.bvh.host_ms = prepared.cpu_build_ms;
  } else {
    out.bvh = build_bvh(context, *out.scene, prepared.builder, &lbvh);
  }
  if (layout != Accel::Bvh2) {
    // The metrics job reads the binary tree: keep it on the host first.
    if (!out.host_bvh) out.host_bvh = std::make_shared<const Bvh>(download_bvh(context, out.bvh.gpu));
    encode_layout(context, *out.scene, out.bvh, layout);
  }
  BvhReadout& r = out.readout;
  r.builder = builder_name(out.builder) + (layout == Accel::Bvh2 ? "" : "/" + accel_name(layout));
  r.build_ms = out.bvh.host_ms;
  r.gpu_ms = out.bvh.gpu_ms;
  r.passes = out.bvh.passes;
  r.nodes = out.bvh.gpu.node_count;
  r.bytes = layout_bytes(out.bvh.gpu) - 4ull * out.bvh.gpu.triangle_count +  // the nodes
            uint64_t(out.bvh.gpu.triangle_count) * sizeof(gpu::GpuTriangle);
  return out;
}

void SceneJob::start(std::string what, std::function<PreparedScene()> work) {
  what_ = std::move(what);
  start_ = std::chrono::steady_clock::now();
  future_ = std::async(std::launch::async, std::move(work));
}

double SceneJob::elapsed_ms() const { return ms_since(start_); }

std::optional<PreparedScene> SceneJob::take(std::string& error) {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  try {
    return future_.get();
  } catch (const DeviceFault&) {  // the device, not the scene: the viewer ends (exit 4 or 6)
    throw;
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

void MetricsJob::start(Context& context, const ViewerScene& scene) {
  if (scene.two) return;  // one level's readout (BvhReadout::levels)
  // The host copy: CPU builders kept theirs, GPU builds are read back.
  std::shared_ptr<const Bvh> bvh =
      scene.host_bvh ? scene.host_bvh : std::make_shared<const Bvh>(download_bvh(context, scene.bvh.gpu));
  std::shared_ptr<const Scene> s = scene.scene;
  uint64_t generation = scene.generation;
  if (sweep_scene_ != s.get()) sweep_sah_ = 0;
  sweep_scene_ = s.get();
  next_ = [bvh, s, generation](double known_sweep_sah) {
    BvhMeasurement m;
    m.generation = generation;
    m.scene = s.get();
    m.metrics = compute_metrics(*bvh);
    m.sweep_sah = known_sweep_sah;
    if (m.sweep_sah == 0)
      m.sweep_sah = compute_metrics(build_cpu_bvh(make_build_input(s->positions), CpuBuilder::SahSweep)).sah_cost;
    return m;
  };
  if (!future_.valid()) launch();
}

void MetricsJob::launch() {
  future_ = std::async(std::launch::async, std::move(next_), sweep_sah_);
  next_ = nullptr;
}

void MetricsJob::poll(ViewerScene& scene) {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  BvhMeasurement m = future_.get();
  // The sweep cost is kept for the scene it was measured on, if that is
  // still the scene the next measurements are of.
  if (m.scene == sweep_scene_ && m.sweep_sah > 0) sweep_sah_ = m.sweep_sah;
  if (next_) launch();
  if (m.generation != scene.generation) return;  // a BVH replaced meanwhile
  BvhReadout& r = scene.readout;
  r.metrics_ready = true;
  r.sah_cost = m.metrics.sah_cost;
  r.max_depth = m.metrics.max_depth;
  r.sah_ratio = m.sweep_sah > 0 ? m.metrics.sah_cost / m.sweep_sah : 0;
}

}  // namespace vkrt::view
