// Materials (base colour factor and texture) and the textures they use.
// glTF 2.0 §3.9 "Materials" (metallic-roughness base colour), §3.8
// "Textures" (textures, images, samplers).
#include <climits>
#include <map>

#include <stb_image.h>

#include "scene/gltf_accessor.hpp"

namespace vkrt::gltf {
namespace {

// The encoded bytes of an image: its buffer view, or the URI's contents that
// gltf_loader.cpp's image callback kept.
ByteRange encoded_image(const Source& src, int index, const std::string& what) {
  const auto& image = src.model.images[size_t(index)];
  if (image.bufferView >= 0) return buffer_view_bytes(src, image.bufferView, what);
  if (image.image.empty())
    src.fail(what + " could not be read" +
             (image.uri.empty() || image.uri.rfind("data:", 0) == 0
                  ? std::string()
                  : " from '" + image.uri + "'"));
  return {image.image.data(), image.image.size()};
}

// Decodes to RGBA8: stb_image expands 1 to 3 channels to RGBA (grey to RGB,
// opaque alpha) and converts 16-bit channels to 8-bit.
Texture decode(const Source& src, int index, const std::string& what) {
  const ByteRange bytes = encoded_image(src, index, what);
  if (bytes.size > size_t(INT_MAX)) src.fail(what + " is larger than 2 GiB");
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(bytes.data, int(bytes.size), &w, &h, &channels, 4);
  if (pixels == nullptr)
    src.fail(what + " cannot be decoded (PNG and JPEG are supported): " + stbi_failure_reason());
  Texture t;
  t.width = uint32_t(w);
  t.height = uint32_t(h);
  t.rgba8.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
  stbi_image_free(pixels);
  return t;
}

void apply_sampler(const Source& src, int sampler, const std::string& what, Texture& t) {
  if (sampler < 0) return;  // REPEAT in both directions
  const auto& samplers = src.model.samplers;
  if (size_t(sampler) >= samplers.size())
    src.fail(what + " refers to missing sampler " + std::to_string(sampler) + ": the file has " +
             std::to_string(samplers.size()) + " samplers");
  t.wrap_s = samplers[size_t(sampler)].wrapS;
  t.wrap_t = samplers[size_t(sampler)].wrapT;
}

// Scene textures by glTF texture index; each is decoded once, on first use.
class TextureTable {
 public:
  TextureTable(const Source& src, Scene& scene) : src_(src), scene_(scene) {}

  int32_t get(int index, const std::string& user) {
    const auto& textures = src_.model.textures;
    if (index < 0 || size_t(index) >= textures.size())
      src_.fail(user + " refers to missing texture " + std::to_string(index) + ": the file has " +
                std::to_string(textures.size()) + " textures");
    if (const auto it = remap_.find(index); it != remap_.end()) return it->second;
    return remap_[index] = add(index);
  }

 private:
  int32_t add(int index) {
    const auto& tex = src_.model.textures[size_t(index)];
    const std::string what = "texture " + std::to_string(index) + quoted(tex.name);
    // No source: the image comes from an extension (e.g. KHR_texture_basisu)
    // that this loader does not read; the material keeps its factor only.
    if (tex.source < 0) return -1;
    const auto& images = src_.model.images;
    if (size_t(tex.source) >= images.size())
      src_.fail(what + " refers to missing image " + std::to_string(tex.source) +
                ": the file has " + std::to_string(images.size()) + " images");
    Texture t = decode(src_, tex.source,
                       "image " + std::to_string(tex.source) +
                           quoted(images[size_t(tex.source)].name) + " (used by " + what + ")");
    apply_sampler(src_, tex.sampler, what, t);
    scene_.textures.push_back(std::move(t));
    return int32_t(scene_.textures.size() - 1);
  }

  const Source& src_;
  Scene& scene_;
  std::map<int, int32_t> remap_;
};

}  // namespace

void load_materials(const Source& src, Scene& scene) {
  TextureTable textures(src, scene);
  const auto& materials = src.model.materials;
  for (size_t i = 0; i < materials.size(); ++i) {
    const auto& pbr = materials[i].pbrMetallicRoughness;
    const std::string what = "material " + std::to_string(i) + quoted(materials[i].name);
    const auto& f = pbr.baseColorFactor;
    if (f.size() != 4)
      src.fail(what + " has a baseColorFactor of " + std::to_string(f.size()) +
               " numbers, expected 4");
    Material m;
    m.base_color = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
    if (pbr.baseColorTexture.index >= 0)
      m.base_color_texture.texture = textures.get(pbr.baseColorTexture.index, what + " base colour");
    scene.materials.push_back(m);
  }
}

}  // namespace vkrt::gltf
