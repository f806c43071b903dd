#include "gpu/kernel_cache.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "check.hpp"
#include "vk/vk_check.hpp"

namespace vkrt {

struct KernelCache::Entry {
  KernelRequest request;
  const LayoutDesc* desc = nullptr;  // for the warm-up's copy of the layout
  std::unique_ptr<ComputePipeline> pipeline;
  bool claimed = false;  // queued, or being created by get()
  bool done = false;
  bool warmed = false;  // compiled ahead of its first dispatch
  std::exception_ptr error;
  double ms = 0;
};

bool KernelCache::Key::operator<(const Key& o) const {
  if (layout != o.layout) return layout < o.layout;
  if (kernel != o.kernel) return kernel < o.kernel;
  return std::lexicographical_compare(constants.begin(), constants.end(), o.constants.begin(), o.constants.end(),
                                      [](const SpecializationConstant& a, const SpecializationConstant& b) {
                                        return a.id != b.id ? a.id < b.id : a.value < b.value;
                                      });
}

namespace {

bool env_set(const char* name, std::initializer_list<const char*> values) {
  const char* v = std::getenv(name);
  if (!v) return false;
  for (const char* x : values)
    if (std::strcmp(v, x) == 0) return true;
  return false;
}

// A background compile's thread yields the cores to the work in the
// foreground (the viewer's frames): a lower scheduling priority, which the
// threads it starts (lavapipe's, for the warm-up Context) inherit. Linux;
// a failure leaves the priority as it was.
void lower_thread_priority() { setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 5); }

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Where Mesa keeps its shader cache (MESA_SHADER_CACHE_DIR, else
// $XDG_CACHE_HOME/mesa_shader_cache, else ~/.cache/mesa_shader_cache): the
// warm-up markers live beside what they mark, and go when it is cleared.
std::filesystem::path marker_dir() {
  if (const char* d = std::getenv("MESA_SHADER_CACHE_DIR"); d && *d) return std::filesystem::path(d) / "vkrt-warmed";
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "mesa_shader_cache" / "vkrt-warmed";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "mesa_shader_cache" / "vkrt-warmed";
  return {};
}

// FNV-1a over what makes a compiled pipeline: the driver build, the
// SPIR-V, the layout and the constants.
std::string marker_name(const Context& context, const PipelineDesc& d) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t bytes) {
    for (size_t i = 0; i < bytes; ++i) h = (h ^ static_cast<const uint8_t*>(data)[i]) * 1099511628211ull;
  };
  const std::string& uuid = context.info().pipeline_cache_uuid;
  mix(uuid.data(), uuid.size());
  const std::span<const uint32_t> spirv = kernel_info(d.kernel).spirv;
  mix(spirv.data(), spirv.size_bytes());
  mix(d.layout.types.data(), d.layout.types.size() * sizeof(VkDescriptorType));
  mix(d.layout.image_formats.data(), d.layout.image_formats.size() * sizeof(VkFormat));
  mix(&d.layout.push_constant_bytes, sizeof d.layout.push_constant_bytes);
  for (const SpecializationConstant& c : d.constants) mix(&c, sizeof c);
  char name[40];
  std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(h));
  return std::string(kernel_info(d.kernel).name) + "-" + name;
}

bool marked(const std::filesystem::path& marker) {
  std::error_code ec;
  return !marker.empty() && std::filesystem::exists(marker, ec);
}

void mark(const std::filesystem::path& marker) {
  if (marker.empty()) return;
  std::error_code ec;  // a cache folder that cannot be written: the warm-up is only redone next time
  std::filesystem::create_directories(marker.parent_path(), ec);
  std::ofstream(marker) << "compiled ahead of its first dispatch by vkrt (gpu/kernel_cache.hpp)\n";
}

