// --instances on the command line (docs/commands.md): build-stats reports an
// instanced scene flattened and in two levels, each level beside the totals;
// vkrt trace gives the same hits both ways (ray by ray against the
// reference: tests/test_two_level.cpp); the renderer renders two levels,
// a billion instanced triangles included; the load line says which form is
// traced.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "io/binary_files.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

using test::RunResult;
using test::run_vkrt;
using test::temp_path;

TEST(CliInstances, BuildStatsReportsBothFormsAndEachLevel) {
  const std::string json = temp_path("instances-stats.json");
  RunResult r = run_vkrt("build-stats procedural:forest:3 --builder lbvh,sah-binned --reps 1 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("two levels: 1 distinct meshes, 3 instances"), std::string::npos) << r.output;
  std::ifstream in(json);
  const nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 4u);  // each builder flattened, then in two levels
  const uint64_t tree = forest_tree_triangles();
  for (const auto& rec : records) {
    ASSERT_TRUE(rec.contains("instances_mode")) << rec.dump();
    EXPECT_EQ(rec["triangles"].get<uint64_t>(), 3 * tree);
    if (rec["instances_mode"] == "flatten") continue;
    EXPECT_EQ(rec["instances_mode"], "two-level");
    EXPECT_EQ(rec["instances"].get<uint64_t>(), 3u);
    EXPECT_EQ(rec["bytes"].get<uint64_t>(), rec["bottom"]["bytes"].get<uint64_t>() + rec["top"]["bytes"].get<uint64_t>());
    EXPECT_EQ(rec["bottom"]["triangles"].get<uint64_t>(), tree);  // the tree once
    EXPECT_EQ(rec["top"]["nodes"].get<uint64_t>(), 2u);           // the LBVH of 3 boxes
    EXPECT_EQ(rec["top"]["instances"].get<uint64_t>(), 3u);
    EXPECT_GT(rec["top"]["gpu_ms"].get<double>(), 0.0);
  }
  // The flattened tree has every instance's triangles, two levels one copy.
  EXPECT_LT(records[1]["bytes"].get<double>(), 0.4 * records[0]["bytes"].get<double>());
}

TEST(CliInstances, TraceGivesTheFlattenedHitsInTwoLevels) {
  const std::string prefix = temp_path("forest-rays");
  RunResult rays = run_vkrt("rays procedural:forest:4 -o " + prefix + " --size 64");
  ASSERT_EQ(rays.exit_code, 0) << rays.output;
  std::vector<std::vector<gpu::Hit>> hits;
  for (const char* mode : {"flatten", "two-level"}) {
    const std::string out = temp_path(std::string("forest-") + mode + ".hits");
    RunResult r = run_vkrt("trace procedural:forest:4 --rays " + prefix + ".closeup.rays --hits " + out +
                           " --instances " + mode);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const bool two = std::string(mode) == "two-level";
    EXPECT_EQ(r.output.find("two levels: 1 distinct meshes, 4 instances") != std::string::npos, two) << r.output;
    if (two) EXPECT_NE(r.output.find("under a bvh2 of 4 instances"), std::string::npos) << r.output;
    hits.push_back(read_hits(out));
  }
  ASSERT_EQ(hits[0].size(), hits[1].size());
  size_t hit = 0, same = 0;
  for (size_t i = 0; i < hits[0].size(); ++i) {
    hit += hits[0][i].prim != gpu::HIT_NONE;
    same += hits[0][i].prim == hits[1][i].prim;
  }
  EXPECT_GT(hit, hits[0].size() / 10);
  EXPECT_GE(same, hits[0].size() - hits[0].size() / 1000);  // ties and edges apart
}

// vkrt render takes two levels where trace does: the same image as the
// flattened scene's (the pixel comparison is tests/test_two_level_render.cpp),
// the JSON saying which; the commands that read the flattened scene refuse
// --instances two-level.
TEST(CliInstances, TheRendererRendersTwoLevels) {
  std::vector<Image> images;
  for (const char* mode : {"flatten", "two-level"}) {
    const std::string png = temp_path(std::string("forest-") + mode + ".png");
    const std::string json = temp_path(std::string("forest-") + mode + ".json");
    RunResult r = run_vkrt("render procedural:forest:2 -o " + png + " --size 64x48 --spp 2 --instances " + mode +
                           " --json " + json);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const bool two = std::string(mode) == "two-level";
    EXPECT_EQ(r.output.find("bottom levels under a bvh2 of 2 instances") != std::string::npos, two) << r.output;
    std::ifstream in(json);
    const nlohmann::json rec = nlohmann::json::parse(in);
    EXPECT_EQ(rec["levels"].get<int>(), two ? 2 : 1);
    EXPECT_EQ(rec["triangles"].get<uint64_t>(), 2 * forest_tree_triangles());
    images.push_back(read_png(png));
  }
  ASSERT_EQ(images[0].pixels.size(), images[1].pixels.size());
  size_t same = 0;
  for (size_t i = 0; i < images[0].pixels.size(); ++i) same += images[0].pixels[i] == images[1].pixels[i];
  EXPECT_GE(same, images[0].pixels.size() * 99 / 100);  // 8-bit pixels: rounding at edges apart
  RunResult grid = run_vkrt("render procedural:forest:2 -o " + temp_path("forest-grid.png") +
                            " --size 32x24 --spp 1 --structure grid");
  ASSERT_EQ(grid.exit_code, 0) << grid.output;
  EXPECT_NE(grid.output.find("--structure grid renders the flattened scene"), std::string::npos) << grid.output;
  RunResult rays = run_vkrt("rays procedural:forest:2 -o " + temp_path("forest-refused") + " --instances two-level");
  EXPECT_EQ(rays.exit_code, 1) << rays.output;
  EXPECT_NE(rays.output.find("--instances two-level: this command reads the flattened scene"), std::string::npos)
      << rays.output;
  RunResult bad = run_vkrt("build-stats procedural:forest:2 --reps 1 --instances twolevel");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("'twolevel' is none of auto, flatten, two-level"), std::string::npos) << bad.output;
}

// Item 3: 10^9 instanced triangles (10,180 trees of 98,240) render on
// lavapipe, in two levels (the scene has no flattened form): the image
// shows trees, not only the background.
TEST(CliInstances, ABillionInstancedTrianglesRender) {
  const std::string png = temp_path("forest-1e9.png"), json = temp_path("forest-1e9.json");
  RunResult r = run_vkrt("render procedural:forest:10180 -o " + png + " --size 48x32 --spp 1 --json " + json +
                         " --eye -4,5,-4 --look-at 40,0,40");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json);
  const nlohmann::json rec = nlohmann::json::parse(in);
  EXPECT_EQ(rec["triangles"].get<uint64_t>(), 10180 * forest_tree_triangles());
  EXPECT_GE(rec["triangles"].get<uint64_t>(), uint64_t(1000000000));
  EXPECT_EQ(rec["levels"].get<int>(), 2);
  const Image image = read_png(png);
  size_t background = 0;
  for (const glm::vec4& p : image.pixels) background += p == image.pixels[0];
  EXPECT_LT(background, image.pixels.size() * 3 / 4) << "the trees cover part of the image";
  EXPECT_GT(background, 0u) << "the sky shows above the forest";
}
}  // namespace
}  // namespace vkrt
