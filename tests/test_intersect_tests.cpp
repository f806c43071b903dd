// The traversal's ray/triangle and ray/box tests (--tri-test, --box-test):
// the exact defaults leak nowhere on the hard cases, the fast variants are
// what the kernels run when asked for, and vkrt bench --numerics measures
// them side by side.
#include <algorithm>
#include <cstring>
#include <set>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gpu/build_bvh.hpp"
#include "gpu/intersect_tests.hpp"
#include "gpu/trace_pass.hpp"
#include "ref/brute_force.hpp"
#include "ref/numerics_cases.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

Scene scene_of(const NumericsCase& c) {
  Scene s;
  s.positions = c.positions;
  s.material_ids.assign(s.positions.size() / 3, 0);
  return s;
}

// Rays that must hit (through the interior of a closed surface) and miss.
size_t leaks(const NumericsCase& c, const std::vector<Hit>& hits) {
  size_t n = 0;
  for (size_t i = 0; i < hits.size(); ++i) n += c.must_hit[i] && hits[i].prim == gpu::HIT_NONE;
  return n;
}

size_t differing_hits(const std::vector<Hit>& a, const std::vector<Hit>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(Hit)) != 0;
  return n;
}

const NumericsCase& find_case(const std::vector<NumericsCase>& cases, const std::string& name) {
  for (const NumericsCase& c : cases)
    if (c.name == name) return c;
  throw Error("no numerics case " + name);
}

TEST(IntersectTests, NamesParseAndUnknownOnesAreRefused) {
  EXPECT_EQ(parse_triangle_test("watertight"), TriangleTest::Watertight);
  EXPECT_EQ(parse_triangle_test("moller"), TriangleTest::Moller);
  EXPECT_EQ(parse_box_test("robust"), BoxTest::Robust);
  EXPECT_EQ(parse_box_test("fast"), BoxTest::Fast);
  EXPECT_THROW(parse_triangle_test("woop"), Error);
  EXPECT_THROW(parse_box_test("slab"), Error);
  EXPECT_TRUE(IntersectTests{}.exact());
  test::RunResult r = test::run_vkrt("trace procedural:spheres:2000 --rays x --hits y --tri-test plucker");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--tri-test: unknown triangle test 'plucker' (known: watertight, moller)"), std::string::npos) << r.output;
  r = test::run_vkrt("render --box-test kay -o /tmp/vkrt-box-test-refused.png");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--box-test: unknown box test 'kay' (known: robust, fast)"), std::string::npos) << r.output;
}

// Every hard case, every layout: the default tests are exact (zero leaks,
// zero false hits, zero wrong primitives against the double reference).
TEST(IntersectTests, TheExactTestsLeakNowhereOnTheHardCases) {
  TracePass pass(test::context());
  for (const NumericsCase& c : numerics_cases()) {
    const std::vector<RefHit> ref = trace_reference_bvh(c.positions, c.rays);
    for (test::BvhConfig config : {test::BvhConfig{BuilderKind::Lbvh30, Accel::Bvh2},
                                   test::BvhConfig{BuilderKind::Lbvh63, Accel::Bvh8}}) {
      SCOPED_TRACE(c.name + " " + config.name());
      const BuiltBvh built = test::build_config(scene_of(c), config);
      const TraceResult t = pass.trace(built.gpu, c.rays, false);
      EXPECT_EQ(leaks(c, t.hits), 0u);
      HitComparison cmp;
      for (size_t i = 0; i < c.rays.size(); ++i) compare_hit(c.positions, c.rays[i], t.hits[i], ref[i], cmp);
      EXPECT_TRUE(cmp.exact()) << cmp.summary();
    }
  }
}

