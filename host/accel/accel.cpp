#include "accel/accel.hpp"

#include "check.hpp"
#include "util/nearest_name.hpp"
#include "util/split_list.hpp"

namespace vkrt {
namespace {

constexpr AccelInfo REGISTRY[] = {
    {Accel::None, "none", "no structure: every triangle tested per ray (brute force)"},
    {Accel::Grid, "grid", "regular grid, cells ~ lambda x triangles, 3D-DDA (Amanatides & Woo 1987)"},
    {Accel::Octree, "octree", "octree, cells halved while they hold more than the leaf size"},
    {Accel::KdTree, "kdtree", "SAH k-d tree (event sweep, split clipping), stack traversal"},
    {Accel::KdRopes, "kdtree-ropes", "the same k-d tree with ropes, stackless (Popov et al. 2007)"},
    {Accel::Bvh2, "bvh2", "the BVH of --builder, binary nodes (the reference layout)"},
    {Accel::Bvh4, "bvh4", "the BVH of --builder collapsed to 4-wide nodes with quantised boxes"},
    {Accel::Bvh8, "bvh8", "the BVH of --builder collapsed to 8-wide nodes with quantised boxes"},
};

std::string join(std::span<const std::string> names, const std::string& separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

}  // namespace

std::span<const AccelInfo> accel_registry() { return REGISTRY; }

std::string accel_name(Accel accel) { return REGISTRY[size_t(accel)].name; }

std::string all_accel_names(const std::string& separator) {
  std::vector<std::string> names;
  for (const AccelInfo& a : REGISTRY) names.push_back(a.name);
  return join(names, separator);
}

Accel parse_accel(const std::string& name) {
  for (const AccelInfo& a : REGISTRY)
    if (name == a.name) return a.accel;
  std::vector<std::string> names;
  for (const AccelInfo& a : REGISTRY) names.push_back(a.name);
  throw Error(unknown_name_message("structure", name, names));
}

bool is_bvh(Accel accel) { return accel == Accel::Bvh2 || accel == Accel::Bvh4 || accel == Accel::Bvh8; }

uint32_t bvh_width(Accel accel) {
  switch (accel) {
    case Accel::Bvh2: return 2;
    case Accel::Bvh4: return 4;
    case Accel::Bvh8: return 8;
    default: return 0;
  }
}

Accel bvh_of_width(uint32_t width) {
  CHECK_MSG(width == 2 || width == 4 || width == 8, "a BVH is 2, 4 or 8 wide, not " + std::to_string(width));
  return width == 2 ? Accel::Bvh2 : width == 4 ? Accel::Bvh4 : Accel::Bvh8;
}

std::vector<Accel> bvh_layouts() { return {Accel::Bvh2, Accel::Bvh4, Accel::Bvh8}; }

std::string bvh_layout_names(const std::string& separator) {
  std::vector<std::string> names;
  for (Accel a : bvh_layouts()) names.push_back(accel_name(a));
  return join(names, separator);
}

Accel parse_bvh_layout(const std::string& name) {
  for (Accel a : bvh_layouts())
    if (name == accel_name(a)) return a;
  std::vector<std::string> names;
  for (Accel a : bvh_layouts()) names.push_back(accel_name(a));
  throw Error(unknown_name_message("layout", name, names));
}

std::string all_structure_names(const std::string& separator) {
  std::vector<std::string> names;
  for (const AccelInfo& a : REGISTRY) {
    if (a.accel == Accel::Bvh2) names.push_back("bvh");
    names.push_back(a.name);
  }
  return join(names, separator);
}

Accel parse_structure(const std::string& structure, const std::optional<std::string>& layout) {
  if (structure == "bvh") return layout ? parse_bvh_layout(*layout) : DEFAULT_ACCEL;
  Accel accel;
  try {
    accel = parse_accel(structure);
  } catch (const Error&) {
    throw Error(unknown_name_message("structure", structure, split_list(all_structure_names(","))));
  }
  if (layout) {
    if (!is_bvh(accel)) throw Error("--layout applies to --structure bvh only");
    if (parse_bvh_layout(*layout) != accel)
      throw Error("--structure " + structure + " and --layout " + *layout + " disagree (--layout is an alias: use one)");
  }
  return accel;
}

}  // namespace vkrt
