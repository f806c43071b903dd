// The two-level structure (gpu/two_level_accel.hpp), ray by ray against
// the double-precision reference on the flattened triangles
// (scene/instances.hpp): zero false misses, false hits and wrong
// primitives, closest hit and any hit, for GPU and CPU bottom-level
// builders in every BVH layout, on instances that rotate, mirror, scale
// non-uniformly, sit at huge and tiny scales, and overlap. And the
// structure's own invariants: the flattening rule, the instance boxes, the
// gathered bottom levels' sizes, a rebuilt top level, and the refusals.
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gpu/two_level_accel.hpp"
#include "instance.h"
#include "render/bench_rays.hpp"
#include "scene/procedural.hpp"
#include "test_support.hpp"
#include "trace_helpers.hpp"

namespace vkrt {
namespace {

using glm::dmat4;
using glm::dvec3;
using glm::vec3;

dmat4 placed(dvec3 at, double angle, dvec3 axis, dvec3 scale) {
  dmat4 m = glm::translate(dmat4(1.0), at);
  m = glm::rotate(m, angle, glm::normalize(axis));
  return glm::scale(m, scale);
}

// Two meshes: closed spheres (many shared edges) and a terrain patch.
InstancedGeometry two_meshes() {
  InstancedGeometry g;
  g.meshes.push_back(make_procedural_scene("procedural:spheres:3000:7").positions);
  g.meshes.push_back(make_procedural_scene("procedural:terrain:2000:3").positions);
  return g;
}

void add(InstancedGeometry& g, uint32_t mesh, const dmat4& m) { g.instances.push_back({mesh, m, 0}); }

// Camera rays over the world box, random rays through it, and rays from
// around each instance at its box.
std::vector<Ray> rays_for(const InstancedGeometry& g, uint32_t seed) {
  const Bounds world = instanced_bounds(g);
  std::vector<Ray> rays = test::camera_rays(world, 48, 48);
  const std::vector<Ray> random = test::random_rays(world, 2048, seed);
  rays.insert(rays.end(), random.begin(), random.end());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (const MeshInstance& in : g.instances) {
    Bounds mesh_box;
    for (const vec3& p : g.meshes[in.mesh]) mesh_box.grow(p);
    const Bounds box = instance_world_box(mesh_box, in.object_to_world);
    const vec3 c = box.centre(), e = 0.5f * box.extent();
    const float reach = 2.0f * glm::length(e);
    for (int i = 0; i < 256; ++i) {
      const vec3 o = c + reach * glm::normalize(vec3(u(rng), u(rng), u(rng)) + vec3(0, 0, 1e-3f));
      const vec3 target = c + 0.8f * e * vec3(u(rng), u(rng), u(rng));
      rays.push_back({glm::vec4(o, 0.0f), glm::vec4(target - o, INFINITY)});
    }
  }
  return rays;
}

// A hit's barycentrics are the flattened triangle's (u of its vertex 1, v
// of its vertex 2, swapped on mirrored instances) where the ray passes well
// inside the triangle, up to what float rounding moves them: 256 float
// units of the ray origin's and the triangle's largest coordinate over the
// triangle's smallest height, and 1e-5 (the transformed origin is rounded
// to units of |o|, the watertight test's coordinates to units of |v - o|,
// and a non-uniform instance stretches that by its condition number, 8
// here; 32 units were measured too few). A swap moves them by ~0.1.
void expect_flattened_barycentrics(const std::vector<vec3>& flat, const GpuAccel& accel, const std::vector<Ray>& rays) {
  const TraceResult r = TracePass(test::context()).trace(accel, rays, false);
  const std::vector<RefHit> ref = trace_reference_bvh(flat, rays);
  size_t checked = 0, off = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (r.hits[i].prim != ref[i].prim || ref[i].prim == gpu::HIT_NONE || ref[i].margin < 1e-2) continue;
    const dvec3 o(vec3(rays[i].origin_tmin)), p[3] = {dvec3(flat[3 * size_t(ref[i].prim)]),
                                                       dvec3(flat[3 * size_t(ref[i].prim) + 1]),
                                                       dvec3(flat[3 * size_t(ref[i].prim) + 2])};
    double reach = glm::length(o), longest = 0;
    for (int k = 0; k < 3; ++k) {
      reach = std::max(reach, glm::length(p[k] - o));
      longest = std::max(longest, glm::length(p[(k + 1) % 3] - p[k]));
    }
    const double height = glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / longest;
    const double tol = std::max(1e-5, 256.0 * 0x1p-24 * reach / height);
    ++checked;
    const bool bad = std::fabs(r.hits[i].u - ref[i].u) > tol || std::fabs(r.hits[i].v - ref[i].v) > tol;
    off += bad;
  }
  EXPECT_GT(checked, rays.size() / 8);
  EXPECT_EQ(off, 0u) << "of " << checked << " hits well inside their triangles";
}

// Two levels built with `builder` in every layout, each against the
// reference on the flattened triangles.
void expect_exact_two_level(InstancedGeometry g, BuilderKind builder, uint32_t seed) {
  g.number_primitives();
  const std::vector<vec3> flat = flatten_instances(g);
  ASSERT_EQ(flat.size(), 3 * g.triangle_count());
  const std::vector<Ray> rays = rays_for(g, seed);
  const std::vector<RefHit> ref = trace_reference_bvh(flat, rays);  // once for the three layouts
  for (Accel layout : bvh_layouts()) {
    SCOPED_TRACE(builder_name(builder) + "/" + accel_name(layout));
    const TwoLevelBuild built = build_two_level(test::context(), g, builder, layout);
    ASSERT_TRUE(built.accel.two_level());
    const HitComparison cmp = test::expect_exact_trace(flat, built.accel, rays, ref, two_level_deviation(g));
    // The rays must exercise the structure: most hit something.
    EXPECT_GT(cmp.agree, rays.size() / 4) << cmp.summary();
    expect_flattened_barycentrics(flat, built.accel, rays);
  }
}

InstancedGeometry rotated_mirrored_stretched_overlapping() {
  InstancedGeometry g = two_meshes();
  add(g, 0, dmat4(1.0));
  add(g, 0, placed({2.5, 0.3, -0.4}, 0.7, {1, 2, 3}, {1, 1, 1}));              // rotated
  add(g, 0, placed({-2.5, 0.1, 0.2}, 1.1, {0, 1, 0}, {-1, 1, 1}));             // mirrored
  add(g, 0, placed({0.2, 2.6, 0.0}, -0.4, {3, 1, 0}, {2.5, 0.3, 1.2}));        // non-uniform
  add(g, 1, placed({0.0, -2.5, 0.0}, 0.25, {1, 0, 1}, {1.5, -0.5, 2.0}));      // mirrored, non-uniform
  add(g, 0, placed({0.35, 0.2, 0.1}, 0.3, {0, 0, 1}, {0.9, 0.9, 0.9}));        // overlaps the first
  add(g, 1, placed({0.1, 0.0, 0.05}, 2.0, {1, 1, 0}, {1, 1, 1}));              // overlaps both
  return g;
}

TEST(TwoLevel, RotatedMirroredStretchedOverlappingInstancesGpuBuilder) {
  expect_exact_two_level(rotated_mirrored_stretched_overlapping(), BuilderKind::Lbvh30, 11);
}

TEST(TwoLevel, RotatedMirroredStretchedOverlappingInstancesCpuBuilder) {
  expect_exact_two_level(rotated_mirrored_stretched_overlapping(), BuilderKind::SahBinned, 12);
}

// Scales of 1e5 and 1e-5 (the instances far apart and close together at
// those scales), which the transform's rounding must not turn into misses.
TEST(TwoLevel, HugeAndTinyScales) {
  InstancedGeometry huge = two_meshes();
  add(huge, 0, placed({0, 0, 0}, 0.3, {1, 1, 1}, {1e5, 1e5, 1e5}));
  add(huge, 1, placed({3e5, 1e4, 0}, -0.8, {0, 1, 1}, {1e5, -2e5, 1e5}));
  add(huge, 0, placed({-2.5e5, 0, 1e5}, 1.3, {1, 0, 0}, {7e4, 1.3e5, 1e5}));
  expect_exact_two_level(huge, BuilderKind::Lbvh30, 13);

  InstancedGeometry tiny = two_meshes();
  add(tiny, 0, placed({0, 0, 0}, 0.3, {1, 1, 1}, {1e-5, 1e-5, 1e-5}));
  add(tiny, 1, placed({3e-5, 1e-6, 0}, -0.8, {0, 1, 1}, {1e-5, -2e-5, 1e-5}));
  add(tiny, 0, placed({-2.5e-5, 0, 1e-5}, 1.3, {1, 0, 0}, {7e-6, 1.3e-5, 1e-5}));
  expect_exact_two_level(tiny, BuilderKind::Lbvh30, 14);
}

// Tiny instances of a mesh far from the origin, beside a huge one: the
// rays' origins are far larger than the small instances.
TEST(TwoLevel, SmallInstancesFarFromTheOrigin) {
  InstancedGeometry g = two_meshes();
  for (int i = 0; i < 6; ++i)
    add(g, uint32_t(i % 2), placed({1e4 + 3.0 * i, -2e4, 5e3 + 0.5 * i}, 0.4 * i, {1, 0.5, i}, {1, 1 + 0.1 * i, 1}));
  expect_exact_two_level(g, BuilderKind::SahSweep, 15);
}

// The bench's ray sets (camera, shadow and diffuse rays from its hits,
// close-up, AO, random) through two levels of procedural:forest:12, each
// ray against the reference the bench uses: shadow and AO rays start on
// the surfaces they leave, where the transformed origin's rounding decides.
TEST(TwoLevel, BenchRaySetsOnAForestAreExact) {
  const Scene scene = make_procedural_forest("procedural:forest:16", true);
  ASSERT_TRUE(scene.instances);
  const BenchRays rays = make_bench_rays(scene, 512, 512, 1, nullptr);
  const TwoLevelBuild built = build_two_level(test::context(), *scene.instances, BuilderKind::Lbvh30, Accel::Bvh2);
  TracePass pass(test::context());
  const TwoLevelDeviation deviation = two_level_deviation(*scene.instances);
  struct Set { const char* name; const std::vector<Ray>& rays; const std::vector<RefHit>& ref; bool any; };
  for (const Set& set : {Set{"primary", rays.primary, rays.primary_ref, false}, Set{"shadow", rays.shadow, rays.shadow_ref, true},
                         Set{"diffuse", rays.diffuse, rays.diffuse_ref, false}, Set{"closeup", rays.closeup, rays.closeup_ref, false},
                         Set{"ao", rays.ao, rays.ao_ref, true}, Set{"random", rays.random, rays.random_ref, false}}) {
    SCOPED_TRACE(set.name);
    const TraceResult r = pass.trace(built.accel, set.rays, set.any);
    HitComparison cmp;
    for (size_t i = 0; i < set.rays.size(); ++i) {
      const uint64_t before = cmp.false_miss + cmp.false_hit + cmp.wrong_prim;
      (set.any ? compare_occlusion : compare_hit)(scene.positions, set.rays[i], r.hits[i], set.ref[i], cmp,
                                                  deviation.at(set.rays[i]));
      if (cmp.false_miss + cmp.false_hit + cmp.wrong_prim > before) {
        const Ray& y = set.rays[i];
        ADD_FAILURE() << "ray " << i << " o=(" << y.origin_tmin.x << ", " << y.origin_tmin.y << ", " << y.origin_tmin.z
                      << ") d=(" << y.dir_tmax.x << ", " << y.dir_tmax.y << ", " << y.dir_tmax.z << ") tmin "
                      << y.origin_tmin.w << ": ours prim " << r.hits[i].prim << " t " << r.hits[i].t
                      << ", reference prim " << set.ref[i].prim << " t " << set.ref[i].t;
      }
    }
    EXPECT_TRUE(cmp.exact()) << cmp.summary();
  }
}

// The flattened triangles are the glTF loader's (a mirror swaps vertices 1
// and 2), primitive ids dense in instance order, and every flattened vertex
// lies in its instance's world box.
TEST(TwoLevel, FlatteningAndInstanceBoxes) {
  InstancedGeometry g = rotated_mirrored_stretched_overlapping();
  g.number_primitives();
  const std::vector<vec3> flat = flatten_instances(g);
  uint32_t expect_first = 0;
  for (const MeshInstance& in : g.instances) {
    EXPECT_EQ(in.first_prim, expect_first);
    const std::vector<vec3>& mesh = g.meshes[in.mesh];
    Bounds mesh_box;
    for (const vec3& p : mesh) mesh_box.grow(p);
    const Bounds box = instance_world_box(mesh_box, in.object_to_world);
    const bool flip = mirrors(in.object_to_world);
    for (size_t t = 0; t < mesh.size() / 3; ++t) {
      const vec3* w = &flat[3 * (size_t(in.first_prim) + t)];
      ASSERT_EQ(w[0], to_world(in.object_to_world, mesh[3 * t]));
      ASSERT_EQ(w[1], to_world(in.object_to_world, mesh[3 * t + (flip ? 2 : 1)]));
      ASSERT_EQ(w[2], to_world(in.object_to_world, mesh[3 * t + (flip ? 1 : 2)]));
      for (int k = 0; k < 3; ++k)
        ASSERT_TRUE(glm::all(glm::lessThanEqual(box.lo, w[k])) && glm::all(glm::lessThanEqual(w[k], box.hi)));
    }
    expect_first += uint32_t(mesh.size() / 3);
  }
  EXPECT_EQ(g.triangle_count(), expect_first);
  EXPECT_EQ(mirrors(g.instances[2].object_to_world), true);
  EXPECT_EQ(mirrors(g.instances[1].object_to_world), false);
}

// Each mesh is built once however many instances it has: the bottom levels
// hold the used meshes' triangles, the top level one box per instance.
TEST(TwoLevel, OneBottomLevelPerMesh) {
  InstancedGeometry g = two_meshes();
  g.meshes.push_back(make_procedural_scene("procedural:spheres:500:1").positions);  // used by none
  for (int i = 0; i < 40; ++i) add(g, 0, placed({3.0 * (i % 8), 3.0 * (i / 8), 0}, 0.1 * i, {0, 1, 0}, {1, 1, 1}));
  g.number_primitives();
  const TwoLevelBuild built = build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2);
  EXPECT_EQ(built.accel.triangle_count, g.meshes[0].size() / 3);
  EXPECT_EQ(built.accel.top->instance_count, 40u);
  EXPECT_EQ(built.accel.top->node_count, 39u);  // the LBVH of 40 boxes: n - 1 nodes
  EXPECT_EQ(built.mesh_nodes[1], 0u);
  EXPECT_EQ(built.mesh_nodes[2], 0u);
  EXPECT_EQ(built.bytes(), built.bottom_bytes + built.top_bytes);
  EXPECT_EQ(built.top_bytes, 39u * sizeof(BvhNode) + 40u * sizeof(gpu::GpuTriangle) + 40u * sizeof(gpu::GpuInstance));
  // A build for rendering adds each instance's shading record.
  const TwoLevelBuild rendered = build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2, true);
  EXPECT_EQ(rendered.top_bytes, built.top_bytes + 40u * sizeof(gpu::GpuInstanceShading));
}

