// What the viewer writes and shows about itself: screenshots of the image
// and of the window, the overlay's readout, the --json file.
#include <cstring>
#include <filesystem>

#include "io/output_path.hpp"
#include "scene/load_scene.hpp"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

namespace {
void make_parent_folder(const std::string& path) {
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
}
}  // namespace

std::string scalar_unit(uint32_t view_mode) {
  switch (view_mode) {
    case gpu::VIEW_DEPTH: return "hit distance (scene units)";
    case gpu::VIEW_BVH_DEPTH: return "BVH depth of the hit (root = 1)";
    case gpu::VIEW_HEAT_NODES: return "nodes visited per camera ray";
    case gpu::VIEW_HEAT_TRIANGLES: return "triangles tested per camera ray";
    default: return "";
  }
}

std::string scene_stem(const std::string& source) {
  std::string stem = std::filesystem::path(source).stem().string();
  return stem.empty() ? "scene" : stem;
}

// The image the last frame showed (the preview's corner while moving).
// Throws when nothing has been shown yet (a run minimised throughout).
void Viewer::write_screenshot(const std::string& path) {
  if (!shown_.target) throw Error("no image has been shown yet to write to " + path);
  VK_CHECK(vkDeviceWaitIdle(context_.device()));
  std::vector<uint32_t> all = shown_.target->download_display(context_);
  std::vector<uint32_t> crop(size_t(shown_.width) * shown_.height);
  for (uint32_t y = 0; y < shown_.height; ++y)
    std::copy_n(all.begin() + ptrdiff_t(size_t(y) * shown_.target->width()), shown_.width,
                crop.begin() + ptrdiff_t(size_t(y) * shown_.width));
  make_parent_folder(path);
  write_png_rgba8(path, shown_.width, shown_.height, crop);
  message_ = "wrote " + path;
  say("wrote " + path + " (" + std::to_string(shown_.width) + "x" + std::to_string(shown_.height) + ", " +
      std::to_string(shown_.spp) + " spp" + (shown_.target == &*preview_ ? ", the moving camera's preview" : "") +
      ")");
}

// P: SCENE-Nspp.png in the working directory, a free name; a failure is
// shown in the overlay, the viewer goes on.
void Viewer::key_screenshot() {
  std::string stem = scene_stem(scene_.scene->source) + "-" + std::to_string(shown_.spp) + "spp";
  std::string name = stem + ".png";
  for (int i = 2; std::filesystem::exists(name); ++i) name = stem + "-" + std::to_string(i) + ".png";
  try {
    write_screenshot(name);
  } catch (const DeviceFault&) {
    throw;
  } catch (const Error& e) {
    message_ = std::string("error: ") + e.what();
    std::fprintf(stderr, "vkrt view: error: %s\n", e.what());
  }
}

// The swapchain image as presented (overlay included), into a host buffer.
void Viewer::record_window_copy(VkCommandBuffer cmd, uint32_t image) {
  VkExtent2D e = swapchain_.extent();
  window_shot_.emplace(context_, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryKind::HostVisible);
  window_shot_extent_ = e;
  window_shot_format_ = swapchain_.format();
  VkImage src = swapchain_.image(image);
  // The overlay pass's dependency to EXTERNAL orders its writes and its
  // change to PRESENT_SRC before this barrier.
  image_barrier(cmd, src, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {e.width, e.height, 1};
  vkCmdCopyImageToBuffer(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, window_shot_->get(), 1, &region);
  image_barrier(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
  host_read_barrier(cmd);
}

void Viewer::write_window_screenshot() {
  VK_CHECK(vkQueueWaitIdle(context_.queue()));
  VkExtent2D e = window_shot_extent_;
  std::vector<uint32_t> pixels(size_t(e.width) * e.height);
  std::memcpy(pixels.data(), window_shot_->mapped(), pixels.size() * 4);
  bool bgra = window_shot_format_ == VK_FORMAT_B8G8R8A8_UNORM || window_shot_format_ == VK_FORMAT_B8G8R8A8_SRGB;
  for (uint32_t& p : pixels) {
    if (bgra) p = (p & 0xff00ff00u) | (p & 0xffu) << 16 | (p >> 16 & 0xffu);
    p |= 0xff000000u;  // the window is opaque
  }
  make_parent_folder(window_shot_path_);
  write_png_rgba8(window_shot_path_, e.width, e.height, pixels);
  say("wrote " + window_shot_path_ + " (the window, " + std::to_string(e.width) + "x" + std::to_string(e.height) + ")");
  window_shot_path_.clear();
  window_shot_.reset();
}

ViewerReadout Viewer::readout() const {
  ViewerReadout r;
  r.scene = scene_.scene->source;
  r.device = context_.info().name;
  r.triangles = uint32_t(drawn_triangles(*scene_.scene));
  r.frame_ms = last_measured_.ms;
  r.fps = last_measured_.ms > 0 ? 1000.0 / last_measured_.ms : 0.0;
  r.mrays = last_measured_.mrays();
  r.spp = shown_.spp;
  r.target_spp = controls_.render.spp;
  r.width = shown_.width;
  r.height = shown_.height;
  r.preview = shown_.target && shown_.target == &*preview_;
  r.bvh = scene_.readout;
  if (job_.busy()) r.busy = job_.what() + " (" + std::to_string(int(job_.elapsed_ms() / 1000)) + " s)";
  r.compiling = kernel_cache_.compiling();
  r.fast_kernels = kernels_ == KernelSet::Fast;
  r.message = message_;
  r.scalar_range = display_push().range_max;
  r.scalar_unit = scalar_unit(controls_.render.view_mode);
  if (controls_.render.view_mode == gpu::VIEW_BVH_DEPTH && scene_.two)
    r.scalar_unit = "BVH depth: not tracked in two levels (--instances flatten for one level's)";
  if (scene_.animated) {
    const Deformation& d = *scene_.scene->deformation;
    AnimationReadout& a = r.animation;
    a.name = d.animation;
    a.start = d.start;
    a.end = d.end;
    a.last = last_update_;
    a.rebuilds = scene_.animated->rebuilds();
    a.two_levels = scene_.two != nullptr;
  }
  return r;
}

void Viewer::write_json() const {
  nlohmann::json frames = nlohmann::json::array();
  for (const FrameRecord& r : log_) frames.push_back(frame_json(r));
  nlohmann::json j = {
      {"scene", scene_.scene->source},
      {"triangles", drawn_triangles(*scene_.scene)},
      {"device", context_.info().name},
      {"builder", builder_name(scene_.builder)},
      {"layout", accel_name(scene_.accel().accel)},
      {"bvh_nodes", scene_.accel().node_count},
      {"window", {options_.width, options_.height}},
      {"present_mode", present_mode_name(swapchain_.present_mode())},
      {"target_frame_ms", options_.target_frame_ms},
      {"spp_per_frame", controls_.spp_per_frame},
      {"spp_target", controls_.render.spp},
      {"warmup_frames", options_.warmup_frames},
      {"first_image_ms", first_image_ms_},
      {"events", events_},
      {"summary",
       {{"all", summary_json(summarize_frames(log_, options_.warmup_frames))},
        {"still", summary_json(summarize_frames(log_, options_.warmup_frames, 0))},
        {"moving", summary_json(summarize_frames(log_, options_.warmup_frames, 1))}}},
      {"frames", frames}};
  make_parent_folder(options_.json);
  write_text_file(options_.json, j.dump(1) + "\n");
}

}  // namespace vkrt::view