// Compiles `d` on lavapipe ahead of its first dispatch on the real device:
// the same kernel, specialization and layout on a Context of its own,
// dispatched once with zero push constants over zeroed placeholders
// (every kernel does nothing for zero counts); closing that Context
// flushes Mesa's shader cache, where the real device finds the code. False
// when a marker says it is there already.
bool warm_up(const Context& context, const PipelineDesc& d) {
  const std::filesystem::path dir = marker_dir();
  const std::filesystem::path marker = dir.empty() ? dir : dir / marker_name(context, d);
  if (marked(marker)) return false;
  const LayoutDesc& desc = d.layout;
  struct Uncounted {  // the warm-up's pipeline is a copy on a device of its own
    Uncounted() { ComputePipeline::count_on_this_thread(false); }
    ~Uncounted() { ComputePipeline::count_on_this_thread(true); }
  } uncounted;
  {
    Context warm(context.device_options());
    DescriptorLayout layout(warm, desc.types, desc.push_constant_bytes, desc.name + " (warm-up)");
    ComputePipeline pipeline(layout, d.kernel, d.constants);
    std::vector<Buffer> buffers;
    std::vector<Image2D> images;
    buffers.reserve(desc.types.size());
    images.reserve(desc.types.size());
    std::vector<Binding> bindings;
    for (size_t i = 0; i < desc.types.size(); ++i) {
      if (desc.types[i] == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE) {
        CHECK_MSG(i < desc.image_formats.size() && desc.image_formats[i] != VK_FORMAT_UNDEFINED,
                  desc.name + ": a storage image binding without its format");
        images.emplace_back(warm, 1, 1, desc.image_formats[i], VK_IMAGE_USAGE_STORAGE_BIT, "warm-up image");
        bindings.emplace_back(&images.back());
      } else {
        CHECK_MSG(desc.types[i] == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, desc.name + ": no warm-up for this binding type");
        buffers.emplace_back(warm, 1u << 16, STORAGE_USAGE, MemoryKind::DeviceLocal);
        bindings.emplace_back(&buffers.back());
      }
    }
    DescriptorSet set = layout.allocate(std::span<const Binding>(bindings));
    std::vector<uint8_t> push(desc.push_constant_bytes, 0);
    warm.submit_and_wait([&](VkCommandBuffer cmd) {
      for (const Buffer& b : buffers) vkCmdFillBuffer(cmd, b.get(), 0, VK_WHOLE_SIZE, 0);
      for (const Image2D& image : images)
        image_barrier(cmd, image.get(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
      compute_barrier(cmd);
      pipeline.dispatch_groups(cmd, set, push.data(), 1);
    });
    // The validation layers' verdict on the warm-up counts as the kernel's.
    if (std::vector<std::string> messages = warm.instance().take_validation_messages(); !messages.empty())
      throw Error("validation message in the warm-up compile of " + d.label() + ": " + messages.front());
  }  // the Context closed: Mesa's cache written
  mark(marker);
  return true;
}

}  // namespace

PipelineDesc describe(const ComputePipeline& pipeline) {
  const DescriptorLayout& l = pipeline.layout();
  return {{l.name(), l.types(), {}, l.push_constant_bytes()}, pipeline.kernel(), pipeline.constants()};
}

bool compiles_at_first_dispatch(const Context& context) {
  return context.info().driver_name == "llvmpipe" && !env_set("MESA_SHADER_CACHE_DISABLE", {"1", "true"}) &&
         std::getenv("VKRT_NO_WARM_UP") == nullptr;
}

uint32_t warm_up_pipelines(const Context& context, std::span<const PipelineDesc> pipelines, uint32_t threads,
                           bool background) {
  if (!compiles_at_first_dispatch(context) || pipelines.empty()) return 0;
  const size_t n = std::min<size_t>(pipelines.size(), threads ? threads : std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<size_t> next{0};
  std::atomic<uint32_t> compiled{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto work = [&] {
    if (background) lower_thread_priority();
    for (size_t i = next++; i < pipelines.size(); i = next++) {
      try {
        if (warm_up(context, pipelines[i])) compiled++;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return compiled;
}

KernelCache::KernelCache(Context& context) : context_(context), warm_up_(compiles_at_first_dispatch(context)) {}

KernelCache::~KernelCache() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  work_ready_.notify_all();
  for (std::thread& t : workers_) t.join();
}

DescriptorLayout& KernelCache::layout(const LayoutDesc& desc) {
  std::unique_ptr<DescriptorLayout>& slot = layouts_[desc.name];
  if (!slot) {
    slot = std::make_unique<DescriptorLayout>(context_, desc.types, desc.push_constant_bytes, desc.name);
    std::lock_guard<std::mutex> lock(mutex_);
    layout_descs_[desc.name] = desc;
  }
  CHECK_MSG(slot->types() == desc.types && slot->push_constant_bytes() == desc.push_constant_bytes,
            "two descriptions of layout " + desc.name);
  return *slot;
}

std::shared_ptr<KernelCache::Entry> KernelCache::entry(const KernelRequest& request) {
  CHECK_MSG(request.layout != nullptr, "a kernel request without a layout");
  std::shared_ptr<Entry>& e = entries_[Key{request.layout, request.kernel, request.constants}];
  if (!e) {
    e = std::make_shared<Entry>();
    e->request = request;
    auto desc = layout_descs_.find(request.layout->name());
    CHECK_MSG(desc != layout_descs_.end(), "a kernel request for a layout the cache did not make");
    e->desc = &desc->second;
  }
  return e;
}

void KernelCache::compile(Entry& e) {
  auto start = std::chrono::steady_clock::now();
  try {
    e.pipeline = std::make_unique<ComputePipeline>(*e.request.layout, e.request.kernel,
                                                   e.request.constants);
    e.warmed = warm_up_ && warm_up(context_, {*e.desc, e.request.kernel, e.request.constants});
  } catch (...) {
    e.error = std::current_exception();
  }
  e.ms = ms_since(start);
}

ComputePipeline& KernelCache::get(const KernelRequest& request) {
  std::unique_lock<std::mutex> lock(mutex_);
  std::shared_ptr<Entry> e = entry(request);
  if (!e->claimed) {  // created here: its first dispatch compiles it where the driver compiles late
    e->claimed = true;
    lock.unlock();
    try {
      e->pipeline = std::make_unique<ComputePipeline>(*request.layout, request.kernel,
                                                      request.constants);
    } catch (...) {
      e->error = std::current_exception();
    }
    lock.lock();
    e->done = true;
    stats_.pipelines++;
    work_done_.notify_all();
  }
  work_done_.wait(lock, [&] { return e->done; });
  if (e->error) std::rethrow_exception(e->error);
  return *e->pipeline;
}

void KernelCache::start(const std::shared_ptr<Entry>& e) {
  e->claimed = true;
  queue_.push_back(e);
  if (workers_.size() < 2 && workers_.size() < queue_.size() + busy_)
    workers_.emplace_back([this] { worker(); });
  work_ready_.notify_one();
}

ComputePipeline* KernelCache::try_get(const KernelRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::shared_ptr<Entry> e = entry(request);
  if (e->done) {
    if (e->error) std::rethrow_exception(e->error);
    return e->pipeline.get();
  }
  if (!e->claimed) start(e);
  return nullptr;
}

bool KernelCache::ready(const KernelRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  return entry(request)->done;
}

void KernelCache::worker() {
  lower_thread_priority();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    std::shared_ptr<Entry> e = queue_.front();
    queue_.erase(queue_.begin());
    busy_++;
    lock.unlock();
    compile(*e);
    lock.lock();
    busy_--;
    e->done = true;
    stats_.pipelines++;
    if (e->warmed) stats_.warmed++;
    stats_.compile_ms += e->ms;
    work_done_.notify_all();
  }
}

void KernelCache::prepare(std::span<const KernelRequest> requests,
                          const std::function<void(const std::string&, double)>& done, uint32_t threads) {
  const uint32_t cores = std::max(1u, std::thread::hardware_concurrency());
  const uint32_t wanted = threads ? threads : cores;
  std::vector<std::shared_ptr<Entry>> waiting;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const KernelRequest& r : requests) {
      std::shared_ptr<Entry> e = entry(r);
      if (e->done) continue;
      if (std::find(waiting.begin(), waiting.end(), e) != waiting.end()) continue;
      if (!e->claimed) start(e);
      waiting.push_back(e);
    }
    while (workers_.size() < std::min<size_t>(wanted, queue_.size() + busy_)) workers_.emplace_back([this] { worker(); });
  }
  work_ready_.notify_all();
  std::unique_lock<std::mutex> lock(mutex_);
  std::exception_ptr error;
  while (!waiting.empty()) {
    work_done_.wait(lock, [&] {
      return std::any_of(waiting.begin(), waiting.end(), [](const std::shared_ptr<Entry>& e) { return e->done; });
    });
    for (auto it = waiting.begin(); it != waiting.end();) {
      if (!(*it)->done) {
        ++it;
        continue;
      }
      std::shared_ptr<Entry> e = *it;
      it = waiting.erase(it);
      if (e->error && !error) error = e->error;
      if (done && !e->error) {
        lock.unlock();
        done(e->request.label(), e->ms);
        lock.lock();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

std::vector<std::string> KernelCache::compiling() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (e->claimed && !e->done) out.push_back(e->request.label());
  return out;
}

std::vector<std::string> KernelCache::uncached(std::span<const KernelRequest> requests) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::filesystem::path dir = warm_up_ ? marker_dir() : std::filesystem::path();
  std::vector<std::string> out;
  std::vector<std::shared_ptr<Entry>> seen;
  for (const KernelRequest& r : requests) {
    std::shared_ptr<Entry> e = entry(r);
    if (e->done || std::find(seen.begin(), seen.end(), e) != seen.end()) continue;
    seen.push_back(e);
    if (!dir.empty() && marked(dir / marker_name(context_, {*e->desc, r.kernel, r.constants}))) continue;
    out.push_back(kernel_info(r.kernel).name);
  }
  return out;
}

KernelCompileStats KernelCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

KernelCache& kernel_cache(Context& context) { return context.per_context<KernelCache>(); }

}  // namespace vkrt
