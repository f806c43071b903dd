// One LBVH pass's two pipelines (lib/lbvh_arrays.glsl): its large arrays
// (triangles, nodes, H-PLOC's splits and clusters) bound after its small
// ones, or reached through buffer device addresses in the push constants.
// Addresses are used where the device has them and either the pass is
// faster with them (`prefer_addresses`, measured per pass: docs/bvh.md) or
// a large array exceeds maxStorageBufferRange (a scene of millions of
// triangles), so that no binding limit caps the scene.
#pragma once
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <vector>

#include "vk/compute_pipeline.hpp"

namespace vkrt {

// The large arrays a pass uses, in binding order; null where unused.
struct LbvhLargeArrays {
  const Buffer* input_triangles = nullptr;
  const Buffer* nodes = nullptr;
  const Buffer* leaf_triangles = nullptr;
  const Buffer* splits = nullptr;
  const Buffer* clusters = nullptr;
  const Buffer* collapse_nodes = nullptr;
  const Buffer* out_nodes = nullptr;
};

// Where the device has addresses: each pass as measured (the default), or
// every pass by address (tests: the address variants of the passes that
// prefer bindings, compared bit for bit). Process-wide; main thread only.
enum class LbvhArrayAccess { Measured, AlwaysAddresses };
void set_lbvh_array_access(LbvhArrayAccess access);

class LbvhPipeline {
 public:
  LbvhPipeline(Context& context, Kernel bound_kernel, Kernel address_kernel,
               uint32_t small_buffers, uint32_t large_buffers, bool prefer_addresses);

  // Binds `small` (bindings 0..), and the large arrays after them or by
  // address; dispatches `invocations` in workgroups of `workgroup_size`
  // (0 invocations: exactly one workgroup).
  // arg0, arg1: LbvhPush's per-pass arguments.
  void dispatch(VkCommandBuffer cmd, std::vector<DescriptorSet>& sets, std::initializer_list<const Buffer*> small,
                const LbvhLargeArrays& large, uint32_t count, uint32_t morton_bits, uint64_t invocations,
                uint32_t workgroup_size, uint32_t arg0 = 0, uint32_t arg1 = 0);

  // The pipeline a dispatch over arrays within maxStorageBufferRange uses
  // (what a warm-up compiles ahead: gpu/kernel_cache.hpp).
  const ComputePipeline& usual() const;

 private:
  // Whether a dispatch over these arrays reads them by address.
  bool uses_addresses(const LbvhLargeArrays& large) const;

  Context& context_;
  ComputePipeline bound_;
  std::optional<ComputePipeline> addressed_;  // where the device has buffer device addresses
  uint32_t large_buffers_;
  bool prefer_addresses_;
};

}  // namespace vkrt
