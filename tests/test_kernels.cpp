// The kernel table (shaders/kernels.cmake, the generated kernel_table.hpp),
// the Context's KernelCache (pipelines made once, in the background or in
// parallel) and the warm-ups that compile ahead of a first dispatch.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "accel/accel.hpp"
#include "check.hpp"
#include "gpu/kernel_cache.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/trace_pass.hpp"
#include "kernel_table.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// Every row has a unique name, SPIR-V, and a source that exists; the
// lookup finds each by name and refuses an unknown one.
TEST(KernelTable, RowsAreUniqueCompiledAndFound) {
  std::set<std::string> names;
  for (const KernelInfo& k : all_kernels()) {
    EXPECT_TRUE(names.insert(k.name).second) << "two rows named " << k.name;
    EXPECT_GT(k.spirv.size(), 5u) << k.name;
    EXPECT_EQ(k.spirv[0], 0x07230203u) << k.name << ": not SPIR-V";
    EXPECT_TRUE(std::filesystem::exists(test::source_dir() + "/shaders/" + k.source)) << k.source;
    EXPECT_EQ(&kernel_info(find_kernel(k.name)), &k);
  }
  EXPECT_THROW(find_kernel("render_address_wide4"), Error);
}

// No .comp file only sets defines: each holds a main(), and each is some
// row's source (a variant is a row of the table, not a file).
TEST(KernelTable, EverySourceHasAMainAndARow) {
  std::set<std::string> sources;
  for (const KernelInfo& k : all_kernels()) sources.insert(k.source);
  for (const auto& entry : std::filesystem::directory_iterator(test::source_dir() + "/shaders")) {
    if (entry.path().extension() != ".comp") continue;
    std::ifstream f(entry.path());
    std::stringstream text;
    text << f.rdbuf();
    EXPECT_NE(text.str().find("void main()"), std::string::npos) << entry.path() << " has no main(): a stub?";
    EXPECT_TRUE(sources.count(entry.path().filename().string())) << entry.path() << " is no row's source";
  }
}

// One trace kernel per acceleration structure and access; the packet
// kernel for bvh2 only.
TEST(KernelTable, EveryStructureAndAccessHasATraceKernel) {
  std::set<Kernel> seen;
  for (const AccelInfo& a : accel_registry())
    for (TraceAccess access : {TraceAccess::Bindings, TraceAccess::Addresses}) {
      const Kernel k = trace_kernel(a.accel, access);
      EXPECT_TRUE(seen.insert(k).second) << a.name;
      const std::string name = kernel_info(k).name;
      EXPECT_EQ(name.rfind("trace_", 0), 0u) << name;
      EXPECT_EQ(name.find("_address") != std::string::npos, access == TraceAccess::Addresses) << name;
    }
  EXPECT_NO_THROW(trace_kernel(Accel::Bvh2, TraceAccess::Addresses, TraceKernel::Packet));
  EXPECT_THROW(trace_kernel(Accel::Bvh4, TraceAccess::Bindings, TraceKernel::Packet), Error);
  EXPECT_THROW(trace_kernel(Accel::Grid, TraceAccess::Bindings, TraceKernel::Packet), Error);
}

// --structure names every structure, and `bvh` with --layout its layout.
TEST(Accel, StructureAndLayoutNameOneAxis) {
  EXPECT_EQ(parse_structure("bvh", std::nullopt), Accel::Bvh2);
  EXPECT_EQ(parse_structure("bvh", std::string("bvh8")), Accel::Bvh8);
  EXPECT_EQ(parse_structure("bvh4", std::nullopt), Accel::Bvh4);
  EXPECT_EQ(parse_structure("bvh4", std::string("bvh4")), Accel::Bvh4);
  EXPECT_EQ(parse_structure("kdtree-ropes", std::nullopt), Accel::KdRopes);
  EXPECT_THROW(parse_structure("bvh4", std::string("bvh8")), Error);
  EXPECT_THROW(parse_structure("grid", std::string("bvh2")), Error);
  EXPECT_THROW(parse_structure("bvh16", std::nullopt), Error);
  for (const AccelInfo& a : accel_registry()) {
    EXPECT_EQ(parse_accel(a.name), a.accel);
    EXPECT_EQ(accel_name(a.accel), a.name);
    EXPECT_EQ(is_bvh(a.accel), bvh_width(a.accel) != 0);
  }
  try {
    parse_structure("octtree", std::nullopt);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none, grid, octree, kdtree, kdtree-ropes, bvh, bvh2, bvh4, bvh8"), std::string::npos) << e.what();
  }
}

