#include "render/aov_images.hpp"

#include "check.hpp"
#include "image/image.hpp"
#include "util/split_list.hpp"

namespace vkrt {

std::vector<Aov> parse_aovs(const std::string& list) {
  std::vector<Aov> out;
  for (const std::string& name : split_list(list)) {
    if (name == "depth") out.push_back(Aov::Depth);
    else if (name == "normal") out.push_back(Aov::Normal);
    else if (name == "primid") out.push_back(Aov::PrimId);
    else if (name == "heat") out.push_back(Aov::Heat);
    else throw Error("unknown AOV '" + name + "' (depth, normal, primid, heat)");
  }
  return out;
}

std::string aov_name(Aov aov) {
  switch (aov) {
    case Aov::Depth: return "depth";
    case Aov::Normal: return "normal";
    case Aov::PrimId: return "primid";
    case Aov::Heat: return "heat";
  }
  return "?";
}

std::string aov_output_path(const std::string& output, Aov aov) {
  size_t dot = output.rfind('.');
  std::string stem = dot == std::string::npos ? output : output.substr(0, dot);
  std::string ext = dot == std::string::npos ? "" : output.substr(dot);
  return stem + "." + aov_name(aov) + (ext == ".pfm" ? ".pfm" : ".exr");
}

Image aov_image(const RenderOutput& out, Aov aov) {
  CHECK_MSG(out.aov.size() == out.image.pixels.size(), "the render did not write AOVs");
  Image img;
  img.width = out.image.width;
  img.height = out.image.height;
  img.pixels.resize(out.aov.size());
  for (size_t i = 0; i < out.aov.size(); ++i) {
    const gpu::AovPixel& a = out.aov[i];
    glm::vec3 c(0.0f);
    switch (aov) {
      case Aov::Depth: c = glm::vec3(a.depth); break;
      case Aov::Normal: c = glm::vec3(a.normal); break;
      case Aov::PrimId: c = glm::vec3(a.prim == gpu::HIT_NONE ? -1.0f : float(a.prim)); break;
      case Aov::Heat: c = glm::vec3(float(glm::floatBitsToUint(a.normal.w))); break;
    }
    img.pixels[i] = glm::vec4(c, 1.0f);
  }
  return img;
}

void write_aov_image(const std::string& path, const Image& image) { write_image(path, image); }

}  // namespace vkrt
