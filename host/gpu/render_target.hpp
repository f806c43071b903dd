// Where a render accumulates: images that stay on the device for as long as
// the render (or the viewer's view) lasts, read back only when asked.
//   accum    rgba32f  per pixel the filter-weighted sums (rgb = sum w * value, a = sum w)
//   aov_hit  rgba32ui per pixel the centre ray's t, primitive, u, v (as bits)
//   aov_normal rgba32ui  its facing shading normal (bits) and nodes visited
//   aov_albedo rgba32f   its base colour
//   display  rgba8    the display pass's output (the window's image, the PNG),
//                     written as 8-bit codes through an R8G8B8A8_UINT view
// The AOV images are 1 x 1 unless the target was made with AOVs.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "render_push.h"
#include "vk/buffer.hpp"
#include "vk/image.hpp"

namespace vkrt {

class RenderTarget {
 public:
  // The images are created and put in GENERAL layout (waits once).
  RenderTarget(Context& context, uint32_t width, uint32_t height, bool aovs, const std::string& name = "render");

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  bool has_aovs() const { return has_aovs_; }

  const Image2D& accum() const { return accum_; }
  const Image2D& aov_hit() const { return aov_hit_; }
  const Image2D& aov_normal() const { return aov_normal_; }
  const Image2D& aov_albedo() const { return aov_albedo_; }
  const Image2D& display() const { return display_; }
  const Buffer& stats() const { return stats_; }

  // Records zeroing the render counters (then a barrier before the render).
  void record_clear_stats(VkCommandBuffer cmd) const;

  // Replaces the sums (waits): a render resumed, or a test's crafted input.
  void upload_sums(Context& context, const std::vector<gpu::AccumPixel>& sums) const;

  // Read-backs (each waits for the device). Rows go through staging buffers
  // of at most ~16 MiB, so an image of any size can be read.
  std::vector<gpu::AccumPixel> download_sums(Context& context) const;
  // The sums divided on the host: rgb / w per pixel (IEEE division, so that
  // it is exact where the CPU reference is), alpha 1; 0 where w = 0.
  Image download_linear(Context& context) const;
  std::vector<gpu::AovPixel> download_aov(Context& context) const;  // needs has_aovs()
  std::vector<uint32_t> download_display(Context& context) const;   // RGBA8 packed, row-major
  gpu::RenderStats download_stats(Context& context) const;

 private:
  uint32_t width_ = 0, height_ = 0;
  bool has_aovs_ = false;
  Image2D accum_, aov_hit_, aov_normal_, aov_albedo_, display_;
  Buffer stats_;
};

// Reads an image of `bytes_per_pixel` texels back into a vector of T (one T
// per texel), in row chunks of at most ~16 MiB.
template <typename T>
std::vector<T> download_image(Context& context, const Image2D& image) {
  std::vector<T> out(size_t(image.width()) * image.height());
  uint32_t rows_per_chunk = std::max<uint32_t>(1, uint32_t((16u << 20) / (uint64_t(image.width()) * sizeof(T))));
  for (uint32_t row = 0; row < image.height(); row += rows_per_chunk) {
    uint32_t rows = std::min(rows_per_chunk, image.height() - row);
    download_image_rows(context, image, row, rows, sizeof(T), out.data() + size_t(row) * image.width());
  }
  return out;
}

}  // namespace vkrt
