#include "render/render_settings.hpp"

#include "check.hpp"
#include "util/nearest_name.hpp"

namespace vkrt {

namespace {

// Every enumeration the settings name, as one table each: the id is the
// index of its name (the GPU constants are 0, 1, ... in this order).
constexpr const char* SAMPLER_NAMES[] = {"random", "stratified", "r2", "sobol"};
constexpr const char* FILTER_NAMES[] = {"box", "tent", "gaussian"};
constexpr const char* INTEGRATOR_NAMES[] = {"direct", "path"};
constexpr const char* VIEW_MODE_NAMES[] = {"shaded",     "base-colour",    "normals",  "primitive",
                                           "depth",      "heat-nodes",     "heat-triangles", "bvh-depth"};
static_assert(gpu::SAMPLER_RANDOM == 0 && gpu::SAMPLER_STRATIFIED == 1 && gpu::SAMPLER_R2 == 2 &&
              gpu::SAMPLER_SOBOL == 3 && std::size(SAMPLER_NAMES) == 4);
static_assert(gpu::FILTER_BOX == 0 && gpu::FILTER_TENT == 1 && gpu::FILTER_GAUSSIAN == 2 && std::size(FILTER_NAMES) == 3);
static_assert(gpu::INTEGRATOR_DIRECT == 0 && gpu::INTEGRATOR_PATH == 1 && std::size(INTEGRATOR_NAMES) == 2);
static_assert(std::size(VIEW_MODE_NAMES) == gpu::VIEW_MODE_COUNT && gpu::VIEW_BVH_DEPTH == 7);

template <size_t N>
std::string joined(const char* const (&names)[N]) {
  std::string out;
  for (const char* name : names) out += std::string(out.empty() ? "" : ", ") + name;
  return out;
}

// `name`'s id; throws "unknown WHAT 'name' (did you mean …? known: the names)".
template <size_t N>
uint32_t parse_name(const char* const (&names)[N], const char* what, const std::string& name) {
  for (uint32_t i = 0; i < N; ++i)
    if (name == names[i]) return i;
  throw Error(unknown_name_message(what, name, std::vector<std::string>(std::begin(names), std::end(names))));
}

template <size_t N>
std::string name_of(const char* const (&names)[N], const char* what, uint32_t id) {
  if (id >= N) throw Error("no " + std::string(what) + " has id " + std::to_string(id) + " (" + joined(names) + ")");
  return names[id];
}

}  // namespace

uint32_t parse_sampler(const std::string& name) { return parse_name(SAMPLER_NAMES, "sampler", name); }
std::string sampler_name(uint32_t sampler) { return name_of(SAMPLER_NAMES, "sampler", sampler); }
uint32_t parse_filter(const std::string& name) { return parse_name(FILTER_NAMES, "filter", name); }
std::string filter_name(uint32_t filter) { return name_of(FILTER_NAMES, "filter", filter); }
uint32_t parse_integrator(const std::string& name) { return parse_name(INTEGRATOR_NAMES, "integrator", name); }
std::string integrator_name(uint32_t integrator) { return name_of(INTEGRATOR_NAMES, "integrator", integrator); }
uint32_t parse_view_mode(const std::string& name) { return parse_name(VIEW_MODE_NAMES, "view mode", name); }
std::string view_mode_name(uint32_t mode) { return name_of(VIEW_MODE_NAMES, "view mode", mode); }
std::string all_view_mode_names() { return joined(VIEW_MODE_NAMES); }

}  // namespace vkrt
