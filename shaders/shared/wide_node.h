// Wide BVH node layouts (4 and 8 children) with quantised child boxes, after
// Ylitie, Karras & Laine, "Efficient Incoherent Ray Traversal on GPUs Through
// Compressed Wide BVHs" (HPG 2017). Encoded from any builder's binary BVH by
// host/bvh/wide_bvh.cpp; traced by shaders/lib/traverse_wide.glsl.
//
// A node stores, for each of its W child slots, the child's box as 8-bit
// integers on a per-node grid: axis k of slot i decodes to
//     lo_k = origin_k + float(qlo_k[i]) * 2^(e_k - 127)
//     hi_k = origin_k + float(qhi_k[i]) * 2^(e_k - 127)
// The product is exact (8 significant bits times a power of two, never a
// denormal since e_k >= 1), so the decode is one rounded addition in C++ and
// in GLSL alike (an FMA gives the same result). The encoder checks every
// decoded bound with that same arithmetic, also flushed to zero as a device
// may do, and moves it outward until the decoded box contains the exact one:
// no ray is lost to quantisation.
//
// Children: slot i is an internal node when bit i of imask is set, a leaf
// when bit i of leafmask is set, empty otherwise. Internal children are
// consecutive nodes from child_base in slot order (slot i is node
// child_base + bitCount(imask & ((1 << i) - 1))). A leaf's triangles are
// [tri_base + offset, tri_base + offset + count) with meta byte i =
// (count - 1) << 5 | offset: 1 to 8 triangles, offsets 0 to 31.
// Byte i of a packed word array (meta, qlo_*, qhi_*) is bits 8(i%4) to
// 8(i%4)+7 of word i/4.
//
// Slots follow the ray octant: the encoder puts a child in slot s when its
// centre lies, from the node's centre, towards the side whose sign bits are s
// (bit 0 = +x, bit 1 = +y, bit 2 = +z; 4-wide nodes use x and y), so a ray
// with direction sign bits o visits slots in the order i ^ o, near to far.
//
// Node 0 is the root. Layout: std430, 4-byte words only (52 and 80 bytes).
#ifndef VKRT_WIDE_NODE_H
#define VKRT_WIDE_NODE_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

VKRT_CONST(uint, WIDE_CHILD_BASE_BITS, 24u);       // child_base: nodes below 2^24
VKRT_CONST(uint, WIDE_CHILD_BASE_MASK, 0xFFFFFFu);
VKRT_CONST(uint, WIDE_MAX_LEAF_TRIANGLES, 8u);
VKRT_CONST(uint, WIDE_MAX_LEAF_OFFSET, 31u);

// exponents_imask: bytes 0-2 = biased exponents e_x, e_y, e_z (1 to 254);
// byte 3 = imask. child_base_leafmask: bits 0-23 = child_base, 24-31 =
// leafmask.
struct WideNode4 {
  float origin_x;
  float origin_y;
  float origin_z;
  uint exponents_imask;
  uint child_base_leafmask;
  uint tri_base;
  uint meta[1];
  uint qlo_x[1];
  uint qlo_y[1];
  uint qlo_z[1];
  uint qhi_x[1];
  uint qhi_y[1];
  uint qhi_z[1];
};

struct WideNode8 {
  float origin_x;
  float origin_y;
  float origin_z;
  uint exponents_imask;
  uint child_base_leafmask;
  uint tri_base;
  uint meta[2];
  uint qlo_x[2];
  uint qlo_y[2];
  uint qlo_z[2];
  uint qhi_x[2];
  uint qhi_y[2];
  uint qhi_z[2];
};

// 2^(biased - 127) for a biased exponent in [1, 254]: a normal float.
VKRT_FN float wide_scale(uint biased_exponent) { return uintBitsToFloat(biased_exponent << 23); }

// One decoded bound: origin + q * scale, one rounding (see above).
VKRT_FN float wide_decode(float origin, uint q, float scale) { return origin + float(q) * scale; }

VKRT_NAMESPACE_END

// GLSL: a shader compiled for one width (BVH_WIDTH 4 or 8) reads WideNode.
#if !defined(__cplusplus) && defined(BVH_WIDTH)
#if BVH_WIDTH == 8
#define WideNode WideNode8
#elif BVH_WIDTH == 4
#define WideNode WideNode4
#else
#error BVH_WIDTH must be 4 or 8
#endif
#endif
#endif
