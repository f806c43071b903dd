// Compile-time checks that the C++ view of every GPU struct matches its
// std430 layout in GLSL (shaders/shared/*.h).
#include <cstddef>

#include "bvh_node.h"
#include "bvh_sah.h"
#include "deform.h"
#include "instance.h"
#include "ray.h"
#include "trace_push.h"
#include "triangle.h"
#include "wide_node.h"

namespace vkrt::gpu {

static_assert(sizeof(ChildBox) == 32);
static_assert(offsetof(ChildBox, lo) == 0 && offsetof(ChildBox, ref) == 12);
static_assert(offsetof(ChildBox, hi) == 16 && offsetof(ChildBox, count) == 28);
static_assert(sizeof(BvhNode) == 64);

// wide_node.h: host/bvh/wide_bvh.cpp addresses the words by these offsets.
static_assert(sizeof(WideNode4) == 52 && sizeof(WideNode8) == 80);
static_assert(offsetof(WideNode4, exponents_imask) == 12 && offsetof(WideNode8, exponents_imask) == 12);
static_assert(offsetof(WideNode4, tri_base) == 20 && offsetof(WideNode8, tri_base) == 20);
static_assert(offsetof(WideNode4, meta) == 24 && offsetof(WideNode4, qlo_x) == 28 && offsetof(WideNode4, qhi_x) == 40);
static_assert(offsetof(WideNode8, meta) == 24 && offsetof(WideNode8, qlo_x) == 32 && offsetof(WideNode8, qhi_x) == 56);
static_assert(offsetof(WideNode4, qhi_z) == 48 && offsetof(WideNode8, qhi_z) == 72);

static_assert(sizeof(GpuTriangle) == 48);
static_assert(offsetof(GpuTriangle, v1) == 16 && offsetof(GpuTriangle, v2) == 32);
static_assert(sizeof(GpuInstance) == 64 && offsetof(GpuInstance, blas_root) == 48 &&
              offsetof(GpuInstance, blas_nodes) == 52 && offsetof(GpuInstance, prim_offset) == 56 &&
              offsetof(GpuInstance, flags) == 60);
static_assert(sizeof(GpuInstanceShading) == 96 && offsetof(GpuInstanceShading, normal_to_world) == 48);

static_assert(sizeof(GpuDeformVertex) == 112 && offsetof(GpuDeformVertex, normal) == 16 &&
              offsetof(GpuDeformVertex, joints0) == 32 && offsetof(GpuDeformVertex, weights0) == 48 &&
              offsetof(GpuDeformVertex, joints1) == 64 && offsetof(GpuDeformVertex, weights1) == 80 &&
              offsetof(GpuDeformVertex, morph) == 96);
static_assert(sizeof(GpuPoseMatrix) == 48 && sizeof(PosePush) == 16 && sizeof(RefitLevelPush) == 16);
static_assert(sizeof(BvhSahPartial) == 16 && offsetof(BvhSahPartial, leaf_area_prims) == 4 &&
              offsetof(BvhSahPartial, leaf_prims) == 12 && sizeof(BvhSahPush) == 16);

static_assert(sizeof(Ray) == 32 && offsetof(Ray, dir_tmax) == 16);
static_assert(sizeof(Hit) == 16);
static_assert(offsetof(Hit, prim) == 4 && offsetof(Hit, u) == 8 && offsetof(Hit, v) == 12);

static_assert(sizeof(TracePush) == 112 && offsetof(TracePush, nodes_address) == 16 &&
              offsetof(TracePush, triangles_address) == 24 && offsetof(TracePush, ray_base) == 32 &&
              offsetof(TracePush, count_index) == 36 && offsetof(TracePush, instance_node_count) == 40);
static_assert(offsetof(TracePush, lo) == 48 && offsetof(TracePush, hi) == 64 && offsetof(TracePush, cell_size) == 80 &&
              offsetof(TracePush, res) == 96);
static_assert(sizeof(TracePush) <= 128, "the push constants every device has");
static_assert(sizeof(TraceStats) == 32 && sizeof(TraceHitInfo) == 20 && offsetof(TraceHitInfo, instance) == 16);

}  // namespace vkrt::gpu

#include "render_push.h"
namespace vkrt::gpu {
static_assert(sizeof(AccumPixel) == 16);
static_assert(sizeof(AovPixel) == 48 && offsetof(AovPixel, depth) == 16 && offsetof(AovPixel, v) == 28 &&
              offsetof(AovPixel, albedo) == 32);
// RenderStats begins with a TraceStats: the trace stages count into it.
static_assert(sizeof(RenderStats) == 80 && offsetof(RenderStats, stack_overflows) == offsetof(TraceStats, stack_overflows) &&
              offsetof(RenderStats, nodes_lo) == offsetof(TraceStats, nodes_visited_lo) &&
              offsetof(RenderStats, tris_hi) == offsetof(TraceStats, tris_tested_hi));
static_assert(offsetof(RenderStats, primary_lo) == 32 && offsetof(RenderStats, bounce_lo) == 56 &&
              offsetof(RenderStats, max_count) == 64);
static_assert(sizeof(RenderParams) == 240 && offsetof(RenderParams, triangles_address) == 224);
static_assert(offsetof(RenderParams, cone_spread) == 144 && offsetof(RenderParams, light_count) == 160);
static_assert(offsetof(RenderParams, env_scale) == 176 && offsetof(RenderParams, emitters) == 192 &&
              offsetof(RenderParams, environment) == 208);
static_assert(offsetof(RenderParams, light_dir) == 64 && offsetof(RenderParams, width) == 96);
static_assert(offsetof(RenderParams, ao_distance) == 128 && offsetof(RenderParams, shadows) == 132);
static_assert(sizeof(RenderTile) == 16);
}  // namespace vkrt::gpu

