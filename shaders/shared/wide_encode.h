// The GPU wide encoder (shaders/wide_encode.comp, kernels wide_encode4 and wide_encode8;
// host/gpu/wide_encode_pass.cpp): push constants, bindings and counters.
// std430.
#ifndef VKRT_WIDE_ENCODE_H
#define VKRT_WIDE_ENCODE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, WIDE_ENCODE_BINDING_BINARY_NODES, 0u);      // BvhNode[]
VKRT_CONST(uint, WIDE_ENCODE_BINDING_BINARY_TRIANGLES, 1u);  // GpuTriangle[], the binary BVH's leaf order
VKRT_CONST(uint, WIDE_ENCODE_BINDING_WIDE_NODES, 2u);        // uint[]: WideNode4 or WideNode8 words
VKRT_CONST(uint, WIDE_ENCODE_BINDING_WIDE_TRIANGLES, 3u);    // GpuTriangle[], the wide BVH's leaf order
VKRT_CONST(uint, WIDE_ENCODE_BINDING_WORK_IN, 4u);           // uvec2[]: (binary node, wide node) to encode
VKRT_CONST(uint, WIDE_ENCODE_BINDING_WORK_OUT, 5u);          // uvec2[]: the next level's work
VKRT_CONST(uint, WIDE_ENCODE_BINDING_COUNTERS, 6u);          // WideEncodeCounters
VKRT_CONST(uint, WIDE_ENCODE_WORKGROUP_SIZE, 64u);

// Error bits (WideEncodeCounters.error): the binary BVH needs the host
// encoder's leaf cutting or grouping (a leaf of more than 8 triangles, or a
// node whose leaf offsets exceed 5 bits).
VKRT_CONST(uint, WIDE_ENCODE_ERROR_LEAF_TOO_LARGE, 1u);
VKRT_CONST(uint, WIDE_ENCODE_ERROR_OFFSETS, 2u);

struct WideEncodePush {
  uint work_count;  // work items of this level
  uint pad0;
  uint pad1;
  uint pad2;
};

struct WideEncodeCounters {
  uint nodes;      // wide nodes allocated (node 0, the root, before the first level)
  uint triangles;  // wide leaf triangles placed
  uint next_work;  // work items written for the next level
  uint error;      // WIDE_ENCODE_ERROR_* bits
};

VKRT_NAMESPACE_END
#endif
