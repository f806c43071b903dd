// --instances on the command line (docs/commands.md): build-stats reports an
// instanced scene flattened and in two levels, each level beside the totals;
// vkrt trace gives the same hits both ways (ray by ray against the
// reference: tests/test_two_level.cpp); the renderer refuses two levels;
// the load line says which form is traced.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

TEST(CliInstances, TheRendererRefusesTwoLevels) {
  RunResult r = run_vkrt("render procedural:forest:2 -o " + temp_path("forest.png") + " --instances two-level");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--instances two-level: this command renders the flattened scene"), std::string::npos)
      << r.output;
  RunResult bad = run_vkrt("build-stats procedural:forest:2 --reps 1 --instances twolevel");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("'twolevel' is none of auto, flatten, two-level"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace vkrt
