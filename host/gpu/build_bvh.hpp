// One entry point for every BVH builder: CPU builders build on the host and
// upload; GPU builders build on the device. The result is what the traversal
// reads, so every builder's BVH is traced by the same kernel.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bvh/bvh.hpp"
#include "gpu/gpu_accel.hpp"
#include "gpu/lbvh_hierarchy.hpp"
#include "gpu/refit_pass.hpp"
#include "scene/scene.hpp"

namespace vkrt {

enum class BuilderKind { Lbvh30, Lbvh63, LbvhKarras, Hploc, SahSweep, SahBinned, MedianObject, MedianSpatial };

inline constexpr BuilderKind DEFAULT_BUILDER = BuilderKind::Lbvh30;

// The one list of builders (builder_registry()): every command, the bench,
// the help texts and the tests read it, so a new builder is one entry here
// plus its implementation. build_bvh() runs an entry: a GPU entry through
// LbvhBuilder with its options, a CPU entry through build_cpu_bvh.
struct BuilderInfo {
  BuilderKind kind;
  const char* name;      // as --builder takes it
  bool gpu;              // built on the device (else on the host, then uploaded)
  // Options of a GPU entry (LbvhBuilder::build).
  uint32_t morton_bits = 0;  // 30 or 63
  LbvhHierarchy hierarchy = LbvhHierarchy::SinglePass;
  uint32_t max_leaf_size = 1;  // > 1: the GPU leaf collapse (H-PLOC), unless the tree is kept for refits
  // Option of a CPU entry (build_cpu_bvh).
  CpuBuilder cpu = CpuBuilder::SahSweep;
};
std::span<const BuilderInfo> builder_registry();
const BuilderInfo& builder_info(BuilderKind kind);

// A registry name, or "sah" (sah-sweep's name before sah-binned existed);
// throws listing the names.
BuilderKind parse_builder(const std::string& name);
std::string builder_name(BuilderKind kind);
std::vector<BuilderKind> all_builders();  // registry order
std::string all_builder_names();  // comma-separated, in all_builders() order
bool is_gpu_builder(BuilderKind kind);
CpuBuilder cpu_builder(BuilderKind kind);  // for a CPU builder (CHECK fails for a GPU one)

struct BuiltBvh {
  GpuAccel gpu;
  std::optional<Bvh> host;  // kept for CPU builders
  double host_ms = 0;       // wall time of the build (CPU build, or GPU submit to finish)
  double gpu_ms = 0;        // timestamp time of the GPU passes (GPU builders)
  std::vector<std::pair<std::string, double>> passes;  // per GPU pass, ms
  // The layout of `gpu` (encode_layout): for a wide one, its host form when
  // the host encoded it, its depth, the time to encode it, and which encoder.
  std::optional<WideBvh> wide;
  uint32_t wide_depth = 0;
  double encode_ms = 0;
  std::string encoder;  // "host" or "gpu" (wide layouts)
  // A GPU builder's parent links and leaf order, kept when build_bvh was
  // asked to (keep_refit_topology), for RefitPass.
  std::optional<RefitTopology> refit_topology;
};

class LbvhBuilder;
class WideEncodePass;
// `lbvh`: a builder whose pipelines to reuse for the GPU builders; when
// null, the Context's own (Context::per_context: its pipelines are made
// once per Context, not once per call). keep_refit_topology (GPU builders):
// keep what a refit needs (16 bytes per triangle) in `refit_topology`.
BuiltBvh build_bvh(Context& context, const Scene& scene, BuilderKind kind, LbvhBuilder* lbvh = nullptr,
                   bool keep_refit_topology = false);

// A GPU builder's binary BVH over triangles already on the device: `input`
// holds n GpuTriangles in scene order (upload_lbvh_input's form; the pose
// pass writes it). `source` names the scene in the memory error.
BuiltBvh build_gpu_bvh(Context& context, const Buffer& input, uint32_t n, BuilderKind kind, const std::string& source,
                       LbvhBuilder* lbvh = nullptr, bool keep_refit_topology = false);

// Re-encodes a built BVH in `layout` (nothing to do for bvh2), in place of
// `built.gpu`: a CPU builder's on the host (encode_wide_bvh, then upload); a
// GPU builder's on the device (WideEncodePass; `pass`, else the Context's
// own), or, where the GPU encoder refuses the tree, read back and encoded
// on the host.
void encode_layout(Context& context, const Scene& scene, BuiltBvh& built, Accel layout,
                   WideEncodePass* pass = nullptr);

// Bytes of the layout on the device as BvhMetrics counts them: nodes (64,
// 52 or 80 bytes each) and one 4-byte reference per triangle.
uint64_t layout_bytes(const GpuAccel& bvh);
// The wide BVH of a binary one (layout bvh4 or bvh8), `built` unchanged.
WideBvh wide_bvh_of(Context& context, const Scene& scene, const BuiltBvh& built, Accel layout);

}  // namespace vkrt