// Rigid motion rebuilds the top level only: after moving the instances,
// the same structure traces the new placement exactly.
TEST(TwoLevel, RebuiltTopLevelTracesTheMovedInstances) {
  InstancedGeometry g = rotated_mirrored_stretched_overlapping();
  g.number_primitives();
  TwoLevelBuild built = build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh8);
  for (size_t i = 0; i < g.instances.size(); ++i)
    g.instances[i].object_to_world = placed({0.5 * i, -0.3 * i, 0.2}, 0.5, {1, 0, 0}, {1, 1, 1}) *
                                     g.instances[i].object_to_world;
  rebuild_top_level(test::context(), g, built);
  test::expect_exact_trace(flatten_instances(g), built.accel, rays_for(g, 16), two_level_deviation(g));
}

// Two instances of one mesh at one transform: every hit is at a tie, and
// the lower flattened ids (the first instance's) win, for closest hit, as
// one level would give them.
TEST(TwoLevel, TiesBetweenInstancesGoToTheLowerId) {
  InstancedGeometry g = two_meshes();
  const dmat4 m = placed({0.2, 0.1, 0.0}, 0.6, {1, 1, 0}, {1, 1, 1});
  add(g, 1, m);  // the terrain: most rays at it hit
  add(g, 1, m);
  g.number_primitives();
  const uint32_t second = g.instances[1].first_prim;
  for (Accel layout : {Accel::Bvh2, Accel::Bvh8}) {
    const TwoLevelBuild built = build_two_level(test::context(), g, BuilderKind::Lbvh30, layout);
    const TraceResult r = TracePass(test::context()).trace(built.accel, rays_for(g, 17), false);
    size_t hits = 0, second_wins = 0;
    for (const Hit& h : r.hits) {
      hits += h.prim != gpu::HIT_NONE;
      second_wins += h.prim != gpu::HIT_NONE && h.prim >= second;
    }
    EXPECT_GT(hits, r.hits.size() / 4) << accel_name(layout);
    EXPECT_EQ(second_wins, 0u) << accel_name(layout) << ": hits on the second of two coincident instances";
  }
}

