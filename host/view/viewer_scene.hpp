// The viewer's scene: the loaded scene, its BVH on the device, the shading
// data and what the overlay reports about them; and the background jobs
// that load scenes, run CPU builders and measure BVHs while the window
// keeps rendering the old ones (results are taken on the main thread,
// which alone uses the Vulkan queue).
#pragma once
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "bvh/bvh.hpp"
#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/deforming_accel.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/two_level_accel.hpp"
#include "render/gpu_shading.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene.hpp"
#include "view/overlay_panel.hpp"

namespace vkrt::view {

struct ViewerScene {
  std::shared_ptr<const Scene> scene;
  Bounds bounds;
  BuilderKind builder = DEFAULT_BUILDER;
  BuiltBvh bvh;
  std::shared_ptr<const Bvh> host_bvh;  // CPU builders: the host copy, shared with the metrics job
  std::shared_ptr<const GpuShading> shading;  // kept across builder switches (it does not depend on the BVH)
  BvhReadout readout;
  uint64_t generation = 0;  // tells the measurements of one BVH from another's
  // A scene that animates (Scene::deformation): its structure updated per
  // frame (gpu/animated_accel.hpp), traced instead of `bvh` (one level,
  // DeformingAccel) or updating `two` in place (RigidInstancesAccel).
  std::shared_ptr<AnimatedAccel> animated;
  // A scene traced in two levels (traces_two_levels): built instead of `bvh`.
  std::shared_ptr<TwoLevelBuild> two;
  const GpuAccel& accel() const { return animated ? animated->accel() : two ? two->accel : bvh.gpu; }
};

// Whether the viewer traces `scene` in two levels: its load kept instances
// (the --instances rule) and its animation, if any, moves them rigidly
// (Deformation::rigid: it plays by the top level); a scene whose animation
// deforms meshes plays as one level (gpu/deforming_accel.hpp).
bool traces_two_levels(const Scene& scene);

// What a worker hands back: the scene (new or the current one) and, for a
// CPU builder, its BVH.
struct PreparedScene {
  std::shared_ptr<const Scene> scene;
  BuilderKind builder = DEFAULT_BUILDER;
  std::optional<Bvh> cpu_bvh;
  double cpu_build_ms = 0;
  std::shared_ptr<const GpuShading> shading;  // uploaded already (the first scene: its kernels compile meanwhile)
};

// Loads `path` ("" = the built-in scene) and runs a CPU builder: any thread.
PreparedScene prepare_scene(const std::string& path, BuilderKind builder, const GltfLoadOptions& options);
// `gpu_pipelines` (GPU builders): the builder's pipelines, compiled ahead
// here (warm_up_pipelines), so that the main thread's build does not wait
// for lavapipe's compiles.
PreparedScene prepare_build(std::shared_ptr<const Scene> scene, BuilderKind builder, const Context* context = nullptr,
                            std::vector<PipelineDesc> gpu_pipelines = {});
// Uploads or builds on the device: the main thread. `current`: the scene
// shown now, whose shading data a rebuild of the same scene reuses.
ViewerScene finish_scene(Context& context, LbvhBuilder& lbvh, PreparedScene prepared, const ViewerScene& current,
                         const RenderSettings& settings, uint64_t generation, Accel layout = DEFAULT_ACCEL);

// One background job at a time: a load or a build.
class SceneJob {
 public:
  bool busy() const { return future_.valid(); }
  const std::string& what() const { return what_; }
  void start(std::string what, std::function<PreparedScene()> work);
  // The result once the job is done (then it is no longer busy); a failed
  // job gives its error message instead.
  std::optional<PreparedScene> take(std::string& error);
  double elapsed_ms() const;

 private:
  std::future<PreparedScene> future_;
  std::string what_;
  std::chrono::steady_clock::time_point start_;
};

// The BVH's metrics and the ratio of its SAH cost to the sweep SAH
// builder's, measured on a worker from the host copy of the BVH; the sweep
// reference is built once per scene.
struct BvhMeasurement {
  uint64_t generation = 0;
  const Scene* scene = nullptr;  // whose sweep SAH sweep_sah is
  BvhMetrics metrics;
  double sweep_sah = 0;
};

class MetricsJob {
 public:
  // Measures `scene`'s BVH. A measurement still running is not waited for:
  // this one starts when it is done (a replaced std::async future would block).
  void start(Context& context, const ViewerScene& scene);
  // Fills `scene.readout` when the measurement of this scene's BVH is done.
  void poll(ViewerScene& scene);
  double sweep_sah() const { return sweep_sah_; }
  const Scene* sweep_scene() const { return sweep_scene_; }

 private:
  void launch();
  std::future<BvhMeasurement> future_;
  std::function<BvhMeasurement(double known_sweep_sah)> next_;
  double sweep_sah_ = 0;
  const Scene* sweep_scene_ = nullptr;
};

}  // namespace vkrt::view
