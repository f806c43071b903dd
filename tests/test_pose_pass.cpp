// Issue 23, item 4 (the GPU part): a deforming glTF scene posed per frame
// on the GPU (gpu/pose_pass.hpp) against the CPU's double-precision pose
// (scene/deformation.hpp), every corner, at several times; the CPU pose
// against the loader's own `--time T` load, exactly; and a refit of the
// posed triangles that traces like a fresh build of the loader's scene.
// The scene exercises the tricky rules at once: a cubic-spline morph
// weight, a rotation whose keys flip the quaternion's sign, a channel
// that ends early, two joint sets, weights that do not sum to 1, two skins
// sharing joints, and a mirrored rigid instance that moves.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "bvh/lbvh_reference.hpp"
#include "bvh/metrics.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/bvh_sah_pass.hpp"
#include "gpu/deforming_accel.hpp"
#include "gpu/level_refit.hpp"
#include "gpu/lbvh_builder.hpp"
#include "gpu/pose_pass.hpp"
#include "gpu/refit_pass.hpp"
#include "gpu/rigid_instances.hpp"
#include "gpu/two_level_accel.hpp"
#include "scene/instances.hpp"
#include "scene/procedural.hpp"
#include "deforming_doc.hpp"
#include "test_loader_doc.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"
#include "triangle.h"

namespace loader_test {
namespace {

using glm::dvec3;

// The bound on |GPU - double| per axis, derived for the pass's float
// arithmetic (u = 2^-24): with T morph terms of magnitude A = |rest| +
// sum |w_t delta_t| and K joints, M~ = sum_k |w_k| |M_k| / |sum_k w_k|:
// the morph sum is within 3T u A, the joints' matrices round by u, their
// blend by (K + 1) u, the 4-term dot by 4u, the weights' sum by K u and the
// division by u, each of M~ (A, 1); so (2K + 7 + 3T) u M~ (A, 1), doubled
// for the second-order terms.
dvec3 pose_bound(const vkrt::Deformation& d, const vkrt::DeformPose& pose, uint32_t vertex) {
  const vkrt::gpu::GpuDeformVertex& v = d.vertices[vertex];
  dvec3 a = glm::abs(dvec3(v.rest));
  int terms = 0;
  for (uint32_t t = 0; t < v.morph.y; ++t) {
    const double w = pose.weights[v.morph.z + t];
    if (w == 0) continue;
    a += std::abs(w) * glm::abs(dvec3(d.deltas[v.morph.x + t]));
    ++terms;
  }
  glm::dmat4 m(0.0);
  double sum = 0;
  int joints = 0;
  for (int set = 0; set < 2; ++set)
    for (int k = 0; k < 4; ++k) {
      const double w = set == 0 ? v.weights0[k] : v.weights1[k];
      if (w == 0) continue;
      const glm::dmat4& j = pose.matrices[set == 0 ? v.joints0[k] : v.joints1[k]];
      for (int c = 0; c < 4; ++c) m[c] += std::abs(w) * glm::abs(j[c]);
      sum += w;
      ++joints;
    }
  const double u = std::ldexp(1.0, -24);
  if (sum == 0) return dvec3(3 * terms * u) * a;
  const dvec3 scaled = dvec3(m * glm::dvec4(a, 1.0)) / std::abs(sum);
  return 2.0 * (2 * joints + 7 + 3 * terms) * u * scaled;
}

double ulp_of(dvec3 v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z), double(FLT_MIN)});
  return std::ldexp(1.0, std::ilogb(m) - 23);
}

// The file loaded with its deformation kept.
vkrt::Scene load_deforming(const std::string& path) {
  vkrt::GltfLoadOptions keep;
  keep.deformation = true;
  return vkrt::load_gltf(path, keep);
}

class PosePass : public LoaderTest {};

