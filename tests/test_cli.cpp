// The vkrt command line, run as a separate process: trace and
// export-triangles formats, render output, error messages and exit codes.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gpu/build_bvh.hpp"
#include "io/binary_files.hpp"
#include "ref/brute_force.hpp"
#include "image/image.hpp"
#include "scene/gltf_loader.hpp"
#include "test_support.hpp"
#include "vk/compute_pipeline.hpp"

namespace vkrt {
namespace {

using test::RunResult;
using test::run_vkrt;
using test::temp_path;

TEST(Cli, TraceAgreesWithReferencePerRay) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  std::string scene = test::shared_scenes_dir() + "/stanford-bunny/bunny_npm_res.glb";
  std::string tris = temp_path("tris.bin"), rays_file = temp_path("rays.bin"), hits_file = temp_path("hits.bin");
  RunResult exported = run_vkrt("export-triangles " + scene + " " + tris);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  std::vector<glm::vec3> positions = read_triangles(tris);
  ASSERT_EQ(positions, load_gltf(scene).positions);

  Bounds bounds;
  for (const auto& p : positions) bounds.grow(p);
  std::vector<Ray> rays = test::random_rays(bounds, 5000, 21);
  write_rays(rays_file, rays);
  for (std::string flags : {"", " --any-hit", " --builder median-object", " --structure none", " --structure grid",
                            " --structure grid --grid-build cpu --grid-lambda 5", " --structure octree --octree-leaf 4",
                            " --structure kdtree", " --structure kdtree-ropes"}) {
    RunResult traced = run_vkrt("trace " + scene + " --rays " + rays_file + " --hits " + hits_file + flags);
    ASSERT_EQ(traced.exit_code, 0) << traced.output;
    std::vector<Hit> hits = read_hits(hits_file);
    ASSERT_EQ(hits.size(), rays.size());
    std::vector<RefHit> ref = trace_reference_bvh(positions, rays);
    HitComparison cmp;
    for (size_t i = 0; i < rays.size(); ++i) {
      if (flags == " --any-hit") {  // any hit: hit exactly when the reference does (edges aside)
        bool ref_hit = ref[i].prim != gpu::HIT_NONE && ref[i].margin > 1e-6;
        if (ref_hit) EXPECT_NE(hits[i].prim, gpu::HIT_NONE) << "ray " << i;
      } else {
        compare_hit(positions, rays[i], hits[i], ref[i], cmp);
      }
    }
    if (flags != " --any-hit") EXPECT_TRUE(cmp.exact()) << flags << ": " << cmp.summary();
  }
}

TEST(Cli, RenderWritesPngAndReportsSizeAndTime) {
  std::string out = temp_path("default.png");
  RunResult r = run_vkrt("render -o " + out + " --width 64 --height 40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(out + ": 64x40"), std::string::npos) << r.output;
  std::ifstream png(out, std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

// Float output with every AOV: the colour file matches the PNG of the same
// render within one sRGB step, and the AOVs say what the centre rays saw.
TEST(Cli, RenderWritesFloatImageAndAovs) {
  std::string exr = temp_path("aov.exr"), png = temp_path("aov.png"), json = temp_path("aov.json");
  std::string opts = " --width 48 --height 32 --spp 4 --sampler r2 --filter tent --ao 2";
  RunResult r = run_vkrt("render -o " + exr + opts + " --aov depth,normal,primid,heat --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(run_vkrt("render -o " + png + opts + " --tonemap clamp").exit_code, 0);  // the PNG: the EXR encoded
  Image colour = read_image(exr), encoded = read_image(png);
  ASSERT_EQ(colour.pixels.size(), size_t(48 * 32));
  for (size_t i = 0; i < colour.pixels.size(); ++i)
    EXPECT_NEAR(linear_to_srgb8(colour.pixels[i].x), linear_to_srgb8(encoded.pixels[i].x), 1) << i;
  Image prim = read_image(temp_path("aov.primid.exr")), depth = read_image(temp_path("aov.depth.exr"));
  Image heat = read_image(temp_path("aov.heat.exr")), normal = read_image(temp_path("aov.normal.exr"));
  size_t hits = 0;
  for (size_t i = 0; i < prim.pixels.size(); ++i) {
    float id = prim.pixels[i].x;
    bool hit = id >= 0.0f;
    hits += hit;
    EXPECT_EQ(id, std::floor(id));
    EXPECT_EQ(hit, std::isfinite(depth.pixels[i].x)) << i;
    EXPECT_GE(heat.pixels[i].x, 1.0f);
    if (hit) EXPECT_NEAR(glm::length(glm::vec3(normal.pixels[i])), 1.0f, 1e-4f);
  }
  EXPECT_GT(hits, prim.pixels.size() / 2);
  // The .exr also holds every AOV as a layer, with the separate files' values.
  uint32_t w = 0, h = 0;
  auto layers = read_exr_channels(exr, w, h);
  for (const char* name : {"R", "G", "B", "A", "depth.Y", "normal.X", "normal.Y", "normal.Z", "primid.Y", "heat.Y"})
    ASSERT_TRUE(layers.count(name)) << name;
  EXPECT_EQ(layers.size(), 10u);
  for (size_t i = 0; i < colour.pixels.size(); ++i) {
    ASSERT_EQ(layers["R"][i], colour.pixels[i].x);
    ASSERT_EQ(layers["normal.Y"][i], normal.pixels[i].y);
    ASSERT_EQ(layers["primid.Y"][i], prim.pixels[i].x);
    if (std::isfinite(depth.pixels[i].x)) ASSERT_EQ(layers["depth.Y"][i], depth.pixels[i].x);
  }
  std::ifstream in(json);
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["spp"], 4);
  EXPECT_EQ(j["sampler"], "r2");
  EXPECT_EQ(j["primary_rays"], 48 * 32 * 4);
  EXPECT_GT(j["shadow_rays"].get<uint64_t>(), 0u);
  // The box's only light is its emissive ceiling: --ao belongs to the
  // default light, so it traces nothing here, and the render says so.
  EXPECT_EQ(j["ao_rays"].get<uint64_t>(), 0u);
  EXPECT_GT(j["bounce_rays"].get<uint64_t>(), 0u) << "MIS: the BSDF's rays that may find the ceiling light";
  EXPECT_NE(r.output.find("vkrt: lit by 2 emissive triangles (--ao is the default light's and traces nothing here)\n"),
            std::string::npos)
      << r.output;

  RunResult bad = run_vkrt("render --sampler halton");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("unknown sampler 'halton'"), std::string::npos) << bad.output;
  EXPECT_EQ(run_vkrt("render --aov bogus").exit_code, 1);
  EXPECT_EQ(run_vkrt("render -o x.jpg").exit_code, 1);
  EXPECT_EQ(run_vkrt("render --spp 0").exit_code, 1);
}

TEST(Cli, ErrorsNameTheFileAndExitNonZero) {
  std::string bad = temp_path("bad.gltf");
  std::ofstream(bad) << "{ this is not json";
  RunResult r = run_vkrt("render " + bad + " -o " + temp_path("x.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(bad), std::string::npos) << r.output;

  RunResult missing = run_vkrt("render /nonexistent/scene.glb");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/scene.glb"), std::string::npos) << missing.output;

  std::string odd = temp_path("odd.bin");
  std::ofstream(odd) << "12345";  // not a multiple of 32 bytes
  RunResult rays = run_vkrt("trace " + bad + " --rays " + odd + " --hits " + temp_path("h.bin"));
  EXPECT_EQ(rays.exit_code, 1);
  EXPECT_NE(rays.output.find(odd), std::string::npos) << rays.output;

  EXPECT_EQ(run_vkrt("render --width 0").exit_code, 1);
  EXPECT_EQ(run_vkrt("render --builder nonsense").exit_code, 1);
  EXPECT_EQ(run_vkrt("frobnicate").exit_code, 2);
}

TEST(Cli, InfoListsDevicesAndDeviceSelectionReportsMisses) {
  RunResult info = run_vkrt("info");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("subgroup size"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("* [0]"), std::string::npos) << info.output;
  RunResult by_index = run_vkrt("render -o " + temp_path("d.png") + " --width 8 --height 8 --device 0");
  EXPECT_EQ(by_index.exit_code, 0) << by_index.output;
  RunResult none = run_vkrt("render --device no-such-gpu");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.output.find("no Vulkan device matches --device 'no-such-gpu'"), std::string::npos) << none.output;
}

// Problems of one `vkrt bench` record: a field missing or of the wrong type.
// vkrt builders must have every figure; references (Embree, the driver) have
// every key, null where it does not apply.
std::vector<std::string> bench_record_problems(const nlohmann::json& rec) {
  std::vector<std::string> problems;
  auto check = [&](const nlohmann::json& obj, const std::string& key, const char* type, bool ok) {
    if (!obj.contains(key)) problems.push_back(key + " missing");
    else if (!ok) problems.push_back(key + " is not " + type + ": " + obj[key].dump());
  };
  auto number = [&](const nlohmann::json& obj, const std::string& key, bool nullable) {
    check(obj, key, "a number", obj.contains(key) && (obj[key].is_number() || (nullable && obj[key].is_null())));
  };
  auto count = [&](const std::string& key) {
    check(rec, key, "a count", rec.contains(key) && rec[key].is_number_unsigned());
  };
  for (const char* key : {"scene", "builder", "kind"})
    check(rec, key, "a string", rec.contains(key) && rec[key].is_string());
  if (!problems.empty()) return problems;
  count("triangles");
  if (rec.contains("skipped")) return problems;
  const bool ours = rec["kind"] != "reference";
  for (const char* key : {"build_ms", "build_ms_min", "build_ms_max"}) number(rec, key, false);
  for (const char* key : {"bytes", "sah_ratio", "nodes_per_ray", "tris_per_ray"}) number(rec, key, !ours);
  for (const char* key : {"false_miss", "false_hit", "wrong_prim"}) count(key);
  check(rec, "mrays", "an object", rec.contains("mrays") && rec["mrays"].is_object());
  const bool traced = ours || rec["builder"] == "driver-as" || rec["builder"] == "driver-as-sorted" ||
                      rec["builder"].get<std::string>().starts_with("embree");
  if (traced && rec.contains("mrays") && rec["mrays"].is_object())
    for (const char* set : {"primary", "shadow", "diffuse"}) number(rec["mrays"], set, false);
  if (rec["builder"].get<std::string>().starts_with("embree")) number(rec, "threads", false);
  return problems;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += "\n  " + i;
  return out;
}

TEST(Cli, BenchJsonHasEveryFieldAndNoFalseMisses) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  std::string dir = test::shared_scenes_dir(), json = temp_path("bench.json");
  RunResult r = run_vkrt("bench " + dir + "/khronos-Duck/Duck.glb " + dir + "/khronos-Avocado/Avocado.glb --reps 1 --size 48x32 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_TRUE(records.is_array());
  std::set<std::string> builders;
  for (const auto& rec : records) {
    EXPECT_EQ(joined(bench_record_problems(rec)), "") << rec.dump();
    if (!rec.contains("builder") || !rec.contains("kind")) continue;
    const std::string builder = rec["builder"];
    builders.insert(builder);
    if (rec["kind"] == "reference") continue;
    EXPECT_FALSE(rec.contains("skipped")) << rec.dump();
    EXPECT_EQ(rec.value("false_miss", 1u), 0u) << builder << ": " << rec["per_rays"].dump();
    EXPECT_EQ(rec.value("false_hit", 1u), 0u) << builder << ": " << rec["per_rays"].dump();
    EXPECT_EQ(rec.value("wrong_prim", 1u), 0u) << builder << ": " << rec["per_rays"].dump();
    EXPECT_GT(rec["mrays"].value("primary", 0.0), 0.0) << builder;
    // Every layout of every builder is traced, each with a real render frame
    // (the default access is the render pass's own), all six ray sets.
    EXPECT_TRUE(rec["layout"] == "bvh2" || rec["layout"] == "bvh4" || rec["layout"] == "bvh8") << rec.dump();
    ASSERT_TRUE(rec.contains("render_frame")) << builder << " " << rec["layout"];
    EXPECT_EQ(rec["render_frame"]["rays"].get<uint64_t>() >= 48u * 32u, true) << rec["render_frame"].dump();
    EXPECT_GT(rec["render_frame"]["mrays"].get<double>(), 0.0);
    EXPECT_EQ(rec["mrays"].size(), 6u) << rec["mrays"].dump();
    if (rec["layout"] != "bvh2") EXPECT_GT(rec["encode_ms"].get<double>(), 0.0) << rec.dump();
    if (builder == "sah-sweep") EXPECT_DOUBLE_EQ(rec["sah_ratio"].get<double>(), 1.0);
  }
  for (BuilderKind kind : all_builders()) EXPECT_TRUE(builders.count(builder_name(kind))) << builder_name(kind);
  EXPECT_TRUE(builders.count("driver-as")) << "the driver's structures: recorded, or skipped with the reason";
#ifdef VKRT_HAVE_EMBREE
  EXPECT_TRUE(builders.count("embree-medium"));
#else
  EXPECT_NE(r.output.find("embree: skipped"), std::string::npos) << r.output;
#endif
}

// The checker above catches a missing field, a wrong type and a missing ray set.
TEST(Cli, BenchRecordCheckerFindsProblems) {
  nlohmann::json good = {{"scene", "s"}, {"builder", "lbvh"}, {"kind", "gpu"}, {"triangles", 12u},
                         {"build_ms", 1.0}, {"build_ms_min", 1.0}, {"build_ms_max", 1.0}, {"bytes", 64u},
                         {"sah_ratio", 1.2}, {"nodes_per_ray", 3.0}, {"tris_per_ray", 1.0}, {"false_miss", 0u},
                         {"false_hit", 0u}, {"wrong_prim", 0u},
                         {"mrays", {{"primary", 1.0}, {"shadow", 1.0}, {"diffuse", 1.0}}}};
  EXPECT_EQ(joined(bench_record_problems(good)), "");
  nlohmann::json missing = good;
  missing.erase("sah_ratio");
  EXPECT_NE(joined(bench_record_problems(missing)), "");
  nlohmann::json wrong = good;
  wrong["false_miss"] = "0";
  EXPECT_NE(joined(bench_record_problems(wrong)), "");
  nlohmann::json no_set = good;
  no_set["mrays"].erase("diffuse");
  EXPECT_NE(joined(bench_record_problems(no_set)), "");
  nlohmann::json null_ours = good;
  null_ours["bytes"] = nullptr;
  EXPECT_NE(joined(bench_record_problems(null_ours)), "");
}

TEST(Cli, BuildStatsJsonHasEveryField) {
  if (!test::shared_scenes_present()) GTEST_SKIP() << "../shared/scenes absent: " << test::shared_scenes_dir();
  std::string scene = test::shared_scenes_dir() + "/khronos-Duck/Duck.glb", json = temp_path("stats.json");
  RunResult r = run_vkrt("build-stats " + scene + " procedural:spheres:3000 --reps 1 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 2u * all_builders().size());
  for (const auto& rec : records) {
    for (const char* field : {"scene", "builder", "triangles", "gpu_ms", "host_ms", "passes", "nodes", "depth", "bytes",
                              "sah_cost", "sah_ratio", "gpu_ms_min", "gpu_ms_max", "host_ms_min", "host_ms_max"})
      EXPECT_TRUE(rec.contains(field)) << field << " missing in " << rec.dump();
    std::string builder = rec["builder"];
    uint32_t triangles = rec["triangles"];
    if (builder == "sah-sweep") EXPECT_DOUBLE_EQ(rec["sah_ratio"].get<double>(), 1.0);
    const BuilderInfo& info = builder_info(parse_builder(builder));
    if (info.gpu) {
      if (info.max_leaf_size == 1) EXPECT_EQ(rec["nodes"].get<uint32_t>(), triangles - 1);
      else EXPECT_LE(rec["nodes"].get<uint32_t>(), triangles - 1);  // collapsed leaves
      EXPECT_GT(rec["gpu_ms"].get<double>(), 0.0);
      std::vector<const char*> passes = {"bounds", "morton"};
      if (info.hierarchy == LbvhHierarchy::SinglePass) passes.push_back("single_pass");
      else if (info.hierarchy == LbvhHierarchy::Hploc) passes.push_back("hploc");
      else passes.insert(passes.end(), {"karras", "fit_boxes"});
      for (const char* pass : passes) EXPECT_TRUE(rec["passes"].contains(pass)) << builder << ": " << pass;
    }
    EXPECT_GE(rec["sah_ratio"].get<double>(), builder == "sah-sweep" ? 1.0 : 0.5);
  }
}

// The validation layers are on in tests and their messages are captured
// (test_main.cpp fails the process on any): provoke one on a private context.
TEST(Validation, MessagesAreCaptured) {
  ContextOptions options;
  options.validation = true;
  Context ctx(options);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 64;
  info.usage = 0;  // invalid: VUID-VkBufferCreateInfo-usage-requiredbitmask
  VkBuffer buffer = VK_NULL_HANDLE;
  vkCreateBuffer(ctx.device(), &info, nullptr, &buffer);
  if (buffer) vkDestroyBuffer(ctx.device(), buffer, nullptr);
  auto messages = ctx.instance().take_validation_messages();
  ASSERT_FALSE(messages.empty());
  EXPECT_NE(messages[0].find("usage"), std::string::npos) << messages[0];
}

}  // namespace
}  // namespace vkrt
