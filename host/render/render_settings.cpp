#include "render/render_settings.hpp"

#include "check.hpp"

namespace vkrt {

uint32_t parse_sampler(const std::string& name) {
  if (name == "random") return gpu::SAMPLER_RANDOM;
  if (name == "stratified") return gpu::SAMPLER_STRATIFIED;
  if (name == "r2") return gpu::SAMPLER_R2;
  if (name == "sobol") return gpu::SAMPLER_SOBOL;
  throw Error("unknown sampler '" + name + "' (random, stratified, r2, sobol)");
}

std::string sampler_name(uint32_t sampler) {
  switch (sampler) {
    case gpu::SAMPLER_RANDOM: return "random";
    case gpu::SAMPLER_STRATIFIED: return "stratified";
    case gpu::SAMPLER_R2: return "r2";
    case gpu::SAMPLER_SOBOL: return "sobol";
  }
  throw Error("sampler id " + std::to_string(sampler) + " is not a sampler");
}

uint32_t parse_filter(const std::string& name) {
  if (name == "box") return gpu::FILTER_BOX;
  if (name == "tent") return gpu::FILTER_TENT;
  if (name == "gaussian") return gpu::FILTER_GAUSSIAN;
  throw Error("unknown filter '" + name + "' (box, tent, gaussian)");
}

std::string filter_name(uint32_t filter) {
  switch (filter) {
    case gpu::FILTER_BOX: return "box";
    case gpu::FILTER_TENT: return "tent";
    case gpu::FILTER_GAUSSIAN: return "gaussian";
  }
  throw Error("filter id " + std::to_string(filter) + " is not a filter");
}

uint32_t parse_integrator(const std::string& name) {
  if (name == "direct") return gpu::INTEGRATOR_DIRECT;
  if (name == "path") return gpu::INTEGRATOR_PATH;
  throw Error("unknown integrator '" + name + "' (direct, path)");
}

std::string integrator_name(uint32_t integrator) {
  if (integrator == gpu::INTEGRATOR_DIRECT) return "direct";
  if (integrator == gpu::INTEGRATOR_PATH) return "path";
  throw Error("integrator id " + std::to_string(integrator) + " is not an integrator");
}

namespace {
constexpr const char* VIEW_MODE_NAMES[gpu::VIEW_MODE_COUNT] = {
    "shaded", "base-colour", "normals", "primitive", "depth", "heat-nodes", "heat-triangles", "bvh-depth"};
}  // namespace

uint32_t parse_view_mode(const std::string& name) {
  for (uint32_t i = 0; i < gpu::VIEW_MODE_COUNT; ++i)
    if (name == VIEW_MODE_NAMES[i]) return i;
  throw Error("unknown view mode '" + name + "' (" + all_view_mode_names() + ")");
}

std::string view_mode_name(uint32_t mode) {
  if (mode >= gpu::VIEW_MODE_COUNT) throw Error("view mode id " + std::to_string(mode) + " is not a view mode");
  return VIEW_MODE_NAMES[mode];
}

std::string all_view_mode_names() {
  std::string out;
  for (const char* name : VIEW_MODE_NAMES) out += std::string(out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace vkrt