// No instance, or only instances of empty meshes: every ray misses.
TEST(TwoLevel, NoInstancesMissEverything) {
  InstancedGeometry g = two_meshes();
  g.meshes.push_back({});
  add(g, 2, dmat4(1.0));
  g.number_primitives();
  const TwoLevelBuild built = build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2);
  EXPECT_EQ(built.accel.top->node_count, 0u);
  TracePass pass(test::context());
  const TraceResult r = pass.trace(built.accel, test::random_rays(Bounds{vec3(-1), vec3(1)}, 64, 1), false);
  for (const Hit& h : r.hits) EXPECT_EQ(h.prim, gpu::HIT_NONE);
}

TEST(TwoLevel, SingularAndNonFiniteTransformsAreRefused) {
  InstancedGeometry g = two_meshes();
  add(g, 0, glm::scale(dmat4(1.0), dvec3(1, 0, 1)));
  g.number_primitives();
  test::expect_error([&] { build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2); },
                     {"instance 0", "singular"});
  g.instances[0].object_to_world = dmat4(1.0);
  g.instances[0].object_to_world[3][0] = NAN;
  test::expect_error([&] { build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2); },
                     {"instance 0", "not finite"});
  g.instances[0].object_to_world = glm::scale(dmat4(1.0), dvec3(1e18));
  test::expect_error([&] { build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2); },
                     {"instance 0", "1.8e18"});
  // Stretched 10^5 times more along one axis than another: refused (the
  // comparison's tolerance grows with the condition number; two levels
  // stop at 10^4), 8000 taken.
  g.instances[0].object_to_world = placed({0, 0, 0}, 0.4, {1, 2, 3}, {1, 1, 1e-5});
  test::expect_error([&] { build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2); },
                     {"instance 0", "condition number"});
  EXPECT_NEAR(max_condition(g), 1e5, 1.0);
  g.instances[0].object_to_world = placed({0, 0, 0}, 0.4, {1, 2, 3}, {1, 2.5e-4, 2});
  EXPECT_NEAR(max_condition(g), 8000.0, 1e-6 * 8000.0);
  EXPECT_NO_THROW(build_two_level(test::context(), g, BuilderKind::Lbvh30, Accel::Bvh2));
}

}  // namespace
}  // namespace vkrt
