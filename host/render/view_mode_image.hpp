// The inspection views (--view base-colour, normals, primitive, depth,
// heat-nodes, heat-triangles, bvh-depth) as 8-bit images: the display
// pass's mapping (shaders/display.comp, display_push.h), for the viewer's
// display pass and for `vkrt render --view MODE -o x.png`.
//   colour views (base-colour, normals, primitive): the linear colour,
//     clamped, sRGB-encoded (normals are shown as 0.5 + 0.5 n);
//   scalar views: the mean over the samples (heat: of all samples; depth,
//     bvh-depth: of the samples that hit) through the colour scale
//     (colour_scale.h, viridis) over [0, range], blended with the miss
//     colour by the share of samples that missed (depth, bvh-depth).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "image/image.hpp"

namespace vkrt {

// The display pass mode of a view mode (DISPLAY_TONE_MAPPED for shaded).
uint32_t display_mode(uint32_t view_mode);

// The largest value a scalar view shows in `image` (the render's
// per-pixel means): the top of its colour scale in `vkrt render`; at least 1e-6.
float view_mode_range(const Image& image, uint32_t view_mode);

// The RGBA8 codes (alpha 255) of an inspection view of `image`, as the
// display pass would give them; `miss` is the linear background colour.
std::vector<uint32_t> view_mode_rgba8(const Image& image, uint32_t view_mode, float range, glm::vec3 miss);

}  // namespace vkrt