TEST_F(PosePass, GpuPoseIsWithinTheDerivedBoundOfTheDoublePoseAtEveryCorner) {
  const std::string path = write("deforming.gltf", DeformingDoc().text());
  const vkrt::Scene scene = load_deforming(path);
  ASSERT_TRUE(scene.deformation);
  const vkrt::Deformation& d = *scene.deformation;
  ASSERT_EQ(d.triangle_count(), scene.triangle_count());
  EXPECT_EQ(d.skinned_instances, 2u);
  EXPECT_EQ(d.morphed_instances, 3u);
  EXPECT_EQ(d.matrix_count, 7u);  // two skins of 3 joints, one rigid node
  EXPECT_EQ(d.animation, "animation 0 'wave'");
  EXPECT_EQ(d.start, 0.0);
  EXPECT_EQ(d.end, 2.0);

  vkrt::Context& context = vkrt::test::context();
  vkrt::PosePass pass(context);
  vkrt::PoseInputs inputs = pass.upload(d);
  vkrt::Buffer triangles = vkrt::make_triangle_buffer(context, d.triangle_count());
  ASSERT_TRUE(d.normals);
  vkrt::Buffer normals(context, 3 * uint64_t(d.triangle_count()) * sizeof(glm::vec4), vkrt::STORAGE_USAGE,
                       vkrt::MemoryKind::DeviceLocal);
  double worst_ulps = 0, worst_of_bound = 0;
  for (double t : {0.0, 0.3, 0.75, 1.0, 1.5, 2.0, 5.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const vkrt::DeformPose pose = d.pose_at(t);
    const std::vector<dvec3> want = vkrt::pose_corners(d, pose);
    // The CPU pose is the loader's: `--time t` loads these very positions.
    vkrt::GltfLoadOptions at;
    at.deformation = true;
    at.time = t;
    const vkrt::Scene loaded = vkrt::load_gltf(path, at);
    ASSERT_EQ(loaded.positions.size(), want.size());
    size_t differ = 0;
    for (size_t c = 0; c < want.size(); ++c) differ += loaded.positions[c] != glm::vec3(want[c]);
    EXPECT_EQ(differ, 0u) << "corners where the deformation's double pose is not the loader's";
    if (t == 0.3) EXPECT_NE(loaded.positions, scene.positions) << "the scene does not move";

    pass.pose(inputs, pose, triangles, nullptr, &normals);
    const auto got = vkrt::download<vkrt::gpu::GpuTriangle>(context, triangles, d.triangle_count());
    // The normals: the loader's (double, then rounded) within float rounding of a unit vector.
    const auto got_normals = vkrt::download<glm::vec4>(context, normals, 3 * size_t(d.triangle_count()));
    ASSERT_EQ(loaded.normals.size(), got_normals.size());
    size_t bent = 0;
    for (size_t c = 0; c < got_normals.size(); ++c)
      bent += !(glm::dot(glm::dvec3(glm::vec3(got_normals[c])), glm::dvec3(loaded.normals[c])) > 1.0 - 1e-6);
    EXPECT_EQ(bent, 0u) << "corner normals off the loader's by more than float rounding";
    size_t outside = 0;
    for (uint32_t tri = 0; tri < d.triangle_count(); ++tri) {
      EXPECT_EQ(glm::floatBitsToUint(got[tri].v0.w), tri);
      for (int k = 0; k < 3; ++k) {
        const glm::vec4& g = k == 0 ? got[tri].v0 : k == 1 ? got[tri].v1 : got[tri].v2;
        const dvec3 w = want[3 * tri + k];
        const dvec3 err = glm::abs(dvec3(glm::vec3(g)) - w);
        const dvec3 bound = pose_bound(d, pose, d.corners[3 * tri + k]);
        for (int a = 0; a < 3; ++a) {
          if (err[a] > bound[a]) ++outside;
          if (bound[a] > 0) worst_of_bound = std::max(worst_of_bound, err[a] / bound[a]);
        }
        worst_ulps = std::max(worst_ulps, std::max({err.x, err.y, err.z}) / ulp_of(w));
      }
    }
    EXPECT_EQ(outside, 0u) << "corner axes beyond the derived bound";
  }
  std::printf("pose pass: worst corner %.2f ulp of its magnitude, %.3f of the derived bound\n", worst_ulps,
              worst_of_bound);
  RecordProperty("worst_ulps", std::to_string(worst_ulps));
}

// The posed triangles refit the frame-0 tree into one that traces the
// loader's scene at that time exactly, ray by ray (the refit's own
// exactness is test_refit.cpp's).
TEST_F(PosePass, RefitOfThePosedTrianglesTracesTheLoadedPose) {
  const std::string path = write("deforming.gltf", DeformingDoc().text());
  const vkrt::Scene scene = load_deforming(path);
  const vkrt::Deformation& d = *scene.deformation;
  vkrt::Context& context = vkrt::test::context();
  vkrt::PosePass pass(context);
  vkrt::PoseInputs inputs = pass.upload(d);
  vkrt::Buffer triangles = vkrt::make_triangle_buffer(context, d.triangle_count());
  pass.pose(inputs, d.pose_at(0.0), triangles);
  vkrt::BuiltBvh built =
      vkrt::build_gpu_bvh(context, triangles, d.triangle_count(), vkrt::BuilderKind::Lbvh30, path, nullptr, true);
  vkrt::RefitPass& refit = context.per_context<vkrt::RefitPass>();
  for (double t : {0.6, 1.7}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    pass.pose(inputs, d.pose_at(t), triangles);
    refit.refit(built.gpu, *built.refit_topology, triangles);
    // The scene the refitted tree holds: the GPU's posed triangles, traced against the double reference on them.
    const auto got = vkrt::download<vkrt::gpu::GpuTriangle>(context, triangles, d.triangle_count());
    std::vector<glm::vec3> posed;
    vkrt::Bounds box;
    for (const auto& tri : got)
      for (const glm::vec3 p : {glm::vec3(tri.v0), glm::vec3(tri.v1), glm::vec3(tri.v2)}) {
        posed.push_back(p);
        box.grow(p);
      }
    const std::vector<vkrt::gpu::Ray> rays = vkrt::test::random_rays(box, 3000, 11);
    const vkrt::HitComparison r = vkrt::test::expect_exact_trace(posed, built.gpu, rays);
    EXPECT_EQ(r.rays, rays.size());
  }
}

}  // namespace
}  // namespace loader_test

