#include "render/view_mode_image.hpp"

#include <algorithm>
#include <cmath>

#include "colour_scale.h"
#include "display_push.h"
#include "render_push.h"

namespace vkrt {

uint32_t display_mode(uint32_t view_mode) {
  switch (view_mode) {
    case gpu::VIEW_SHADED: return gpu::DISPLAY_TONE_MAPPED;
    case gpu::VIEW_DEPTH:
    case gpu::VIEW_BVH_DEPTH: return gpu::DISPLAY_SCALAR_HITS;
    case gpu::VIEW_HEAT_NODES:
    case gpu::VIEW_HEAT_TRIANGLES: return gpu::DISPLAY_SCALAR;
    default: return gpu::DISPLAY_COLOUR;
  }
}

namespace {

// The value a scalar view shows at a pixel of means (r, g = share that hit),
// and whether it has one.
bool scalar_value(const glm::vec4& p, uint32_t mode, float& x) {
  if (mode == gpu::DISPLAY_SCALAR_HITS) {
    if (!(p.y > 0.0f)) return false;
    x = p.x / p.y;
    return true;
  }
  x = p.x;
  return true;
}

uint32_t pack(glm::uvec3 c) { return c.x | c.y << 8 | c.z << 16 | 255u << 24; }

uint32_t display_code(float display_value) {  // display space [0, 1] to a code, rounded (display.comp codes())
  return uint32_t(std::round(std::clamp(display_value, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

float view_mode_range(const Image& image, uint32_t view_mode) {
  const uint32_t mode = display_mode(view_mode);
  float range = 0.0f;
  for (const glm::vec4& p : image.pixels) {
    float x = 0.0f;
    if (scalar_value(p, mode, x) && std::isfinite(x)) range = std::max(range, x);
  }
  return std::max(range, 1e-6f);
}

std::vector<uint32_t> view_mode_rgba8(const Image& image, uint32_t view_mode, float range, glm::vec3 miss) {
  const uint32_t mode = display_mode(view_mode);
  const glm::vec3 miss_display(float(linear_to_srgb8(miss.x)) / 255.0f, float(linear_to_srgb8(miss.y)) / 255.0f,
                               float(linear_to_srgb8(miss.z)) / 255.0f);
  std::vector<uint32_t> out(image.pixels.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    if (mode == gpu::DISPLAY_COLOUR) {
      out[i] = pack({linear_to_srgb8(p.x), linear_to_srgb8(p.y), linear_to_srgb8(p.z)});
      continue;
    }
    float x = 0.0f;
    const float coverage = mode == gpu::DISPLAY_SCALAR_HITS ? std::clamp(p.y, 0.0f, 1.0f) : 1.0f;
    const glm::vec3 scaled = scalar_value(p, mode, x) ? gpu::colour_scale(x / range) : miss_display;
    const glm::vec3 c = glm::mix(miss_display, scaled, coverage);
    out[i] = pack({display_code(c.x), display_code(c.y), display_code(c.z)});
  }
  return out;
}

}  // namespace vkrt
