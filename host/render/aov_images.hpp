// Arbitrary output variables of a render: what the ray through each pixel's
// centre saw, as float images (EXR or PFM beside the main output).
//   depth   t of the hit = distance along the camera's forward axis (+inf: miss)
//   normal  the facing shading normal, world space, in rgb (0: miss)
//   primid  the primitive id as a float in every channel (-1: miss; exact below 2^24)
//   heat    BVH nodes visited by the ray, in every channel
//   albedo  the surface's base colour (factor x texture x COLOR_0), rgb (0: miss)
// For denoisers: albedo and normal. With an .exr output the beauty image and
// every AOV are also written as the layers of that one file (image.hpp
// write_exr_layers: channels R, G, B, A, then depth.Y, normal.X/Y/Z,
// primid.Y, heat.Y, albedo.R/G/B), as compositing tools read them.
#pragma once
#include <string>
#include <vector>

#include "gpu/render_pass.hpp"
#include "image/image.hpp"

namespace vkrt {

enum class Aov { Depth, Normal, PrimId, Heat, Albedo };

// Parses a comma-separated list ("" → none); throws vkrt::Error on unknown names.
std::vector<Aov> parse_aovs(const std::string& list);
std::string aov_name(Aov aov);

// out.exr → out.depth.exr; a .png output gets .exr AOVs; .pfm gets .pfm.
std::string aov_output_path(const std::string& output, Aov aov);

// The AOV as an image (needs out.aov, i.e. RenderParams::write_aov).
Image aov_image(const RenderOutput& out, Aov aov);

void write_aov_image(const std::string& path, const Image& image);

// The beauty image (R, G, B, A) and each AOV as its layer, in one EXR.
void write_layered_exr(const std::string& path, const RenderOutput& out, const std::vector<Aov>& aovs);

}  // namespace vkrt
