// The BVH's nodes and triangles as the traversals and the shading read them
// (`nodes[i]`, `triangles[i]`). With BVH_DEVICE_ADDRESSES, through buffer
// device addresses: BVH_NODES_ADDRESS and BVH_TRIANGLES_ADDRESS are uvec2
// expressions (lo, hi) read where they are used, plain loads where a
// descriptor's accesses may be bounds-checked per lane (lavapipe's are).
// Otherwise through the bindings BVH_NODES_BINDING and
// BVH_TRIANGLES_BINDING. BVH_WIDTH (4 or 8), when defined, makes the nodes
// the wide layout's (wide_node.h); BVH_NODE_TYPE (with BVH_NODE_ALIGN) another
// structure's (structures.h); else the binary one's (bvh_node.h).
#ifndef VKRT_BVH_BUFFERS_GLSL
#define VKRT_BVH_BUFFERS_GLSL
#include "bvh_node.h"
#include "triangle.h"
#include "wide_node.h"
#if defined(BVH_NODE_TYPE)
// the including shader's node type (structures.h) and its BVH_NODE_ALIGN
#elif defined(BVH_WIDTH)
#define BVH_NODE_TYPE WideNode
#define BVH_NODE_ALIGN 4
#else
#define BVH_NODE_TYPE BvhNode
#define BVH_NODE_ALIGN 16
#endif
#ifdef BVH_DEVICE_ADDRESSES
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#ifndef BVH_TRIANGLES_ONLY
layout(buffer_reference, std430, buffer_reference_align = BVH_NODE_ALIGN) readonly buffer NodeArray {
  BVH_NODE_TYPE v[];
};
#define nodes (NodeArray(BVH_NODES_ADDRESS).v)
#endif
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer TriangleArray { GpuTriangle v[]; };
#define triangles (TriangleArray(BVH_TRIANGLES_ADDRESS).v)
#else
#ifndef BVH_TRIANGLES_ONLY
layout(std430, binding = BVH_NODES_BINDING) readonly buffer Nodes { BVH_NODE_TYPE nodes[]; };
#endif
layout(std430, binding = BVH_TRIANGLES_BINDING) readonly buffer Triangles { GpuTriangle triangles[]; };
#endif
#endif
