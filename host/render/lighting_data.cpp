#include "render/lighting_data.hpp"

#include <cmath>

#include "check.hpp"
#include "scene/instances.hpp"

namespace vkrt {

namespace {

gpu::GpuLight gpu_light(const Light& l) {
  gpu::GpuLight g{};
  g.position = glm::vec4(l.position, l.range);
  g.direction = glm::vec4(glm::normalize(l.direction), 0.0f);
  g.intensity = glm::vec4(l.colour * l.intensity, 0.0f);
  g.type = uint32_t(l.type);
  if (l.type == Light::Type::Spot) {
    glm::vec2 so = gpu::spot_scale_offset(l.inner_cone, l.outer_cone);
    g.direction.w = so.x;
    g.intensity.w = so.y;
  }
  return g;
}

std::string plural(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string describe(const LightingData& d, const RenderSettings& settings) {
  const LightingOptions& o = settings.lighting;
  if (d.info.default_light) {
    std::string s = d.emitters.empty() ? "no light in the file: lit by the default light (a directional light"
                                       : "no light in the file but textured emission (" +
                                             plural(d.emitters.size(), "emissive triangle") +
                                             ", glowing and sampled): lit by the default light (a directional light";
    s += settings.light.ambient > 0.0f ? " and a constant sky)" : ")";
    if (settings.ao_samples > 0) s += ", " + plural(settings.ao_samples, "AO ray") + " per sample";
    return s;
  }
  std::vector<std::string> parts;
  if (!d.lights.empty()) parts.push_back(plural(d.lights.size(), "punctual light"));
  if (!d.emitters.empty()) parts.push_back(plural(d.emitters.size(), "emissive triangle"));
  if (!o.environment.empty()) parts.push_back("the environment " + o.environment);
  else if (o.sky.x >= 0.0f) parts.push_back("a constant sky");
  if (parts.empty()) return "lit by nothing: the file's lights give no light and the default light is off";
  std::string s = "lit by ";
  for (size_t i = 0; i < parts.size(); ++i) s += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  if (settings.ao_samples > 0) s += " (--ao is the default light's and traces nothing here)";
  return s;
}

}  // namespace

LightingData make_lighting_data(const Scene& scene, const RenderSettings& settings, bool two_levels) {
  LightingData out;
  LightingInfo& info = out.info;
  for (const Light& l : scene.lights) out.lights.push_back(gpu_light(l));
  info.light_count = uint32_t(out.lights.size());
  if (!out.lights.empty()) info.features |= gpu::RENDER_FEATURE_PUNCTUAL;

  // Emissive triangles, with power area x luminance of the emissive factor.
  std::vector<float> powers;
  bool light_panels = false;  // an emitter whose material has no emissive texture
  auto add = [&](uint32_t material, const glm::vec3* v, uint32_t id, bool mirrored) {
    const Material& m = scene.materials[material];
    float lum = gpu::luminance(m.emissive);
    if (!(lum > 0.0f)) return;
    float area = gpu::triangle_area(v[0], v[1], v[2]);
    if (!(area > 0.0f)) return;  // no light from it, and it does not count as a light panel
    light_panels |= !m.emissive_texture.used();
    out.emitters.push_back({glm::vec4(v[0], glm::uintBitsToFloat(id)), glm::vec4(v[1], mirrored ? 1.0f : 0.0f),
                            glm::vec4(v[2], 0.0f)});
    powers.push_back(area * lum);
  };
  if (two_levels) {
    CHECK_MSG(scene.instances, "two-level shading without the scene's instances");
    const InstancedGeometry& g = *scene.instances;
    const std::vector<uint32_t> first = g.mesh_first_prims();
    CHECK_MSG(g.meshes.empty() || g.attributes.material_ids.size() ==
                                      size_t(first.back()) + g.meshes.back().size() / 3,
              "two-level lighting: the meshes' attributes are not theirs");
    std::vector<bool> emits(g.meshes.size(), false);  // whose instances to visit
    for (size_t mesh = 0; mesh < g.meshes.size(); ++mesh)
      for (size_t t = 0; t < g.meshes[mesh].size() / 3 && !emits[mesh]; ++t)
        emits[mesh] = gpu::luminance(scene.materials[g.attributes.material_ids[first[mesh] + t]].emissive) > 0.0f;
    for (const MeshInstance& in : g.instances) {
      if (!emits[in.mesh]) continue;
      const std::vector<glm::vec3>& mesh = g.meshes[in.mesh];
      const bool flip = mirrors(in.object_to_world);  // the flattened triangle's winding (instances.hpp)
      for (size_t t = 0; t < mesh.size() / 3; ++t) {
        const glm::vec3 v[3] = {to_world(in.object_to_world, mesh[3 * t]),
                                to_world(in.object_to_world, mesh[3 * t + (flip ? 2 : 1)]),
                                to_world(in.object_to_world, mesh[3 * t + (flip ? 1 : 2)])};
        const uint32_t id = first[in.mesh] + uint32_t(t);
        add(g.attributes.material_ids[id], v, id, flip);
      }
    }
  } else {
    for (uint32_t prim = 0; prim < scene.triangle_count(); ++prim)
      add(scene.material_ids[prim], &scene.positions[3 * size_t(prim)], prim, false);
  }
  out.distribution = make_light_distribution(powers);
  info.emitters = out.distribution.info();
  if (!out.emitters.empty()) info.features |= gpu::RENDER_FEATURE_AREA_LIGHTS;

  const LightingOptions& o = settings.lighting;
  const bool sky = o.sky.x >= 0.0f && o.sky.y >= 0.0f && o.sky.z >= 0.0f;
  // The default light stays unless the file brings its own: a punctual
  // light, or an emitter whose emission is uniform (a light panel, like the
  // Cornell box's ceiling). Textured emission (a helmet's glowing visor, a
  // screen, a decal) glows and is sampled as light, but does not by itself
  // light a scene, so such files keep the default light beside it.
  info.default_light = out.lights.empty() && !light_panels && o.environment.empty() && !sky;
  if (!o.environment.empty()) {
    out.environment = load_environment(o.environment);
    info.env_visible = true;
    info.env_scale = glm::vec3(o.env_strength);
  } else if (sky) {
    out.environment = make_environment(constant_sky(o.sky), "--sky");
    info.env_visible = true;
    info.env_scale = glm::vec3(o.env_strength);
  } else if (info.default_light) {
    // The default light's sky: real light for the path tracer; the direct
    // integrator shades it as an ambient term instead (wf_shade.comp).
    out.environment = make_environment(constant_sky(glm::vec3(settings.light.ambient)), "the default sky");
  } else {
    out.environment = make_environment(constant_sky(glm::vec3(0.0f)), "no environment");
  }
  if (info.default_light) info.features |= gpu::RENDER_FEATURE_DEFAULT_LIGHT;
  info.environment = out.environment.info;
  if (info.environment.power > 0.0f) info.features |= gpu::RENDER_FEATURE_ENVIRONMENT;
  info.summary = describe(out, settings);
  return out;
}

}  // namespace vkrt
