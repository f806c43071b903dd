#include "gpu/lbvh_pipeline.hpp"

#include "check.hpp"
#include "lbvh.h"

namespace vkrt {
namespace {

std::vector<const Buffer*> present(const LbvhLargeArrays& a) {
  std::vector<const Buffer*> out;
  for (const Buffer* b : {a.input_triangles, a.nodes, a.leaf_triangles, a.splits, a.clusters, a.collapse_nodes,
                          a.out_nodes})
    if (b) out.push_back(b);
  return out;
}

glm::uvec2 words(const Buffer* b) { return b ? b->address_words() : glm::uvec2(0); }

LbvhArrayAccess g_access = LbvhArrayAccess::Measured;

}  // namespace

void set_lbvh_array_access(LbvhArrayAccess access) { g_access = access; }

LbvhPipeline::LbvhPipeline(Context& context, Kernel bound_kernel, Kernel address_kernel, uint32_t small_buffers,
                           uint32_t large_buffers,
                           bool prefer_addresses)
    : context_(context),
      bound_(context, bound_kernel, small_buffers + large_buffers, sizeof(gpu::LbvhPush)),
      large_buffers_(large_buffers),
      prefer_addresses_(prefer_addresses) {
  if (context.device_addresses_enabled())
    addressed_.emplace(context, address_kernel, small_buffers, sizeof(gpu::LbvhAddressPush));
}

bool LbvhPipeline::uses_addresses(const LbvhLargeArrays& large) const {
  if (!addressed_) return false;
  if (prefer_addresses_ || g_access == LbvhArrayAccess::AlwaysAddresses) return true;
  for (const Buffer* b : present(large))
    if (b->size() > context_.info().max_storage_buffer_range) return true;
  return false;
}

const ComputePipeline& LbvhPipeline::usual() const {
  if (addressed_ && (prefer_addresses_ || g_access == LbvhArrayAccess::AlwaysAddresses)) return *addressed_;
  return bound_;
}

void LbvhPipeline::dispatch(VkCommandBuffer cmd, std::vector<DescriptorSet>& sets,
                            std::initializer_list<const Buffer*> small, const LbvhLargeArrays& large, uint32_t count,
                            uint32_t morton_bits, uint64_t invocations, uint32_t workgroup_size, uint32_t arg0,
                            uint32_t arg1) {
  const std::vector<const Buffer*> large_list = present(large);
  CHECK_MSG(large_list.size() == large_buffers_, "LbvhPipeline: not the pass's large arrays");
  if (uses_addresses(large)) {
    gpu::LbvhAddressPush push{};
    push.count = count;
    push.morton_bits = morton_bits;
    push.arg0 = arg0;
    push.arg1 = arg1;
    push.input_triangles_address = words(large.input_triangles);
    push.nodes_address = words(large.nodes);
    push.leaf_triangles_address = words(large.leaf_triangles);
    push.splits_address = words(large.splits);
    push.clusters_address = words(large.clusters);
    push.collapse_nodes_address = words(large.collapse_nodes);
    push.out_nodes_address = words(large.out_nodes);
    sets.push_back(addressed_->bind(small));
    if (invocations == 0) addressed_->dispatch_groups(cmd, sets.back(), &push, 1);
    else addressed_->dispatch(cmd, sets.back(), &push, invocations, workgroup_size);
    return;
  }
  std::vector<const Buffer*> all(small.begin(), small.end());
  all.insert(all.end(), large_list.begin(), large_list.end());
  gpu::LbvhPush push{count, morton_bits, arg0, arg1};
  sets.push_back(bound_.bind(std::span<const Buffer* const>(all)));
  if (invocations == 0) bound_.dispatch_groups(cmd, sets.back(), &push, 1);
  else bound_.dispatch(cmd, sets.back(), &push, invocations, workgroup_size);
}

}  // namespace vkrt
