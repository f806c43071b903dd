#include "render/aov_images.hpp"

#include "check.hpp"
#include "util/nearest_name.hpp"
#include "image/image.hpp"
#include "io/output_path.hpp"
#include "util/split_list.hpp"

namespace vkrt {

std::vector<Aov> parse_aovs(const std::string& list) {
  std::vector<Aov> out;
  for (const std::string& name : split_list(list)) {
    if (name == "depth") out.push_back(Aov::Depth);
    else if (name == "normal") out.push_back(Aov::Normal);
    else if (name == "primid") out.push_back(Aov::PrimId);
    else if (name == "heat") out.push_back(Aov::Heat);
    else if (name == "albedo") out.push_back(Aov::Albedo);
    else throw Error(unknown_name_message("AOV", name, {"depth", "normal", "primid", "heat", "albedo"}));
  }
  return out;
}

std::string aov_name(Aov aov) {
  switch (aov) {
    case Aov::Depth: return "depth";
    case Aov::Normal: return "normal";
    case Aov::PrimId: return "primid";
    case Aov::Heat: return "heat";
    case Aov::Albedo: return "albedo";
  }
  return "?";
}

std::string aov_output_path(const std::string& output, Aov aov) {
  size_t dot = output.rfind('.');
  std::string stem = dot == std::string::npos ? output : output.substr(0, dot);
  return stem + "." + aov_name(aov) + (lowercase_extension(output) == ".pfm" ? ".pfm" : ".exr");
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
      case Aov::Albedo: c = glm::vec3(a.albedo); break;
    }
    img.pixels[i] = glm::vec4(c, 1.0f);
  }
  return img;
}

void write_aov_image(const std::string& path, const Image& image) { write_image(path, image); }

void write_layered_exr(const std::string& path, const RenderOutput& out, const std::vector<Aov>& aovs) {
  const Image& beauty = out.image;
  auto channel = [&](const std::string& name, const Image& img, int c) {
    ExrChannel ch{name, std::vector<float>(img.pixels.size())};
    for (size_t i = 0; i < img.pixels.size(); ++i) ch.values[i] = img.pixels[i][c];
    return ch;
  };
  std::vector<ExrChannel> channels = {channel("R", beauty, 0), channel("G", beauty, 1), channel("B", beauty, 2),
                                      channel("A", beauty, 3)};
  for (Aov aov : aovs) {
    Image img = aov_image(out, aov);
    std::string layer = aov_name(aov) + ".";
    if (aov == Aov::Normal) {
      for (int c = 0; c < 3; ++c) channels.push_back(channel(layer + "XYZ"[c], img, c));
    } else if (aov == Aov::Albedo) {
      for (int c = 0; c < 3; ++c) channels.push_back(channel(layer + "RGB"[c], img, c));
    } else {
      channels.push_back(channel(layer + "Y", img, 0));
    }
  }
  write_exr_channels(path, beauty.width, beauty.height, std::move(channels));
}

}  // namespace vkrt
