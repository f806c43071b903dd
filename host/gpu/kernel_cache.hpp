// The pipelines of a Context: every pass asks here for its descriptor-set
// layout and for the pipelines of its kernels (kernel_table.hpp), which are
// created when first used, once per Context, and kept until the Context
// goes. A pipeline can be asked for in three ways:
//   get()      blocking: created now (the headless commands);
//   try_get()  not blocking: the pipeline when it is ready, else nullptr
//              after starting its compile on a background thread (the
//              viewer, which keeps presenting meanwhile), which runs at a
//              lower priority than the process's other threads;
//   prepare()  several at once, compiled in parallel threads, blocking
//              until all are ready, with a callback per finished one (the
//              start of vkrt render: compile time apart from render time).
//
// Where the driver compiles at pipeline creation (the GPU drivers), the
// background thread's vkCreateComputePipelines is the compile. Lavapipe
// compiles a kernel at its first dispatch instead, in the queue's thread:
// there a background compile also dispatches the new pipeline once, with
// zero work, on a Context of its own (a second VkDevice of the same
// physical device, same features) and closes that Context, which leaves
// the compiled code in Mesa's shader cache; the first dispatch on the
// real device then loads it from there (milliseconds). A marker file
// beside Mesa's cache (vkrt-warmed/, named by a hash of the driver build,
// the SPIR-V, the layout and the constants) lets later runs skip the
// warm-up of what is already there. With Mesa's cache off
// (MESA_SHADER_CACHE_DISABLE) or VKRT_NO_WARM_UP set, that step is skipped
// and the first dispatch compiles, as without this class.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "vk/compute_pipeline.hpp"

namespace vkrt {

// A descriptor-set layout by description: binding i has type types[i]
// (and, for a storage image, the format image_formats[i] its kernels
// declare); one push-constant block.
struct LayoutDesc {
  std::string name;
  std::vector<VkDescriptorType> types;
  std::vector<VkFormat> image_formats;  // per binding; VK_FORMAT_UNDEFINED for buffers (empty: no images)
  uint32_t push_constant_bytes = 0;
};

// What a pipeline is made of, apart from any device: its layout's
// description, kernel and specialization (what a warm-up recreates).
struct PipelineDesc {
  LayoutDesc layout;
  Kernel kernel{};
  std::vector<SpecializationConstant> constants;
  std::string label() const { return pipeline_label(kernel, constants); }
};
PipelineDesc describe(const ComputePipeline& pipeline);  // a pipeline with a layout of only buffers

// Whether `context`'s driver compiles a pipeline at its first dispatch and
// a warm-up moves that compile ahead (lavapipe with Mesa's shader cache on).
bool compiles_at_first_dispatch(const Context& context);
// Compiles each pipeline ahead of its first dispatch, up to `threads` at a
// time (0: the machine's cores), where compiles_at_first_dispatch (else
// nothing: the driver compiled at creation); skips those a marker says are
// in Mesa's cache. Blocking; thread-safe (it uses Contexts of its own);
// rethrows the first error. Returns how many it compiled. `background`:
// at a lower priority (a window's frames go first).
uint32_t warm_up_pipelines(const Context& context, std::span<const PipelineDesc> pipelines, uint32_t threads = 0,
                           bool background = false);

// One pipeline asked for: a kernel, its specialization, and the layout.
struct KernelRequest {
  DescriptorLayout* layout = nullptr;
  Kernel kernel{};
  std::vector<SpecializationConstant> constants;
  std::string label() const { return pipeline_label(kernel, constants); }
};

struct KernelCompileStats {
  uint64_t pipelines = 0;     // created
  uint64_t warmed = 0;        // of them, compiled ahead of their first dispatch (lavapipe)
  double compile_ms = 0;      // wall time of the compiles prepare() and try_get() ran
};

class KernelCache {
 public:
  explicit KernelCache(Context& context);
  ~KernelCache();  // waits for the compiles in flight
  KernelCache(const KernelCache&) = delete;
  KernelCache& operator=(const KernelCache&) = delete;

  // The layout of that description (made the first time; the same name
  // must always come with the same description). Main thread only.
  DescriptorLayout& layout(const LayoutDesc& desc);

  ComputePipeline& get(const KernelRequest& request);
  ComputePipeline* try_get(const KernelRequest& request);
  bool ready(const KernelRequest& request);
  // Compiles every request not yet ready, up to `threads` at a time (0:
  // the machine's cores), and returns when all are; `done(label, ms)` is
  // called (on this thread) as each finishes. Rethrows a compile's error.
  void prepare(std::span<const KernelRequest> requests, const std::function<void(const std::string&, double)>& done = {},
               uint32_t threads = 0);

  // The labels of the compiles in flight or queued (the viewer's overlay).
  std::vector<std::string> compiling() const;
  // The kernel names of the requests not ready whose compiled code is not
  // known to be in a cache: on lavapipe those without a warm-up marker
  // (what will compile for seconds); on drivers that compile at creation
  // every request not created yet (their own caches are not visible).
  std::vector<std::string> uncached(std::span<const KernelRequest> requests);
  KernelCompileStats stats() const;
  // Whether a pipeline is compiled ahead of its first dispatch by a
  // dispatch on a Context of its own (compiles_at_first_dispatch).
  bool warms_up() const { return warm_up_; }

 private:
  struct Entry;
  struct Key {
    const DescriptorLayout* layout;
    Kernel kernel;
    std::vector<SpecializationConstant> constants;
    bool operator<(const Key& o) const;
  };
  std::shared_ptr<Entry> entry(const KernelRequest& request);  // mutex_ held
  void start(const std::shared_ptr<Entry>& e);                  // mutex_ held
  void worker();
  void compile(Entry& e);  // on a worker thread

  Context& context_;
  bool warm_up_ = false;
  std::map<std::string, std::unique_ptr<DescriptorLayout>> layouts_;
  std::map<std::string, LayoutDesc> layout_descs_;
  mutable std::mutex mutex_;
  std::condition_variable work_ready_, work_done_;
  std::map<Key, std::shared_ptr<Entry>> entries_;
  std::vector<std::shared_ptr<Entry>> queue_;
  std::vector<std::thread> workers_;
  uint32_t busy_ = 0;
  bool stopping_ = false;
  KernelCompileStats stats_;
};

KernelCache& kernel_cache(Context& context);  // context.per_context<KernelCache>()

}  // namespace vkrt
