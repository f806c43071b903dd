#include "accel/structure.hpp"

#include "check.hpp"
#include "util/split_list.hpp"

namespace vkrt {
namespace {

constexpr StructureInfo REGISTRY[] = {
    {StructureKind::None, "none", "no structure: every triangle tested per ray (brute force)"},
    {StructureKind::Grid, "grid", "regular grid, cells ~ lambda x triangles, 3D-DDA (Amanatides & Woo 1987)"},
    {StructureKind::Octree, "octree", "octree, cells halved while they hold more than the leaf size"},
    {StructureKind::KdTree, "kdtree", "SAH k-d tree (event sweep, split clipping), stack traversal"},
    {StructureKind::KdRopes, "kdtree-ropes", "the same k-d tree with ropes, stackless (Popov et al. 2007)"},
    {StructureKind::Bvh, "bvh", "the BVH of --builder"},
};

}  // namespace

std::span<const StructureInfo> structure_registry() { return REGISTRY; }

std::string structure_name(StructureKind kind) {
  for (const StructureInfo& s : REGISTRY)
    if (s.kind == kind) return s.name;
  CHECK_MSG(false, "a StructureKind without a registry entry");
  return "";
}

std::string all_structure_names(const std::string& separator) {
  std::string out;
  for (const StructureInfo& s : REGISTRY) out += (out.empty() ? "" : separator) + s.name;
  return out;
}

StructureKind parse_structure(const std::string& name) {
  for (const StructureInfo& s : REGISTRY)
    if (name == s.name) return s.kind;
  throw Error("unknown structure '" + name + "' (known: " + all_structure_names(", ") + ")");
}

std::vector<StructureKind> parse_structure_list(const std::string& list) {
  std::vector<StructureKind> out;
  for (const std::string& name : split_list(list)) out.push_back(parse_structure(name));
  if (out.empty()) throw Error("--structures needs at least one of " + all_structure_names());
  return out;
}

}  // namespace vkrt
