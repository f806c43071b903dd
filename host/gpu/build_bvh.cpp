#include "gpu/build_bvh.hpp"

#include "gpu/kernel_cache.hpp"

#include <chrono>
#include <optional>

#include "check.hpp"
#include "vk/vk_check.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/wide_encode_pass.hpp"
#include "util/nearest_name.hpp"

namespace vkrt {
namespace {

constexpr BuilderInfo REGISTRY[] = {
    // GPU LBVH, 30-bit Morton codes, hierarchy and boxes in one pass (Apetrei 2014).
    {BuilderKind::Lbvh30, "lbvh", true, 30, LbvhHierarchy::SinglePass},
    // The same with 63-bit codes.
    {BuilderKind::Lbvh63, "lbvh63", true, 63, LbvhHierarchy::SinglePass},
    // Karras 2012's hierarchy, then a bottom-up box pass: the same tree as lbvh.
    {BuilderKind::LbvhKarras, "lbvh-karras", true, 30, LbvhHierarchy::Karras},
    // H-PLOC (Benthin et al. 2024): the LBVH walk with PLOC merges of
    // 32-cluster windows, then leaves of up to 8 triangles where the SAH says so.
    {BuilderKind::Hploc, "hploc", true, 30, LbvhHierarchy::Hploc, 8},
    // CPU builders: the full-sweep SAH (the reference), binned SAH on 2
    // threads, object and spatial medians of the longest axis.
    {BuilderKind::SahSweep, "sah-sweep", false, 0, {}, 1, CpuBuilder::SahSweep},
    {BuilderKind::SahBinned, "sah-binned", false, 0, {}, 1, CpuBuilder::SahBinned},
    {BuilderKind::MedianObject, "median-object", false, 0, {}, 1, CpuBuilder::MedianObject},
    {BuilderKind::MedianSpatial, "median-spatial", false, 0, {}, 1, CpuBuilder::MedianSpatial},
};

}  // namespace

std::span<const BuilderInfo> builder_registry() { return REGISTRY; }

const BuilderInfo& builder_info(BuilderKind kind) {
  for (const BuilderInfo& b : REGISTRY)
    if (b.kind == kind) return b;
  CHECK_MSG(false, "a BuilderKind without a registry entry");
  return REGISTRY[0];
}

CpuBuilder cpu_builder(BuilderKind kind) {
  const BuilderInfo& b = builder_info(kind);
  CHECK_MSG(!b.gpu, "not a CPU builder");
  return b.cpu;
}

BuilderKind parse_builder(const std::string& name) {
  if (name == "sah") return BuilderKind::SahSweep;  // the name before sah-binned existed
  for (const BuilderInfo& b : REGISTRY)
    if (name == b.name) return b.kind;
  std::vector<std::string> names;
  for (const BuilderInfo& b : REGISTRY) names.push_back(b.name);
  throw Error(unknown_name_message("builder", name, names));
}

std::string builder_name(BuilderKind kind) { return builder_info(kind).name; }

std::vector<BuilderKind> all_builders() {
  std::vector<BuilderKind> out;
  for (const BuilderInfo& b : REGISTRY) out.push_back(b.kind);
  return out;
}

std::string all_builder_names() {
  std::string out;
  for (const BuilderInfo& b : REGISTRY) out += std::string(out.empty() ? "" : ",") + b.name;
  return out;
}

bool is_gpu_builder(BuilderKind kind) { return builder_info(kind).gpu; }

// Refused before any GPU work when it cannot fit: the build's buffers and its input.
static void check_gpu_build_fits(Context& context, const LbvhBuilder& lbvh, uint32_t n, const BuilderInfo& info,
                          uint32_t max_leaf, const std::string& source) {
  const uint64_t needed =
      lbvh.device_bytes(n, info.morton_bits, info.hierarchy, max_leaf) + uint64_t(n) * sizeof(gpu::GpuTriangle);
  const uint64_t available = device_memory_budget(context);
  if (needed > available)
    throw Error(source + ": the " + info.name + " build of " + std::to_string(n) + " triangles needs " +
                std::to_string(needed >> 20) + " MiB of device memory; " + context.info().name + " has " +
                std::to_string(available >> 20) + " MiB" +
                (available < context.info().device_local_bytes ? " (VKRT_DEVICE_MEMORY_BUDGET)" : ""));
}

// A tree kept for refits keeps one triangle per leaf (the refit is the
// box pass of such trees).
static uint32_t max_leaf_of(const BuilderInfo& info, bool keep_refit_topology) {
  return keep_refit_topology ? 1 : info.max_leaf_size;
}

BuiltBvh build_gpu_bvh(Context& context, const Buffer& input, uint32_t n, BuilderKind kind, const std::string& source,
                       LbvhBuilder* lbvh, bool keep_refit_topology) {
  BuiltBvh out;
  const BuilderInfo& info = builder_info(kind);
  CHECK_MSG(info.gpu, "build_gpu_bvh: a GPU builder");
  if (!lbvh) lbvh = &context.per_context<LbvhBuilder>();
  const uint32_t max_leaf = max_leaf_of(info, keep_refit_topology);
  check_gpu_build_fits(context, *lbvh, n, info, max_leaf, source);
  // Lavapipe compiles each pass at its first dispatch, one after another:
  // compiled ahead here, in parallel (nothing once Mesa's cache has them).
  warm_up_pipelines(context, lbvh->pipelines(info.morton_bits, info.hierarchy, max_leaf));
  LbvhTiming timing;
  LbvhBuffers buffers =
      lbvh->build(input, n, info.morton_bits, info.hierarchy, &timing, LbvhStage::Complete, max_leaf);
  out.gpu = std::move(buffers.bvh);
  out.host_ms = timing.host_ms;
  out.gpu_ms = timing.gpu_ms;
  out.passes = std::move(timing.passes);
  if (keep_refit_topology)
    out.refit_topology =
        RefitTopology{std::move(buffers.values), std::move(buffers.parents), std::move(buffers.counters)};
  return out;
}

BuiltBvh build_bvh(Context& context, const Scene& scene, BuilderKind kind, LbvhBuilder* lbvh,
                   bool keep_refit_topology) {
  BuiltBvh out;
  const BuilderInfo& info = builder_info(kind);
  if (info.gpu) {
    if (!lbvh) lbvh = &context.per_context<LbvhBuilder>();
    check_gpu_build_fits(context, *lbvh, scene.triangle_count(), info, max_leaf_of(info, keep_refit_topology),
                         scene.source);  // before the upload
    Buffer input = upload_lbvh_input(context, scene.positions);
    return build_gpu_bvh(context, input, scene.triangle_count(), kind, scene.source, lbvh, keep_refit_topology);
  }
  auto start = std::chrono::steady_clock::now();
  BuildInput input = make_build_input(scene.positions);
  Bvh bvh = build_cpu_bvh(input, info.cpu);
  out.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.gpu = upload_bvh(context, scene.positions, bvh);
  out.host = std::move(bvh);
  return out;
}

WideBvh wide_bvh_of(Context& context, const Scene& scene, const BuiltBvh& built, Accel layout) {
  CHECK_MSG(built.gpu.accel == Accel::Bvh2 && layout != Accel::Bvh2, "wide_bvh_of: binary to wide only");
  std::optional<Bvh> downloaded;
  const Bvh& binary = built.host ? *built.host : downloaded.emplace(download_bvh(context, built.gpu));
  return encode_wide_bvh(binary, scene.positions, bvh_width(layout));
}

void encode_layout(Context& context, const Scene& scene, BuiltBvh& built, Accel layout, WideEncodePass* pass) {
  if (layout == built.gpu.accel) return;
  CHECK_MSG(built.gpu.accel == Accel::Bvh2, "encode_layout: the BVH is already wide");
  if (layout == Accel::Bvh2) return;
  auto start = std::chrono::steady_clock::now();
  if (!built.host) {  // a GPU builder's: encode on the device
    if (!pass) pass = &context.per_context<WideEncodePass>();
    try {
      WideEncodeResult r = pass->encode(built.gpu, bvh_width(layout));
      built.gpu = std::move(r.gpu);
      built.wide_depth = r.depth;
      built.encoder = "gpu";
      built.encode_ms = r.host_ms;
      return;
    } catch (const DeviceFault&) {  // the device, not this step: the command ends (exit 4 or 6)
      throw;
    } catch (const Error&) {
      // a tree the GPU encoder does not take (leaves to cut or group): on the host
    }
  }
  built.wide = wide_bvh_of(context, scene, built, layout);
  built.gpu = upload_wide_bvh(context, scene.positions, *built.wide);
  built.wide_depth = built.wide->max_depth;
  built.encoder = "host";
  built.encode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

uint64_t layout_bytes(const GpuAccel& bvh) {
  const uint64_t node_bytes = bvh.accel == Accel::Bvh2 ? sizeof(BvhNode) : 4ull * wide_node_words(bvh_width(bvh.accel));
  return uint64_t(bvh.node_count) * node_bytes + 4ull * bvh.triangle_count;
}

}  // namespace vkrt