// A pipeline is made once per Context, whichever way it is asked for.
TEST(KernelCache, APipelineIsMadeOncePerContext) {
  Context& ctx = test::context();
  TracePass pass(ctx);
  const KernelRequest r = pass.request(Accel::Octree, {TraceAccess::Bindings});
  ComputePipeline& first = kernel_cache(ctx).get(r);
  const uint64_t before = ComputePipeline::created();
  EXPECT_EQ(&kernel_cache(ctx).get(r), &first);
  EXPECT_EQ(kernel_cache(ctx).try_get(r), &first);
  EXPECT_TRUE(kernel_cache(ctx).ready(r));
  TracePass other(ctx);  // another pass object: the same pipelines
  EXPECT_EQ(&kernel_cache(ctx).get(other.request(Accel::Octree, {TraceAccess::Bindings})), &first);
  EXPECT_EQ(ComputePipeline::created(), before);
}

// try_get starts a compile in the background and never waits; the
// pipeline is there once it finishes, the one get() gives.
TEST(KernelCache, BackgroundCompilesFinishAndAreTheOnesGetGives) {
  Context& ctx = test::context();
  TracePass pass(ctx);
  // A variant no other test asks for: the kdtree with BVH depth tracking.
  const KernelRequest r = pass.request(Accel::KdTree, {TraceAccess::Bindings, TraceKernel::PerRay, false, true});
  ComputePipeline* p = kernel_cache(ctx).try_get(r);
  const auto start = std::chrono::steady_clock::now();
  while (!p && std::chrono::steady_clock::now() - start < std::chrono::seconds(300)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    p = kernel_cache(ctx).try_get(r);
  }
  ASSERT_NE(p, nullptr) << "the background compile did not finish";
  EXPECT_TRUE(kernel_cache(ctx).compiling().empty() ||
              std::find(kernel_cache(ctx).compiling().begin(), kernel_cache(ctx).compiling().end(), r.label()) ==
                  kernel_cache(ctx).compiling().end());
  EXPECT_EQ(&kernel_cache(ctx).get(r), p);
}

// prepare() compiles what a render needs, reports each kernel it compiled
// once, and afterwards every one of them is ready.
TEST(KernelCache, PrepareMakesEveryRenderKernelReady) {
  Context& ctx = test::context();
  RenderPass pass(ctx, {}, 64);
  gpu::RenderParams p{};
  p.view_mode = gpu::VIEW_SHADED;
  const uint32_t features = gpu::RENDER_FEATURE_NORMALS | gpu::RENDER_FEATURE_DEFAULT_LIGHT;
  std::multiset<std::string> reported;
  GpuAccel accel;
  accel.accel = Accel::Grid;
  ShadingBuffers shading;
  shading.features = features;
  pass.prepare(accel, shading, p, [&](const std::string& label, double ms) {
    EXPECT_GE(ms, 0.0);
    reported.insert(label);
  });
  for (const std::string& label : reported) EXPECT_EQ(reported.count(label), 1u) << label;
  for (const KernelRequest& r : pass.kernels(accel, shading, p)) EXPECT_TRUE(kernel_cache(ctx).ready(r)) << r.label();
  EXPECT_TRUE(pass.ready(Accel::Grid, features, p));
}

// On a driver that compiles at the first dispatch (lavapipe), a warm-up
// compiles each pipeline once: a second warm-up of the same pipelines finds
// the markers beside Mesa's cache and compiles none. Elsewhere there is
// nothing to warm up.
TEST(KernelCache, WarmUpsCompileOnceAndMarkWhatTheyCompiled) {
  Context& ctx = test::context();
  const std::filesystem::path cache = test::temp_path("warm-up-cache");
  std::filesystem::remove_all(cache);
  const char* old = std::getenv("MESA_SHADER_CACHE_DIR");
  const std::string saved = old ? old : "";
  setenv("MESA_SHADER_CACHE_DIR", cache.c_str(), 1);
  std::vector<PipelineDesc> pipelines = ctx.per_context<LbvhBuilder>().pipelines(30, LbvhHierarchy::SinglePass);
  const uint32_t first = warm_up_pipelines(ctx, pipelines);
  const uint32_t second = warm_up_pipelines(ctx, pipelines);
  if (old) setenv("MESA_SHADER_CACHE_DIR", saved.c_str(), 1);
  else unsetenv("MESA_SHADER_CACHE_DIR");
  EXPECT_EQ(second, 0u);
  if (!compiles_at_first_dispatch(ctx)) {
    EXPECT_EQ(first, 0u);
    return;
  }
  EXPECT_EQ(first, pipelines.size());
  size_t markers = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache / "vkrt-warmed")) markers += e.is_regular_file();
  EXPECT_EQ(markers, pipelines.size());
}

}  // namespace
}  // namespace vkrt
