#include "gpu/build_bvh.hpp"

#include <chrono>

#include "check.hpp"

namespace vkrt {
namespace {

struct BuilderName {
  BuilderKind kind;
  const char* name;
};

constexpr BuilderName BUILDER_NAMES[] = {
    {BuilderKind::SahSweep, "sah"},
    {BuilderKind::MedianObject, "median-object"},
    {BuilderKind::MedianSpatial, "median-spatial"},
};

CpuBuilder cpu_builder(BuilderKind kind) {
  switch (kind) {
    case BuilderKind::SahSweep: return CpuBuilder::SahSweep;
    case BuilderKind::MedianObject: return CpuBuilder::MedianObject;
    case BuilderKind::MedianSpatial: return CpuBuilder::MedianSpatial;
    default: CHECK_MSG(false, "not a CPU builder");
  }
}

}  // namespace

BuilderKind parse_builder(const std::string& name) {
  std::string known;
  for (const auto& b : BUILDER_NAMES) {
    if (name == b.name) return b.kind;
    known += std::string(known.empty() ? "" : ", ") + b.name;
  }
  throw Error("unknown builder '" + name + "' (known: " + known + ")");
}

std::string builder_name(BuilderKind kind) {
  for (const auto& b : BUILDER_NAMES)
    if (b.kind == kind) return b.name;
  return "?";
}

std::vector<BuilderKind> all_builders() {
  std::vector<BuilderKind> out;
  for (const auto& b : BUILDER_NAMES) out.push_back(b.kind);
  return out;
}

bool is_gpu_builder(BuilderKind kind) { return kind == BuilderKind::Lbvh30 || kind == BuilderKind::Lbvh63; }

BuiltBvh build_bvh(Context& context, const Scene& scene, BuilderKind kind) {
  BuiltBvh out;
  if (is_gpu_builder(kind)) throw Error("builder '" + builder_name(kind) + "' is not available yet");
  auto start = std::chrono::steady_clock::now();
  BuildInput input = make_build_input(scene.positions);
  Bvh bvh = build_cpu_bvh(input, cpu_builder(kind));
  out.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.gpu = upload_bvh(context, scene.positions, bvh);
  out.host = std::move(bvh);
  return out;
}

}  // namespace vkrt