namespace vkrt {
namespace {

// The level-order refit against the bottom-up one (test_refit.cpp's, exact
// against the CPU reference): the same boxes, bit for bit, on a moving
// terrain, each tree refitted from frame 0's.
TEST(LevelRefit, EqualsTheBottomUpRefitBitForBit) {
  const std::string spec = "procedural:terrain:6000";
  const Scene frame0 = make_procedural_scene(spec);
  Context& context = test::context();
  BuiltBvh a = build_bvh(context, frame0, BuilderKind::Lbvh30, nullptr, true);
  BuiltBvh b = build_bvh(context, frame0, BuilderKind::Lbvh30, nullptr, true);
  const RefitLevels levels = make_refit_levels(context, b.gpu);
  EXPECT_GT(levels.levels.size(), 5u);
  const std::vector<uint32_t> leaf_order = download<uint32_t>(context, b.refit_topology->prim_ids, frame0.triangle_count());
  LevelRefitPass level_refit(context);
  for (float time : {0.5f, 1.0f}) {
    SCOPED_TRACE("time " + std::to_string(time));
    const Scene moved = make_procedural_scene(spec, time);
    Buffer input = upload_lbvh_input(context, moved.positions);
    context.per_context<RefitPass>().refit(a.gpu, *a.refit_topology, input);
    const auto leaf_triangles = triangles_in_order(lbvh::canonical_positions(moved.positions), leaf_order);
    upload_bytes(context, b.gpu.triangles, leaf_triangles.data(), leaf_triangles.size() * sizeof(leaf_triangles[0]));
    level_refit.refit(b.gpu, levels);
    const auto na = download<gpu::BvhNode>(context, a.gpu.nodes, a.gpu.node_count);
    const auto nb = download<gpu::BvhNode>(context, b.gpu.nodes, b.gpu.node_count);
    ASSERT_EQ(na.size(), nb.size());
    size_t differing = 0;
    for (size_t i = 0; i < na.size(); ++i) differing += std::memcmp(&na[i], &nb[i], sizeof(gpu::BvhNode)) != 0;
    EXPECT_EQ(differing, 0u) << "nodes whose boxes differ from the bottom-up refit's";
  }
}

// The rule's SAH cost on the GPU (gpu/bvh_sah_pass.hpp) against the
// metrics' double-precision walk of the tree read back: within the derived
// 4e-6 relative (checked at 1e-5), the same bits on a second run; on trees
// of every GPU builder and of a CPU one (uploaded: every node reachable
// too), with one triangle (a root leaf), more nodes than one workgroup
// holds, every triangle on one point (a root of area 0: ratios 1), and
// scenes 1e-17 and 4e17 times the unit (the first beyond float's areas:
// walked on the host).
TEST(BvhSah, EqualsTheMetricsCostOfTheTreeReadBack) {
  Context& context = test::context();
  BvhSahPass pass(context);
  std::vector<std::pair<std::string, Scene>> scenes;
  for (uint32_t n : {1u, 2u, 255u, 257u, 20000u}) {
    Scene s;
    s.positions = test::random_triangles(n, 40 + n, 0.1f);
    scenes.push_back({std::to_string(n) + " random triangles", std::move(s)});
  }
  Scene point;
  point.positions.assign(3 * 300, glm::vec3(1.5f, -2.0f, 0.25f));
  scenes.push_back({"300 triangles on one point", std::move(point)});
  for (float scale : {1e-17f, 4e17f}) {  // beyond float's areas (tiny: read back), and near the loaders' limit
    Scene s;
    for (const glm::vec3& p : test::random_triangles(2000, 77, 0.2f)) s.positions.push_back(p * scale);
    scenes.push_back({scale < 1 ? "2000 tiny triangles (x 1e-17)" : "2000 huge triangles (x 4e17)", std::move(s)});
  }
  scenes.push_back({"terrain", make_procedural_scene("procedural:terrain:6000")});
  for (const auto& [name, scene] : scenes)
    for (BuilderKind kind : {BuilderKind::Lbvh30, BuilderKind::Lbvh63, BuilderKind::Hploc, BuilderKind::SahSweep}) {
      SCOPED_TRACE(name + ", " + builder_name(kind));
      const BuiltBvh built = build_bvh(context, scene, kind);
      const double expected = compute_metrics(download_bvh(context, built.gpu)).sah_cost;
      const BvhSahCost a = pass.cost(built.gpu), b = pass.cost(built.gpu);
      EXPECT_GT(expected, 0.0);
      EXPECT_NEAR(a.cost, expected, 1e-5 * expected);
      EXPECT_EQ(a.host_fallback, name.find("tiny") != std::string::npos)
          << "the tiny scene, and only it, is walked on the host";
      EXPECT_EQ(std::memcmp(&a.cost, &b.cost, sizeof(double)), 0) << a.cost << " then " << b.cost;
    }
}

// The per-frame update (gpu/deforming_accel.hpp) over the deforming scene:
// after every update the tree traces the triangles it holds (the GPU's
// pose) exactly, ray by ray, whether the rule refitted or rebuilt it; a
// ratio of 1 rebuilds whenever the SAH cost grows, 100 never.
TEST(DeformingAccel, EveryUpdateTracesExactlyAndTheRuleRebuildsPastItsRatio) {
  loader_test::DeformingDoc doc;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vkrt_deforming_accel_" + std::to_string(::getpid()) + ".gltf")).string();
  std::ofstream(path) << doc.text();
  const Scene scene = loader_test::load_deforming(path);
  std::filesystem::remove(path);
  const Deformation& d = *scene.deformation;
  Context& context = test::context();
  for (double ratio : {1.0, 100.0}) {
    SCOPED_TRACE("ratio " + std::to_string(ratio));
    DeformingAccel accel(context, d, BuilderKind::Lbvh30, 0.0, ratio, path);
    uint32_t rebuilt = 0;
    for (double t : {0.25, 0.5, 0.9, 1.4, 2.0}) {
      SCOPED_TRACE("t = " + std::to_string(t));
      const FrameUpdate u = accel.update(t);
      rebuilt += u.rebuilt;
      if (!u.rebuilt) EXPECT_LE(u.sah, ratio * u.built_sah);
      const auto held = download<gpu::GpuTriangle>(context, accel.triangles(), d.triangle_count());
      std::vector<glm::vec3> positions(3 * held.size());
      Bounds box;
      for (const auto& tri : held) {
        const uint32_t p = glm::floatBitsToUint(tri.v0.w);
        ASSERT_LT(p, d.triangle_count());
        positions[3 * p] = glm::vec3(tri.v0);
        positions[3 * p + 1] = glm::vec3(tri.v1);
        positions[3 * p + 2] = glm::vec3(tri.v2);
      }
      for (const glm::vec3& p : positions) box.grow(p);
      const std::vector<gpu::Ray> rays = test::random_rays(box, 2000, 5);
      test::expect_exact_trace(positions, accel.accel(), rays);
    }
    EXPECT_EQ(rebuilt, accel.rebuilds());
    if (ratio == 100.0) EXPECT_EQ(rebuilt, 0u);
    else EXPECT_GT(rebuilt, 0u) << "the scene's motion never grew the SAH cost";
  }
}

// Rigid motion in two levels (gpu/rigid_instances.hpp): each update moves
// only the top level, into its own buffers, and traces exactly, ray by
// ray, the loader's flattened pose at that time (a --time load); an
// instance scaled to 0 is not hit.
TEST(RigidInstances, EveryPoseTracesTheFlattenedPoseExactlyThroughTheTopLevel) {
  loader_test::RigidDoc doc;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vkrt_rigid_" + std::to_string(::getpid()) + ".gltf")).string();
  std::ofstream(path) << doc.text();
  GltfLoadOptions keep;
  keep.deformation = true;
  keep.instances = InstancesMode::Auto;  // the file moves instances only: two levels kept
  const Scene scene = load_gltf(path, keep);
  ASSERT_TRUE(scene.instances) << "a rigidly animated file keeps its instances";
  ASSERT_TRUE(scene.deformation);
  ASSERT_TRUE(scene.deformation->rigid());
  Context& context = test::context();
  auto two = std::make_shared<TwoLevelBuild>(build_two_level(context, *scene.instances, BuilderKind::Lbvh30, Accel::Bvh4));
  RigidInstancesAccel accel(context, *scene.deformation, *scene.instances, two, 0.0);
  const VkBuffer nodes = accel.accel().top->nodes.get(), instances = accel.accel().top->instances.get();
  for (double t : {0.3, 0.9, 1.2, 1.7}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const FrameUpdate u = accel.update(t);
    EXPECT_GT(u.top_gpu_ms, 0.0);
    EXPECT_EQ(u.hidden, t >= 1.5 ? 1u : 0u);
    EXPECT_EQ(accel.accel().top->nodes.get(), nodes);  // the same buffers: bindings stay valid
    EXPECT_EQ(accel.accel().top->instances.get(), instances);
    GltfLoadOptions at;
    at.time = t;
    at.instances = InstancesMode::Flatten;
    const Scene flat = load_gltf(path, at);
    InstancedGeometry posed = *scene.instances;
    posed.instances = accel.instances();
    ASSERT_EQ(flat.triangle_count(), posed.triangle_count());
    EXPECT_EQ(flatten_instances(posed), flat.positions);  // the pose is the loader's, bit for bit
    const std::vector<gpu::Ray> rays = test::random_rays(flat.bounds(), 3000, 7);
    // The rounding bound of the instances drawn (a hidden one has none).
    InstancedGeometry drawn = posed;
    std::erase_if(drawn.instances, [&](const MeshInstance& in) {
      return !instance_problem(test::bounds_of(drawn.meshes[in.mesh]), in.object_to_world).empty();
    });
    test::expect_exact_trace(flat.positions, accel.accel(), rays, two_level_deviation(drawn));
    const TraceResult r = TracePass(context).trace(accel.accel(), rays, false);
    EXPECT_GT(std::count_if(r.hits.begin(), r.hits.end(), [](const gpu::Hit& h) { return h.prim != gpu::HIT_NONE; }),
              std::ptrdiff_t(rays.size() / 20));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// vkrt bench FILE --animation A: a record with a row per frame, the rule
// followed (a refitted frame within its ratio, rebuilds counted), the
// updated tree hitting as a rebuilt one does, and the pose's error.
TEST(BenchAnimation, RecordsEveryFrameAndFollowsTheRule) {
  loader_test::DeformingDoc doc;
  const std::string path = test::temp_path("deforming.gltf"), json_path = test::temp_path("animation.json");
  std::ofstream(path) << doc.text();
  test::RunResult r = test::run_vkrt("bench " + path + " --animation wave --frames 2:10 --fps 4 --rebuild-at 1.02 "
                                     "--size 48 --json " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(json_path);
  const nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json& rec = records[0];
  EXPECT_EQ(rec["mode"], "animation");
  EXPECT_EQ(rec["animation"], "animation 0 'wave'");
  ASSERT_EQ(rec["per_frame"].size(), 8u);
  uint32_t rebuilds = 0, frame = 3;
  for (const auto& f : rec["per_frame"]) {
    SCOPED_TRACE(f.dump());
    EXPECT_EQ(f["frame"].get<uint32_t>(), frame);
    EXPECT_DOUBLE_EQ(f["time"].get<double>(), frame / 4.0);
    ++frame;
    EXPECT_GT(f["pose_gpu_ms"].get<double>(), 0.0);
    EXPECT_GT(f["refit_gpu_ms"].get<double>(), 0.0);
    EXPECT_GT(f["lbvh_gpu_ms"].get<double>(), 0.0);
    if (f["rebuilt"].get<bool>()) {
      ++rebuilds;
      EXPECT_EQ(f["sah_over_built"].get<double>(), 1.0);
      EXPECT_GT(f["rebuild_gpu_ms"].get<double>(), 0.0);
    } else {
      EXPECT_LE(f["sah_over_built"].get<double>(), 1.02);
      EXPECT_EQ(f["rebuild_gpu_ms"].get<double>(), 0.0);
    }
    EXPECT_EQ(f["hits_differing"].get<uint64_t>(), 0u) << "the updated tree and a rebuilt one hit differently";
    EXPECT_LT(f["pose_error_ulps"].get<double>(), 64.0);
  }
  EXPECT_EQ(rec["rebuilds"].get<uint32_t>(), rebuilds);
  EXPECT_GT(rebuilds, 0u) << "a 2% bound is crossed within 8 frames of the wave";
  EXPECT_NE(r.output.find("medians: update "), std::string::npos) << r.output;
}

// A file that moves instances only: the bench plays it in two levels, per
// frame the top level's rebuild against a full LBVH build of the frame
// flattened, the same hits through both (a tie or an edge apart), and an
// instance scaled to 0 counted as not drawn.
TEST(BenchAnimation, RigidMotionRebuildsOnlyTheTopLevel) {
  loader_test::RigidDoc doc;
  const std::string path = test::temp_path("rigid.gltf"), json_path = test::temp_path("rigid-animation.json");
  std::ofstream(path) << doc.text();
  test::RunResult r = test::run_vkrt("bench " + path + " --animation 0 --frames 0:8 --fps 4 --size 48 --json " +
                                     json_path);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("in 4 instances moving rigidly"), std::string::npos) << r.output;
  std::ifstream in(json_path);
  const nlohmann::json records = nlohmann::json::parse(in);
  ASSERT_EQ(records.size(), 1u);
  const nlohmann::json& rec = records[0];
  EXPECT_EQ(rec["levels"].get<int>(), 2);
  EXPECT_EQ(rec["instances"].get<uint32_t>(), 4u);
  ASSERT_EQ(rec["per_frame"].size(), 8u);
  size_t differ = 0;
  for (const auto& f : rec["per_frame"]) {
    SCOPED_TRACE(f.dump());
    EXPECT_GT(f["top_gpu_ms"].get<double>(), 0.0);
    EXPECT_GT(f["lbvh_gpu_ms"].get<double>(), 0.0);
    EXPECT_EQ(f["hidden"].get<uint32_t>(), f["time"].get<double>() >= 1.5 ? 1u : 0u);
    differ += f["hits_differing"].get<size_t>();
  }
  EXPECT_LE(differ, 8u * 48 * 48 / 500) << "two levels and the flattened tree hit alike";
}

TEST(BenchAnimation, RefusesWhatItCannotPlay) {
  test::RunResult r = test::run_vkrt("bench procedural:spheres:100 --animation 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("plays a glTF file's animation"), std::string::npos) << r.output;
  loader_test::Doc still;
  still.triangle_mesh(still.positions(loader_test::kTri));
  const std::string path = test::temp_path("still.gltf");
  std::ofstream(path) << still.text();
  r = test::run_vkrt("bench " + path + " --animation 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("the file has none"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vkrt

namespace loader_test {
namespace {

// The deformation names its animation and gives its keys' range exactly,
// whatever the name holds.
TEST_F(PosePass, TheAnimationsNameAndRangeAreExact) {
  AnimatedDoc a;
  a.anim["name"] = "Walk (loop) at 2 s";
  a.channel(a.sampler({0.1234567f, 1.7654321f}, a.vec3s({{0, 0, 0}, {1, 0, 0}})), "translation");
  const vkrt::Scene s = load_deforming(write("walk.gltf", a.text()));
  ASSERT_TRUE(s.deformation);
  EXPECT_EQ(s.deformation->animation, "animation 0 'Walk (loop) at 2 s'");
  EXPECT_EQ(s.deformation->start, double(0.1234567f));
  EXPECT_EQ(s.deformation->end, double(1.7654321f));
}

}  // namespace
}  // namespace loader_test
