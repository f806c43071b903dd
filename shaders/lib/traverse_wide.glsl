// Stack traversal of a wide compressed BVH (shaders/shared/wide_node.h,
// BVH_WIDTH 4 or 8 children per node), closest hit or any hit, with the same
// interface, options and results as traverse.glsl. Requires, before
// inclusion: BVH_WIDTH, buffer arrays `nodes` (WideNode[]) and `triangles`.
//
// Per node: one fetch (52 or 80 bytes); each child box is decoded (one exact
// multiply and one rounded add per bound, `precise` so that no compiler
// reorders it: the encoder checked those very values) and tested with the
// robust slab test against the ray's range at the node; then the hit leaf
// children are intersected in visit order, and the hit internal children
// kept as a bit mask in visit order. Visit order is by the
// ray's octant: position i holds slot i ^ octant, the encoder having placed
// children in the slots of their octants (near side first for that octant).
// The stack is compact: one entry per node with hit children left, holding
// the node's child_base, imask and the mask of children still to visit
// (Ylitie et al. 2017), so it holds at most one entry per tree level.
//
// hit_depth (TRAVERSE_TRACK_DEPTH) is the wide tree's depth of the node whose
// leaf child gave the closest hit (root = 1).
#ifndef VKRT_TRAVERSE_WIDE_GLSL
#define VKRT_TRAVERSE_WIDE_GLSL
#extension GL_EXT_control_flow_attributes : require
#include "wide_node.h"
#include "traverse_leaf.glsl"

uint wide_byte(uint word, uint slot) { return (word >> ((slot & 3u) * 8u)) & 0xFFu; }

// The word of a packed byte array holding slot `slot` (a select, not an index).
#if BVH_WIDTH == 8
#define WIDE_WORD(array, slot) ((slot) < 4u ? array[0] : array[1])
#else
#define WIDE_WORD(array, slot) array[0]
#endif

// A slot mask reordered into visit order: bit i of the result is bit
// i ^ octant of `mask` (each set octant bit swaps bits, pairs or nibbles).
uint visit_order(uint mask, uint octant) {
  if ((octant & 1u) != 0u) mask = ((mask & 0x55u) << 1u) | ((mask >> 1u) & 0x55u);
  if ((octant & 2u) != 0u) mask = ((mask & 0x33u) << 2u) | ((mask >> 2u) & 0x33u);
  if ((octant & 4u) != 0u) mask = ((mask & 0x0Fu) << 4u) | ((mask >> 4u) & 0x0Fu);
  return mask;
}

// traverse_from: from node `root` (the two-level walk's bottom levels,
// traverse_two_level.glsl, start at their mesh's root); traverse: node 0.
TraversalResult traverse_from(Ray ray, uint root, uint node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();

  vec3 origin = ray.origin_tmin.xyz;
  vec3 dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  if (!traceable(ray, node_count)) return result;  // NaN/inf rays and empty scenes miss at once
  result.hit.t = ray.dir_tmax.w;  // the current upper bound; reset to inf on a miss
  SlabRay sr = make_slab_ray(origin, dir);
  bool has_parallel = any(sr.parallel);
  TriangleRay wr = make_triangle_ray(origin, dir);
  // Sign bits of the direction (-0 counts as negative: either order is exact).
  uvec3 sign_bits = floatBitsToUint(dir) >> 31u;
  uint octant = sign_bits.x | sign_bits.y << 1u | (BVH_WIDTH == 8 ? sign_bits.z << 2u : 0u);

  // x = child_base; y = imask | children left to visit << 8 | node depth << 16.
  uvec2 stack[TRAVERSAL_STACK_SIZE];
  uint sp = 0u;
  uint node = root;
  uint depth = 1u;
  while (true) {
    result.nodes_visited++;
    WideNode n = nodes[node];
    vec3 grid_origin = vec3(n.origin_x, n.origin_y, n.origin_z);
    vec3 scale = vec3(wide_scale(n.exponents_imask & 0xFFu), wide_scale((n.exponents_imask >> 8u) & 0xFFu),
                      wide_scale((n.exponents_imask >> 16u) & 0xFFu));
    uint imask = n.exponents_imask >> 24u;
    uint leafmask = n.child_base_leafmask >> WIDE_CHILD_BASE_BITS;
    uint child_base = n.child_base_leafmask & WIDE_CHILD_BASE_MASK;
    // Every child box against the ray, slot by slot: the loop unrolls, so
    // each byte is read at a constant position.
    uint valid = imask | leafmask;
    uint hit = 0u;  // bit s: the child in slot s was hit
    [[unroll]] for (uint s = 0u; s < BVH_WIDTH; ++s) {
      if (((valid >> s) & 1u) == 0u) continue;
      const uint w = s >> 2u;
      precise vec3 lo = grid_origin + vec3(wide_byte(n.qlo_x[w], s), wide_byte(n.qlo_y[w], s),
                                           wide_byte(n.qlo_z[w], s)) * scale;
      precise vec3 hi = grid_origin + vec3(wide_byte(n.qhi_x[w], s), wide_byte(n.qhi_y[w], s),
                                           wide_byte(n.qhi_z[w], s)) * scale;
      float tnear;
      if (intersect_box(sr, has_parallel, lo, hi, tmin, result.hit.t, tnear)) hit |= 1u << s;
    }
    // Leaves now, in visit order; internal children as a mask in visit order.
    uint leaves = visit_order(hit & leafmask, octant);
    bool found = false;
    while (leaves != 0u) {
      uint slot = uint(findLSB(leaves)) ^ octant;
      leaves &= leaves - 1u;
      uint meta = wide_byte(WIDE_WORD(n.meta, slot), slot);
      uint slot_before = result.leaf_slot;
      float t_before = result.hit.t;
      test_leaf(wr, n.tri_base + (meta & 31u), (meta >> 5u) + 1u, tmin, any_hit, alpha_seed, result.hit,
                result.leaf_slot, result.tris_tested);
      if (TRAVERSE_TRACK_DEPTH && (result.leaf_slot != slot_before || result.hit.t != t_before)) result.hit_depth = depth;
      if (any_hit && result.hit.prim != HIT_NONE) {
        found = true;
        break;
      }
    }
    if (found) break;
    uint visit = visit_order(hit & imask, octant);  // bit i: slot i ^ octant, an internal child, was hit
    if (visit == 0u) {  // nothing here: continue with the children left on the top entry
      if (sp == 0u) break;
      uvec2 top = stack[--sp];
      child_base = top.x;
      imask = top.y & 0xFFu;
      visit = (top.y >> 8u) & 0xFFu;
      depth = top.y >> 16u;
    }
    uint i = uint(findLSB(visit));
    visit &= visit - 1u;
    if (visit != 0u) {
      if (sp == TRAVERSAL_STACK_SIZE) {  // impossible by construction (depth <= BVH_MAX_DEPTH)
        result.stack_overflow = true;
        break;
      }
      stack[sp++] = uvec2(child_base, imask | visit << 8u | depth << 16u);
    }
    uint slot = i ^ octant;
    node = child_base + uint(bitCount(imask & ((1u << slot) - 1u)));
    depth++;
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit, uint alpha_seed) {
  return traverse_from(ray, 0u, node_count, any_hit, alpha_seed);
}

TraversalResult traverse(Ray ray, uint node_count, bool any_hit) { return traverse(ray, node_count, any_hit, 0u); }

#endif
