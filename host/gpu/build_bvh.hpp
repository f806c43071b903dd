// One entry point for every BVH builder: CPU builders build on the host and
// upload; GPU builders build on the device. The result is what the traversal
// reads, so every builder's BVH is traced by the same kernel.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bvh/bvh.hpp"
#include "gpu/gpu_bvh.hpp"
#include "scene/scene.hpp"

namespace vkrt {

enum class BuilderKind { Lbvh30, Lbvh63, SahSweep, SahBinned, MedianObject, MedianSpatial };

inline constexpr BuilderKind DEFAULT_BUILDER = BuilderKind::Lbvh30;

// "lbvh", "lbvh63", "sah-sweep" (alias "sah"), "sah-binned", "median-object",
// "median-spatial"; throws listing them.
BuilderKind parse_builder(const std::string& name);
std::string builder_name(BuilderKind kind);
std::vector<BuilderKind> all_builders();
std::string all_builder_names();  // comma-separated, in all_builders() order
bool is_gpu_builder(BuilderKind kind);
CpuBuilder cpu_builder(BuilderKind kind);  // for a CPU builder (CHECK fails for a GPU one)

struct BuiltBvh {
  GpuBvh gpu;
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
};

class LbvhBuilder;
class WideEncodePass;
// `lbvh`: a builder whose pipelines to reuse for the GPU builders; when
// null, the Context's own (Context::per_context: its 13 pipelines are made
// once per Context, not once per call).
BuiltBvh build_bvh(Context& context, const Scene& scene, BuilderKind kind, LbvhBuilder* lbvh = nullptr);

// Re-encodes a built BVH in `layout` (nothing to do for bvh2), in place of
// `built.gpu`: a CPU builder's on the host (encode_wide_bvh, then upload); a
// GPU builder's on the device (WideEncodePass; `pass`, else the Context's
// own), or, where the GPU encoder refuses the tree, read back and encoded
// on the host.
void encode_layout(Context& context, const Scene& scene, BuiltBvh& built, BvhLayout layout,
                   WideEncodePass* pass = nullptr);

// Bytes of the layout on the device as BvhMetrics counts them: nodes (64,
// 52 or 80 bytes each) and one 4-byte reference per triangle.
uint64_t layout_bytes(const GpuBvh& bvh);
// The wide BVH of a binary one (layout bvh4 or bvh8), `built` unchanged.
WideBvh wide_bvh_of(Context& context, const Scene& scene, const BuiltBvh& built, BvhLayout layout);

}  // namespace vkrt
