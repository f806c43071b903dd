// Materials: glTF 2.0 §3.9 "Materials" (metallic-roughness, additional
// textures, alpha coverage, double sided), the property ranges of
// material.schema.json, KHR_texture_transform on every textureInfo and
// KHR_materials_emissive_strength.
#include <map>

#include "scene/gltf_textures.hpp"
#include "scene/gltf_values.hpp"

namespace vkrt::gltf {
namespace {

// KHR_texture_transform: uv' = T * R * S * (u, v, 1). The rotation turns
// the UVs counter-clockwise in glTF's UV space (v down): R = [c s; -s c] as
// rows, i.e. u' = c u + s v, v' = -s u + c v. The extension's GLSL listing
// has the transpose, a known erratum (KhronosGroup/glTF#1563); its JSON
// example (offset [0, 1], rotation pi/2, scale 0.5: the lower left quadrant)
// and the implementations (Babylon.js, Blender, the Sample Viewer) agree on
// this one.
glm::mat3x2 uv_transform(const std::array<double, 2>& offset, double rotation,
                         const std::array<double, 2>& scale) {
  const double c = std::cos(rotation), s = std::sin(rotation);
  return glm::mat3x2(glm::vec2(float(c * scale[0]), float(-s * scale[0])),
                     glm::vec2(float(s * scale[1]), float(c * scale[1])),
                     glm::vec2(float(offset[0]), float(offset[1])));
}

// What every texture slot shares: the material, its table (null for a
// material no drawn primitive uses: its textures stay undecoded) and the
// scene's warnings.
struct Slots {
  const Source& src;
  TextureTable* table;
  Scene& scene;
  std::string material;  // "material 2 'visor'"
};

// A textureInfo (§3.9.2, textureInfo.schema.json): the texture, its set
// (texCoord, or KHR_texture_transform's override) and its transform. Sets
// other than 0 and 1 are not read: a warning, and the texture is not used.
TextureRef texture_ref(const Slots& s, const char* slot, int index, int texcoord,
                       const tinygltf::ExtensionMap& extensions) {
  TextureRef ref;
  if (index < 0) return ref;
  const std::string what = s.material + " " + slot;
  if (const tinygltf::Value* t = extension(extensions, "KHR_texture_transform")) {
    const std::string where = what + " KHR_texture_transform";
    std::array<double, 2> offset{0.0, 0.0}, scale{1.0, 1.0};
    double rotation = 0.0;
    if (const auto* v = member(*t, "offset")) offset = numbers<2>(s.src, where, "offset", *v);
    if (const auto* v = member(*t, "rotation")) rotation = number(s.src, where, "rotation", *v);
    if (const auto* v = member(*t, "scale")) scale = numbers<2>(s.src, where, "scale", *v);
    if (const auto* v = member(*t, "texCoord")) texcoord = integer(s.src, where, "texCoord", *v);
    ref.transform = uv_transform(offset, rotation, scale);
  }
  if (texcoord < 0) s.src.fail(what + " has texCoord " + std::to_string(texcoord) + ", below 0");
  if (texcoord > 1) {
    s.scene.warnings.push_back(what + " reads TEXCOORD_" + std::to_string(texcoord) +
                               ", but vkrt reads sets 0 and 1 only: the texture is not used");
    return ref;
  }
  ref.texcoord = uint32_t(texcoord);
  if (s.table != nullptr) {
    ref.texture = s.table->get(index, what);
  } else if (size_t(index) >= s.src.model.textures.size()) {
    s.src.fail(what + " refers to missing texture " + std::to_string(index) + ": the file has " +
               std::to_string(s.src.model.textures.size()) + " textures");
  }
  return ref;
}

AlphaMode alpha_mode(const Source& src, const std::string& what, const std::string& mode) {
  if (mode == "OPAQUE") return AlphaMode::Opaque;
  if (mode == "MASK") return AlphaMode::Mask;
  if (mode == "BLEND") return AlphaMode::Blend;
  src.fail(what + " has alphaMode '" + mode + "', expected OPAQUE, MASK or BLEND");
}

Material read_material(const Slots& s, const tinygltf::Material& gm) {
  const Source& src = s.src;
  const std::string& what = s.material;
  const auto& pbr = gm.pbrMetallicRoughness;
  Material m;
  m.name = gm.name;
  const auto& f = pbr.baseColorFactor;
  if (f.size() != 4)
    src.fail(what + " has a baseColorFactor of " + std::to_string(f.size()) + " numbers, expected 4");
  for (size_t c = 0; c < 4; ++c) check_range(src, what, "baseColorFactor[" + std::to_string(c) + "]", f[c], 0.0, 1.0);
  m.base_color = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
  check_range(src, what, "metallicFactor", pbr.metallicFactor, 0.0, 1.0);
  check_range(src, what, "roughnessFactor", pbr.roughnessFactor, 0.0, 1.0);
  m.metallic = float(pbr.metallicFactor);
  m.roughness = float(pbr.roughnessFactor);
  const auto& e = gm.emissiveFactor;
  if (e.size() != 3)
    src.fail(what + " has an emissiveFactor of " + std::to_string(e.size()) + " numbers, expected 3");
  for (size_t c = 0; c < 3; ++c) check_range(src, what, "emissiveFactor[" + std::to_string(c) + "]", e[c], 0.0, 1.0);
  double strength = 1.0;  // KHR_materials_emissive_strength
  if (const tinygltf::Value* x = extension(gm.extensions, "KHR_materials_emissive_strength"))
    if (const auto* v = member(*x, "emissiveStrength")) {
      strength = number(src, what, "emissiveStrength", *v);
      check_at_least(src, what, "KHR_materials_emissive_strength emissiveStrength", strength, 0.0);
    }
  m.emissive = glm::vec3(float(e[0] * strength), float(e[1] * strength), float(e[2] * strength));
  m.alpha_mode = alpha_mode(src, what, gm.alphaMode);
  check_at_least(src, what, "alphaCutoff", gm.alphaCutoff, 0.0);
  m.alpha_cutoff = float(gm.alphaCutoff);
  m.double_sided = gm.doubleSided;
  m.normal_scale = float(gm.normalTexture.scale);
  check_range(src, what, "occlusionTexture.strength", gm.occlusionTexture.strength, 0.0, 1.0);
  m.occlusion_strength = float(gm.occlusionTexture.strength);
  const auto& bc = pbr.baseColorTexture;
  m.base_color_texture = texture_ref(s, "base colour texture", bc.index, bc.texCoord, bc.extensions);
  const auto& mr = pbr.metallicRoughnessTexture;
  m.metallic_roughness_texture = texture_ref(s, "metallic-roughness texture", mr.index, mr.texCoord, mr.extensions);
  const auto& nt = gm.normalTexture;
  m.normal_texture = texture_ref(s, "normal texture", nt.index, nt.texCoord, nt.extensions);
  const auto& ot = gm.occlusionTexture;
  m.occlusion_texture = texture_ref(s, "occlusion texture", ot.index, ot.texCoord, ot.extensions);
  const auto& et = gm.emissiveTexture;
  m.emissive_texture = texture_ref(s, "emissive texture", et.index, et.texCoord, et.extensions);
  return m;
}

}  // namespace

void load_materials(const Source& src, const std::vector<bool>& used, Scene& scene) {
  TextureTable textures(src, scene);
  std::map<std::string, int> unapplied;  // material extension -> drawn materials using it
  const auto& materials = src.model.materials;
  for (size_t i = 0; i < materials.size(); ++i) {
    const bool drawn = i < used.size() && used[i];
    const Slots slots{src, drawn ? &textures : nullptr, scene, material_label(src.model, int(i))};
    scene.materials.push_back(read_material(slots, materials[i]));
    if (drawn)
      for (const auto& [name, value] : materials[i].extensions)
        if (name != "KHR_materials_emissive_strength") ++unapplied[name];
  }
  textures.finish();
  for (const auto& [name, count] : unapplied)
    scene.ignored_features.push_back(name + " on " + std::to_string(count) +
                                     (count == 1 ? " material" : " materials") +
                                     ": not applied (drawn with the metallic-roughness parameters)");
}

}  // namespace vkrt::gltf
