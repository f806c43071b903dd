// The LBVH passes' large arrays (32 bytes or more per element, the ones a
// binding's maxStorageBufferRange caps: 128 MiB on lavapipe, about 2.8M
// triangles) and their push constants. A pass defines, before including
// this file, the arrays it uses:
//   LBVH_INPUT_BINDING           input_triangles[]  (readonly GpuTriangle)
//   LBVH_NODES_BINDING           nodes[]            (BvhNode; LBVH_NODES_QUALIFIER:
//                                                    writeonly or coherent)
//   LBVH_LEAF_TRIANGLES_BINDING  leaf_triangles[]   (writeonly GpuTriangle)
//   LBVH_SPLITS_BINDING          splits[]           (coherent HplocSplit)
//   LBVH_CLUSTERS_BINDING        clusters[]         (coherent HplocCluster)
//   LBVH_COLLAPSE_BINDING        collapse_nodes[]   (coherent LbvhCollapseNode)
//   LBVH_OUT_NODES_BINDING       out_nodes[]        (writeonly BvhNode)
// Bound at those bindings (after the pass's small arrays), or, with
// LBVH_DEVICE_ADDRESSES, reached through buffer device addresses that the
// push constants carry (LbvhAddressPush), so that no binding limit caps
// the scene. The same names either way: the pass's code does not change.
#ifndef VKRT_LBVH_ARRAYS_GLSL
#define VKRT_LBVH_ARRAYS_GLSL
#include "lbvh.h"
#include "bvh_node.h"
#include "triangle.h"
#include "hploc.h"
#ifndef LBVH_NODES_QUALIFIER
#define LBVH_NODES_QUALIFIER writeonly
#endif

#ifdef LBVH_DEVICE_ADDRESSES
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
layout(push_constant, std430) uniform Push { LbvhAddressPush push; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer LbvhInputRef { GpuTriangle v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) LBVH_NODES_QUALIFIER buffer LbvhNodesRef { BvhNode v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer LbvhLeafRef { GpuTriangle v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) coherent buffer LbvhSplitsRef { HplocSplit v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) coherent buffer LbvhClustersRef { HplocCluster v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) coherent buffer LbvhCollapseRef { LbvhCollapseNode v[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer LbvhOutNodesRef { BvhNode v[]; };
#define input_triangles (LbvhInputRef(push.input_triangles_address).v)
#define nodes (LbvhNodesRef(push.nodes_address).v)
#define leaf_triangles (LbvhLeafRef(push.leaf_triangles_address).v)
#define splits (LbvhSplitsRef(push.splits_address).v)
#define clusters (LbvhClustersRef(push.clusters_address).v)
#define collapse_nodes (LbvhCollapseRef(push.collapse_nodes_address).v)
#define out_nodes (LbvhOutNodesRef(push.out_nodes_address).v)
#else
layout(push_constant, std430) uniform Push { LbvhPush push; };
#ifdef LBVH_INPUT_BINDING
layout(std430, binding = LBVH_INPUT_BINDING) readonly buffer Input { GpuTriangle input_triangles[]; };
#endif
#ifdef LBVH_NODES_BINDING
layout(std430, binding = LBVH_NODES_BINDING) LBVH_NODES_QUALIFIER buffer Nodes { BvhNode nodes[]; };
#endif
#ifdef LBVH_LEAF_TRIANGLES_BINDING
layout(std430, binding = LBVH_LEAF_TRIANGLES_BINDING) writeonly buffer LeafTriangles { GpuTriangle leaf_triangles[]; };
#endif
#ifdef LBVH_SPLITS_BINDING
layout(std430, binding = LBVH_SPLITS_BINDING) coherent buffer Splits { HplocSplit splits[]; };
#endif
#ifdef LBVH_CLUSTERS_BINDING
layout(std430, binding = LBVH_CLUSTERS_BINDING) coherent buffer Clusters { HplocCluster clusters[]; };
#endif
#ifdef LBVH_COLLAPSE_BINDING
layout(std430, binding = LBVH_COLLAPSE_BINDING) coherent buffer CollapseNodes { LbvhCollapseNode collapse_nodes[]; };
#endif
#ifdef LBVH_OUT_NODES_BINDING
layout(std430, binding = LBVH_OUT_NODES_BINDING) writeonly buffer OutNodes { BvhNode out_nodes[]; };
#endif
#endif

#endif