#include "wavefront.h"
namespace vkrt::gpu {
static_assert(sizeof(PathState) == 48 && offsetof(PathState, beta) == 16 && offsetof(PathState, cone) == 32 &&
              offsetof(PathState, shadow_count) == 36);
static_assert(sizeof(WavefrontQueues) == 64 && offsetof(WavefrontQueues, shadow_count) == 8 &&
              offsetof(WavefrontQueues, groups) == 16);
static_assert(sizeof(WavefrontPush) == 64 && offsetof(WavefrontPush, mode) == 32 && offsetof(WavefrontPush, aov) == 40 &&
              offsetof(WavefrontPush, depth) == 44 && offsetof(WavefrontPush, seeds) == 48);
static_assert(WF_QUEUE_SHADOW == 2 && WAVEFRONT_SHADOW_SLOTS >= 1);
}  // namespace vkrt::gpu

#include "shading.h"
namespace vkrt::gpu {
static_assert(sizeof(GpuTexture) == 32 && offsetof(GpuTexture, levels) == 16);
}  // namespace vkrt::gpu

#include "lights.h"
#include "material.h"
namespace vkrt::gpu {
static_assert(sizeof(GpuLight) == 64 && offsetof(GpuLight, intensity) == 32 && offsetof(GpuLight, type) == 48);
static_assert(sizeof(GpuTextureRef) == 32 && offsetof(GpuTextureRef, offset) == 16 &&
              offsetof(GpuTextureRef, texture) == 24 && offsetof(GpuTextureRef, texcoord) == 28);
static_assert(sizeof(GpuMaterial) == 224 && offsetof(GpuMaterial, factors) == 32 &&
              offsetof(GpuMaterial, alpha_mode) == 48 && offsetof(GpuMaterial, base_color_texture) == 64 &&
              offsetof(GpuMaterial, emissive_texture) == 192);
}  // namespace vkrt::gpu

#include "lbvh.h"
namespace vkrt::gpu {
static_assert(sizeof(LbvhBounds) == 96);
static_assert(offsetof(LbvhBounds, centroid_lo) == 64 && offsetof(LbvhBounds, scale) == 80);
static_assert(sizeof(LbvhPush) == 16);
static_assert(sizeof(LbvhCollapseNode) == 64 && offsetof(LbvhCollapseNode, result) == 32);
static_assert(sizeof(LbvhAddressPush) == 80 && offsetof(LbvhAddressPush, collapse_nodes_address) == 56 &&
              offsetof(LbvhAddressPush, out_nodes_address) == 64 && offsetof(LbvhAddressPush, input_triangles_address) == 16 &&
              offsetof(LbvhAddressPush, nodes_address) == 24 &&
              offsetof(LbvhAddressPush, leaf_triangles_address) == 32 &&
              offsetof(LbvhAddressPush, splits_address) == 40 && offsetof(LbvhAddressPush, clusters_address) == 48);
}  // namespace vkrt::gpu

#include "hploc.h"
namespace vkrt::gpu {
static_assert(sizeof(HplocCluster) == 32 && offsetof(HplocCluster, id) == 12 && offsetof(HplocCluster, hi) == 16);
static_assert(sizeof(HplocSplit) == 16 && offsetof(HplocSplit, left_clusters) == 4 &&
              offsetof(HplocSplit, right_clusters) == 8);
static_assert(HPLOC_GROUP_SIZE == 2 * HPLOC_MERGE_THRESHOLD, "a merge window holds two children's clusters");
}  // namespace vkrt::gpu

#include "structures.h"
namespace vkrt::gpu {
// structures.h: every structure's node.
static_assert(sizeof(GridCell) == 8 && offsetof(GridCell, count) == 4);
static_assert(sizeof(OctNode) == 8 && offsetof(OctNode, value) == 4);
static_assert(sizeof(KdNode) == 8 && offsetof(KdNode, value) == 4);
static_assert(sizeof(KdRopeNode) == 64 && offsetof(KdRopeNode, hi) == 16 && offsetof(KdRopeNode, node) == 32 &&
              offsetof(KdRopeNode, ropes) == 48);
}  // namespace vkrt::gpu

#include "grid_build.h"
namespace vkrt::gpu {
static_assert(sizeof(GridBuildPush) == 80 && offsetof(GridBuildPush, lo) == 16 && offsetof(GridBuildPush, res) == 48 &&
              offsetof(GridBuildPush, margin) == 64);
}  // namespace vkrt::gpu
