// Scenes and BVHs in the background: a load or a CPU build runs on a
// worker (SceneJob) while the window renders the old scene; the main
// thread, which alone uses the queue, installs the result. One job at a
// time; a request made meanwhile waits (only the latest).
#include <algorithm>
#include <cstdio>

#include "render/camera_setup.hpp"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

void Viewer::install_scene(PreparedScene prepared) {
  bool new_scene = !scene_.scene || prepared.scene != scene_.scene;
  ViewerScene next = finish_scene(context_, lbvh_, std::move(prepared), scene_, options_.settings, ++generation_,
                                  options_.layout);
  start_animation(next, new_scene);
  VK_CHECK(vkDeviceWaitIdle(context_.device()));  // frames in flight read the old buffers
  full_binding_.reset();
  preview_binding_.reset();
  fast_full_binding_.reset();
  fast_preview_binding_.reset();
  scene_ = std::move(next);
  if (new_scene) {
    // Framed for the window as it is now (a later resize keeps the camera).
    VkExtent2D e = window_.framebuffer_extent();
    const uint32_t w = std::max(e.width, 1u), h = std::max(e.height, 1u);
    const bool first = !first_scene_installed_;
    first_scene_installed_ = true;
    rig_ = CameraRig(first && options_.start_camera ? options_.start_camera(*scene_.scene, w, h)
                                                    : scene_camera(*scene_.scene, w, h),
                     scene_.bounds);
    if (first && options_.start_focus)
      controls_.render.focus_distance = options_.start_focus(*scene_.scene, rig_.camera(), w, h);
    if (options_.camera_path == "orbit") path_ = CameraPath::orbit(rig_.camera(), rig_.pivot());
    else if (!options_.camera_path.empty()) path_ = CameraPath::load(options_.camera_path, rig_.camera());
    camera_version_ = rig_.version();
    user_moved_ = false;
  }
  controls_.builder = scene_.builder;
  heat_range_mode_ = UINT32_MAX;
  metrics_.start(context_, scene_);
  if (full_) rebind();
  reconfigure();
}

std::vector<PipelineDesc> Viewer::gpu_build_pipelines(BuilderKind builder) const {
  if (!is_gpu_builder(builder)) return {};
  const BuilderInfo& info = builder_info(builder);
  return lbvh_.pipelines(info.morton_bits, info.hierarchy, info.max_leaf_size);
}

void Viewer::start_or_queue(std::function<void()> start) {
  if (job_.busy()) queued_job_ = std::move(start);
  else start();
}

void Viewer::request_build(BuilderKind builder) {
  Clock::time_point requested = Clock::now();
  // The scene is read when the job starts: a load queued before this
  // request has then replaced it.
  start_or_queue([this, builder, requested] {
    std::shared_ptr<const Scene> scene = scene_.scene;
    job_kind_ = "builder";
    job_requested_ = requested;
    // A GPU builder's kernels compile in the job, the window meanwhile showing the old BVH's image.
    std::vector<PipelineDesc> pipelines = gpu_build_pipelines(builder);
    const Context* context = &context_;
    job_.start("building " + builder_name(builder) + " BVH", [scene, builder, context, pipelines] {
      return prepare_build(scene, builder, context, pipelines);
    });
  });
}

void Viewer::request_load(const std::string& path) {
  Clock::time_point requested = Clock::now();
  start_or_queue([this, path, requested] {
    BuilderKind builder = controls_.builder;
    job_kind_ = "load";
    job_requested_ = requested;
    GltfLoadOptions load = options_.load;
    std::vector<PipelineDesc> pipelines = gpu_build_pipelines(builder);
    const Context* context = &context_;
    job_.start("loading " + path, [path, builder, load, context, pipelines] {
      PreparedScene p = prepare_scene(path, builder, load);
      warm_up_pipelines(*context, pipelines, 0, true);
      return p;
    });
  });
}

void Viewer::poll_jobs() {
  metrics_.poll(scene_);
  if (!job_.busy()) return;
  std::string error;
  std::optional<PreparedScene> done = job_.take(error);
  if (!done && error.empty()) return;  // still running
  std::string kind = job_kind_;
  if (done) {
    try {
      install_scene(std::move(*done));
      double ms = ms_between(job_requested_, Clock::now());
      message_.clear();
      say((kind == "builder" ? "switched to " + builder_name(scene_.builder) : "loaded " + scene_.scene->source) +
          " in " + std::to_string(int(ms)) + " ms");
      events_.push_back({{"frame", frame_index_}, {"event", kind}, {"builder", builder_name(scene_.builder)},
                         {"scene", scene_.scene->source}, {"ms", ms}});
      if (kind != "builder") say_scene_notes();
      window_.set_title("vkrt view - " + scene_stem(scene_.scene->source));
    } catch (const DeviceFault&) {  // the device, not the scene: the viewer ends (exit 4 or 6)
      throw;
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  if (!error.empty()) {
    message_ = "error: " + error;
    std::fprintf(stderr, "vkrt view: error: %s (keeping %s)\n", error.c_str(), scene_.scene->source.c_str());
    events_.push_back({{"frame", frame_index_}, {"event", kind + "-failed"}, {"error", error}});
    controls_.builder = scene_.builder;
  }
  if (queued_job_) std::exchange(queued_job_, nullptr)();
}

}  // namespace vkrt::view
