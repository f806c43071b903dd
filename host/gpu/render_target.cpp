#include "gpu/render_target.hpp"

#include <algorithm>

#include "check.hpp"

namespace vkrt {

namespace {
constexpr VkImageUsageFlags TARGET_USAGE =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
}  // namespace

RenderTarget::RenderTarget(Context& context, uint32_t width, uint32_t height, bool aovs, const std::string& name)
    : width_(width), height_(height), has_aovs_(aovs) {
  if (width == 0 || height == 0) throw Error("a render target needs at least one pixel");
  uint32_t aw = aovs ? width : 1, ah = aovs ? height : 1;
  accum_ = Image2D(context, width, height, VK_FORMAT_R32G32B32A32_SFLOAT, TARGET_USAGE, name + " accumulation");
  aov_hit_ = Image2D(context, aw, ah, VK_FORMAT_R32G32B32A32_UINT, TARGET_USAGE, name + " AOV hit");
  aov_normal_ = Image2D(context, aw, ah, VK_FORMAT_R32G32B32A32_UINT, TARGET_USAGE, name + " AOV normal");
  aov_albedo_ = Image2D(context, aw, ah, VK_FORMAT_R32G32B32A32_SFLOAT, TARGET_USAGE, name + " AOV albedo");
  // The display image is also a blit source (the window) and may be
  // cleared. The display pass writes 8-bit codes through an R8G8B8A8_UINT
  // view (an integer store is exact; a float store to UNORM may round either way).
  display_ = Image2D(context, width, height, VK_FORMAT_R8G8B8A8_UNORM, TARGET_USAGE,
                     name + " display", VK_FORMAT_R8G8B8A8_UINT);
  stats_ = Buffer(context, sizeof(gpu::RenderStats), STORAGE_USAGE, MemoryKind::DeviceLocal);
  context.name_object(uint64_t(stats_.get()), VK_OBJECT_TYPE_BUFFER, name + " stats");
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    for (const Image2D* image : {&accum_, &aov_hit_, &aov_normal_, &aov_albedo_, &display_})
      image_barrier(cmd, image->get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                    VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                    VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                        VK_ACCESS_TRANSFER_WRITE_BIT);
    // Defined contents before the first render: black, no samples.
    VkClearColorValue black{};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, display_.get(), VK_IMAGE_LAYOUT_GENERAL, &black, 1, &range);
    record_clear_stats(cmd);
  });
}

void RenderTarget::record_clear_stats(VkCommandBuffer cmd) const {
  compute_barrier(cmd);  // earlier reads of the counters (a frame's copy of them) -> the fill
  vkCmdFillBuffer(cmd, stats_.get(), 0, VK_WHOLE_SIZE, 0);
  compute_barrier(cmd);
}

void RenderTarget::upload_sums(Context& context, const std::vector<gpu::AccumPixel>& sums) const {
  CHECK(sums.size() == size_t(width_) * height_);
  upload_image_rows(context, accum_, 0, height_, sizeof(gpu::AccumPixel), sums.data());
}

std::vector<gpu::AccumPixel> RenderTarget::download_sums(Context& context) const {
  return download_image<gpu::AccumPixel>(context, accum_);
}

Image RenderTarget::download_linear(Context& context) const {
  std::vector<gpu::AccumPixel> sums = download_sums(context);
  Image out;
  out.width = width_;
  out.height = height_;
  out.pixels.resize(sums.size());
  for (size_t i = 0; i < sums.size(); ++i) {
    glm::vec4 s = sums[i].weighted;
    out.pixels[i] = s.w > 0.0f ? glm::vec4(glm::vec3(s) / s.w, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }
  return out;
}

std::vector<gpu::AovPixel> RenderTarget::download_aov(Context& context) const {
  CHECK_MSG(has_aovs_, "the render target has no AOVs");
  std::vector<glm::uvec4> hit = download_image<glm::uvec4>(context, aov_hit_);
  std::vector<glm::uvec4> normal = download_image<glm::uvec4>(context, aov_normal_);
  std::vector<glm::vec4> albedo = download_image<glm::vec4>(context, aov_albedo_);
  std::vector<gpu::AovPixel> out(hit.size());
  for (size_t i = 0; i < hit.size(); ++i) {
    gpu::AovPixel& a = out[i];
    a.normal = glm::vec4(glm::uintBitsToFloat(normal[i].x), glm::uintBitsToFloat(normal[i].y),
                         glm::uintBitsToFloat(normal[i].z), glm::uintBitsToFloat(normal[i].w));
    a.depth = glm::uintBitsToFloat(hit[i].x);
    a.prim = hit[i].y;
    a.u = glm::uintBitsToFloat(hit[i].z);
    a.v = glm::uintBitsToFloat(hit[i].w);
    a.albedo = albedo[i];
  }
  return out;
}

std::vector<uint32_t> RenderTarget::download_display(Context& context) const {
  return download_image<uint32_t>(context, display_);
}

gpu::RenderStats RenderTarget::download_stats(Context& context) const {
  return download<gpu::RenderStats>(context, stats_, 1)[0];
}

}  // namespace vkrt