// Moller-Trumbore leaks through the split square's shared vertices and
// edges (74 of its 40k rays on lavapipe), where the watertight test leaks
// nowhere: the specialization constant reaches the kernel.
TEST(IntersectTests, MollerLeaksThroughSharedEdgesWhereWatertightDoesNot) {
  const std::vector<NumericsCase> cases = numerics_cases();
  const NumericsCase& c = find_case(cases, "split-square");
  ASSERT_GT(std::count(c.must_hit.begin(), c.must_hit.end(), uint8_t(1)), 30000);
  const BuiltBvh built = test::build_config(scene_of(c), {BuilderKind::Lbvh30, Accel::Bvh2});
  const TraceResult exact = TracePass(test::context()).trace(built.gpu, c.rays, false);
  const TraceResult moller =
      TracePass(test::context(), {TriangleTest::Moller, BoxTest::Robust}).trace(built.gpu, c.rays, false);
  EXPECT_EQ(leaks(c, exact.hits), 0u);
  EXPECT_GT(leaks(c, moller.hits), 0u);
  // The same boxes: the same nodes visited, ray for ray in total.
  EXPECT_EQ(nodes_visited(moller.stats), nodes_visited(exact.stats));
}

// The plain slab test on rays straight down (direction x and y exactly 0):
// 1/0 = inf, and fma(lo, inf, -o * inf) is NaN, so the x and y slabs say
// nothing. What a device's min/max make of NaN differs (lavapipe's drop
// it: every box is entered, 15x the nodes); either way the kernel behaves
// differently from the robust one, which the test checks.
TEST(IntersectTests, TheFastBoxTestRunsWhenAskedFor) {
  const std::vector<NumericsCase> cases = numerics_cases();
  const NumericsCase& c = find_case(cases, "split-square");
  const BuiltBvh built = test::build_config(scene_of(c), {BuilderKind::Lbvh30, Accel::Bvh2});
  const TraceResult robust = TracePass(test::context()).trace(built.gpu, c.rays, false);
  const TraceResult fast =
      TracePass(test::context(), {TriangleTest::Watertight, BoxTest::Fast}).trace(built.gpu, c.rays, false);
  EXPECT_TRUE(nodes_visited(fast.stats) != nodes_visited(robust.stats) || differing_hits(fast.hits, robust.hits) > 0)
      << nodes_visited(fast.stats) << " nodes visited either way";
}

// vkrt render takes the options, says what it ran and records it.
TEST(IntersectTests, RenderTakesTheOptionsAndRecordsThem) {
  test::RunResult r = test::run_vkrt("render procedural:spheres:3000 --width 32 --height 24 --spp 1 --tri-test moller "
                                     "--box-test fast -o " + test::temp_path("moller.exr") + " --json " + test::temp_path("moller.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("traversal tests: moller triangles, fast boxes"), std::string::npos) << r.output;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(test::temp_path("moller.json")));
  EXPECT_EQ(j["tri_test"], "moller") << j.dump();
  EXPECT_EQ(j["box_test"], "fast") << j.dump();
}

// bench --numerics: every variant for each builder, on the cases asked for.
TEST(IntersectTests, BenchNumericsRecordsEveryVariant) {
  test::RunResult r = test::run_vkrt("bench --numerics --cases face-plane,cube-planes --builders lbvh --reps 1 --json " +
                                     test::temp_path("numerics.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = nlohmann::json::parse(std::ifstream(test::temp_path("numerics.json")));
  ASSERT_EQ(j.size(), 8u);
  std::set<std::string> variants;
  for (const auto& rec : j) {
    EXPECT_EQ(rec["mode"], "numerics");
    EXPECT_EQ(rec["builder"], "lbvh");
    EXPECT_GT(rec["mrays"].get<double>(), 0.0);
    variants.insert(rec["case"].get<std::string>() + " " + rec["tri_test"].get<std::string>() + " " +
                    rec["box_test"].get<std::string>());
    if (rec["tri_test"] == "watertight" && rec["box_test"] == "robust") {
      EXPECT_EQ(rec["leaks"], 0u) << rec.dump();
      EXPECT_TRUE(rec["exact"].get<bool>()) << rec.dump();
      EXPECT_EQ(rec["mrays_vs_exact"], 1.0);
    }
  }
  EXPECT_EQ(variants.size(), 8u);
  r = test::run_vkrt("bench --numerics --cases split-squares");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--cases: unknown case 'split-squares' (known: split-square,"), std::string::npos) << r.output;
  r = test::run_vkrt("bench --numerics --tri-test moller");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--numerics measures every --tri-test and --box-test"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vkrt
