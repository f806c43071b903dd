#include "render/shading_data.hpp"

#include <algorithm>
#include <map>

#include "check.hpp"
#include "image/image.hpp"
#include "scene/instances.hpp"
#include "shading.h"

namespace vkrt {

uint32_t pack_rgba8(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::vector<std::vector<uint8_t>> make_mip_levels(const std::vector<uint8_t>& rgba8, uint32_t width, uint32_t height,
                                                  bool srgb) {
  CHECK(rgba8.size() == size_t(width) * height * 4 && width > 0 && height > 0);
  std::vector<std::vector<uint8_t>> levels = {rgba8};
  float decode[256];
  for (int i = 0; i < 256; ++i) decode[i] = srgb ? srgb_to_linear(float(i) / 255.0f) : float(i) / 255.0f;
  uint32_t w = width, h = height;
  while (w > 1 || h > 1) {
    uint32_t nw = std::max(w / 2, 1u), nh = std::max(h / 2, 1u);
    const std::vector<uint8_t>& above = levels.back();
    std::vector<uint8_t> next(size_t(nw) * nh * 4);
    for (uint32_t y = 0; y < nh; ++y)
      for (uint32_t x = 0; x < nw; ++x) {
        glm::vec4 sum(0.0f);
        float n = 0.0f;
        for (uint32_t dy = 0; dy < 2; ++dy)
          for (uint32_t dx = 0; dx < 2; ++dx) {
            uint32_t sx = std::min(2 * x + dx, w - 1), sy = std::min(2 * y + dy, h - 1);
            if ((dx && w == 1) || (dy && h == 1)) continue;  // a 1-wide level has no second column
            const uint8_t* p = &above[(size_t(sy) * w + sx) * 4];
            sum += glm::vec4(decode[p[0]], decode[p[1]], decode[p[2]], float(p[3]) / 255.0f);
            n += 1.0f;
          }
        glm::vec4 mean = sum / n;
        uint8_t* q = &next[(size_t(y) * nw + x) * 4];
        for (int c = 0; c < 3; ++c)
          q[c] = srgb ? linear_to_srgb8(mean[c]) : uint8_t(std::lround(std::clamp(mean[c], 0.0f, 1.0f) * 255.0f));
        q[3] = uint8_t(std::lround(std::clamp(mean.w, 0.0f, 1.0f) * 255.0f));
      }
    levels.push_back(std::move(next));
    w = nw;
    h = nh;
  }
  return levels;
}

namespace {

constexpr int GLTF_NEAREST = 9728;
constexpr int GLTF_LINEAR = 9729;
constexpr int GLTF_NEAREST_MIPMAP_NEAREST = 9984;

// GPU textures by (scene texture, colour space): a texture a material reads
// both as sRGB and as linear data gets two records (their mip levels differ).
class TextureTable {
 public:
  TextureTable(const Scene& scene, ShadingData& out) : scene_(scene), out_(out) {}

  int32_t get(int32_t texture, bool srgb) {
    if (texture < 0 || size_t(texture) >= scene_.textures.size()) return -1;
    auto key = std::make_pair(texture, srgb);
    if (auto it = index_.find(key); it != index_.end()) return it->second;
    const Texture& t = scene_.textures[size_t(texture)];
    CHECK(t.width > 0 && t.height > 0 && t.rgba8.size() == size_t(t.width) * t.height * 4);
    std::vector<std::vector<uint8_t>> levels = make_mip_levels(t.rgba8, t.width, t.height, srgb);
    // A minification filter without a mipmap mode (NEAREST, LINEAR) reads
    // level 0 only, as glTF (and OpenGL) define it.
    if (t.min_filter == GLTF_NEAREST || t.min_filter == GLTF_LINEAR) levels.resize(1);
    uint64_t texels = 0;
    for (const auto& l : levels) texels += l.size() / 4;
    if (out_.texels.size() + texels > UINT32_MAX)
      throw Error(scene_.source + ": its textures need more than 2^32 texels with their mip levels");
    gpu::GpuTexture record{};
    record.first_texel = uint32_t(out_.texels.size());
    record.width = t.width;
    record.height = t.height;
    record.wrap = uint32_t(t.wrap_s) | uint32_t(t.wrap_t) << 16;
    record.levels = uint32_t(levels.size());
    bool nearest = t.mag_filter == GLTF_NEAREST && (t.min_filter == GLTF_NEAREST ||
                                                    t.min_filter == GLTF_NEAREST_MIPMAP_NEAREST || t.min_filter < 0);
    record.flags = (srgb ? gpu::TEXTURE_SRGB : 0u) | (nearest ? gpu::TEXTURE_NEAREST : 0u);
    for (const auto& l : levels)
      for (size_t i = 0; i < l.size(); i += 4) out_.texels.push_back(pack_rgba8(&l[i]));
    out_.textures.push_back(record);
    return index_[key] = int32_t(out_.textures.size() - 1);
  }

 private:
  const Scene& scene_;
  ShadingData& out_;
  std::map<std::pair<int32_t, bool>, int32_t> index_;
};

gpu::GpuTextureRef texture_ref(const TextureRef& r, bool srgb, bool have_texcoords, TextureTable& table) {
  gpu::GpuTextureRef g{};
  g.transform = glm::vec4(r.transform[0], r.transform[1]);
  g.offset = r.transform[2];
  g.texture = have_texcoords ? table.get(r.texture, srgb) : -1;
  g.texcoord = r.texcoord;
  return g;
}

template <typename T>
std::vector<glm::vec4> as_vec4(const std::vector<T>& v, float w) {
  std::vector<glm::vec4> out;
  out.reserve(v.size());
  for (const T& x : v) {
    if constexpr (std::is_same_v<T, glm::vec3>) out.push_back(glm::vec4(x, w));
    else out.push_back(glm::vec4(x));
  }
  return out;
}

}  // namespace

ShadingData make_shading_data(const Scene& scene, const RenderSettings& settings, bool two_levels) {
  ShadingData out;
  out.lighting = make_lighting_data(scene, settings, two_levels);
  out.features |= out.lighting.info.features;
  if (two_levels) out.features |= gpu::RENDER_FEATURE_INSTANCES;
  // The per-triangle arrays: the scene's, or its meshes' (by attribute id).
  CHECK_MSG(!two_levels || scene.instances, "two-level shading without the scene's instances");
  const MeshAttributes* meshes = two_levels ? &scene.instances->attributes : nullptr;
  const struct {
    const std::vector<glm::vec3>& normals;
    const std::vector<glm::vec4>& tangents;
    const std::vector<glm::vec2>&texcoords, &texcoords1;
    const std::vector<glm::vec4>& colors;
  } a{meshes ? meshes->normals : scene.normals,      meshes ? meshes->tangents : scene.tangents,
      meshes ? meshes->texcoords : scene.texcoords,  meshes ? meshes->texcoords1 : scene.texcoords1,
      meshes ? meshes->colors : scene.colors};
  const size_t corners = 3 * (meshes ? meshes->material_ids.size() : scene.material_ids.size());
  if (meshes) {
    size_t triangles = 0;
    for (const auto& mesh : scene.instances->meshes) triangles += mesh.size() / 3;
    CHECK_MSG(meshes->material_ids.size() == triangles, "two-level shading: the meshes' attributes are not theirs");
  }
  TextureTable table(scene, out);
  const bool uv = !a.texcoords.empty() || !a.texcoords1.empty();
  bool normal_maps = false, alpha = false, emission = false;
  for (const Material& m : scene.materials) {
    gpu::GpuMaterial g{};
    g.base_color = m.base_color;
    g.emissive = glm::vec4(m.emissive, m.alpha_cutoff);
    g.factors = glm::vec4(m.metallic, m.roughness, m.normal_scale, m.occlusion_strength);
    g.alpha_mode = uint32_t(m.alpha_mode);
    g.double_sided = m.double_sided ? 1u : 0u;
    g.base_color_texture = texture_ref(m.base_color_texture, true, uv, table);
    g.metallic_roughness_texture = texture_ref(m.metallic_roughness_texture, false, uv, table);
    g.normal_texture = texture_ref(m.normal_texture, false, uv && !a.tangents.empty(), table);
    g.occlusion_texture = texture_ref(m.occlusion_texture, false, uv, table);
    g.emissive_texture = texture_ref(m.emissive_texture, true, uv, table);
    normal_maps = normal_maps || g.normal_texture.texture >= 0;
    alpha = alpha || m.alpha_mode != AlphaMode::Opaque;
    emission = emission || m.emissive != glm::vec3(0.0f);
    out.materials.push_back(g);
  }
  if (out.materials.empty()) out.materials.push_back(gpu::GpuMaterial{glm::vec4(1.0f), glm::vec4(0, 0, 0, 0.5f),
                                                                       glm::vec4(1.0f), 0, 0, 0, 0});
  if (!a.normals.empty()) {
    out.features |= gpu::RENDER_FEATURE_NORMALS;
    out.normals = as_vec4(a.normals, 0.0f);
  }
  if (!out.textures.empty()) {
    out.features |= gpu::RENDER_FEATURE_TEXTURES;
    out.texcoords.resize(corners, glm::vec4(0.0f));
    for (size_t i = 0; i < corners; ++i) {
      if (!a.texcoords.empty()) out.texcoords[i].x = a.texcoords[i].x, out.texcoords[i].y = a.texcoords[i].y;
      if (!a.texcoords1.empty()) out.texcoords[i].z = a.texcoords1[i].x, out.texcoords[i].w = a.texcoords1[i].y;
    }
  }
  if (normal_maps) {
    out.features |= gpu::RENDER_FEATURE_NORMAL_MAPS;
    out.tangents = a.tangents;
  }
  if (!a.colors.empty()) {
    out.features |= gpu::RENDER_FEATURE_COLORS;
    out.colors = a.colors;
  }
  if (alpha) out.features |= gpu::RENDER_FEATURE_ALPHA;
  if (emission) out.features |= gpu::RENDER_FEATURE_EMISSION;
  CHECK(out.normals.empty() || out.normals.size() == corners);
  CHECK(out.tangents.empty() || out.tangents.size() == corners);
  CHECK(out.colors.empty() || out.colors.size() == corners);
  return out;
}

}  // namespace vkrt
