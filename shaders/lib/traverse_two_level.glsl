// The two-level walk (gpu/two_level_accel.hpp): the top level's binary BVH
// over instance boxes in world space, and at each instance its mesh's
// bottom-level BVH (traverse_from of traverse.glsl or traverse_wide.glsl,
// whichever layout the kernel was built for) with the ray moved into the
// mesh's space. Written once for every bottom-level layout. Requires,
// besides the bottom level's `nodes` and `triangles`:
//   instance_nodes (BvhNode[]), instance_boxes (GpuTriangle[]: the top
//   level's leaves, instance id in v0.w), instances (GpuInstance[]).
//
// Exactness. The top level's boxes hold the transformed bottom-level root
// boxes rounded outward (two_level_accel.cpp), and the box test is the
// robust one, so no instance a ray passes through is skipped. In the mesh's
// space the ray is o' = W (o - T), d' = W d (W the inverse of the
// instance's linear part, T its translation, rounded to float from
// double); the watertight test then runs on the mesh's own float vertices,
// so rays that hit well inside a triangle hit it, and ties and edges
// between a mesh's triangles keep their exact rules. What the transform
// rounds (a few ulps of |W| |o - T| in the origin) decides only rays within
// that distance of an edge, as do the flattened triangles' own roundings
// (float(M v)): the tests measure both against the double-precision
// reference on the flattened triangles.
//
// The result names the flattened primitive (prim_offset + the bottom
// triangle's attribute id), with the flattened triangle's barycentrics
// (swapped on mirrored instances); leaf_slot is the bottom level's triangle
// slot and `instance` the instance (the renderer's shading reads both).
// Closest hit: ties at equal t go to the lower flattened id, as one level
// gives them. Depth tracking reports 0. The alpha test reads the meshes'
// attributes (scene/instances.hpp MeshAttributes) by the attribute id, at
// the mesh's own barycentrics.
#ifndef VKRT_TRAVERSE_TWO_LEVEL_GLSL
#define VKRT_TRAVERSE_TWO_LEVEL_GLSL
#include "bvh_node.h"
#include "instance.h"
#include "traverse_leaf.glsl"

// o' = L^-1 (o - T), d' = L^-1 d (instance.h). The origin is moved by the
// instance's translation first: o - T is exact where o is near T (within a
// factor of 2 per coordinate, Sterbenz), so a ray that starts on an
// instance far from the world's origin (a shadow ray) keeps the precision
// of its distance to the instance, not of its distance to the origin.
Ray ray_to_object(Ray ray, GpuInstance inst) {
  vec3 o = ray.origin_tmin.xyz - vec3(inst.world_to_object[0].w, inst.world_to_object[1].w, inst.world_to_object[2].w);
  vec3 d = ray.dir_tmax.xyz;
  vec3 oo = vec3(dot(inst.world_to_object[0].xyz, o), dot(inst.world_to_object[1].xyz, o),
                 dot(inst.world_to_object[2].xyz, o));
  vec3 dd = vec3(dot(inst.world_to_object[0].xyz, d), dot(inst.world_to_object[1].xyz, d),
                 dot(inst.world_to_object[2].xyz, d));
  return Ray(vec4(oo, ray.origin_tmin.w), vec4(dd, ray.dir_tmax.w));
}

// The instances of one top-level leaf, [first, first + count) of instance_boxes.
void visit_instances(Ray ray, uint first, uint count, bool any_hit, uint alpha_seed, inout TraversalResult result) {
  for (uint slot = first; slot < first + count; ++slot) {
    GpuInstance inst = instances[floatBitsToUint(instance_boxes[slot].v0.w)];
    Ray local = ray_to_object(ray, inst);
    local.dir_tmax.w = result.hit.t;  // the closest hit so far bounds the mesh's walk
    g_prim_offset = inst.prim_offset;
    TraversalResult r = traverse_from(local, inst.blas_root, inst.blas_nodes, any_hit, alpha_seed);
    result.nodes_visited += r.nodes_visited;
    result.tris_tested += r.tris_tested;
    result.stack_overflow = result.stack_overflow || r.stack_overflow;
    if (r.hit.prim == HIT_NONE) continue;
    uint prim = inst.prim_offset + r.hit.prim;  // r.hit.prim: the attribute id (instance.h)
    // r.hit.t <= result.hit.t: the lower id wins a tie.
    if (r.hit.t < result.hit.t || prim < result.hit.prim) {
      const bool mirrored = (inst.flags & INSTANCE_FLAG_MIRRORED) != 0u;
      result.hit = Hit(r.hit.t, prim, mirrored ? r.hit.v : r.hit.u, mirrored ? r.hit.u : r.hit.v);
      result.leaf_slot = r.leaf_slot;
      result.instance = floatBitsToUint(instance_boxes[slot].v0.w);
      if (any_hit) return;
    }
  }
}

// `instance_node_count`: the top level's nodes (0: no instances, every ray misses).
TraversalResult traverse_two_level(Ray ray, uint instance_node_count, bool any_hit, uint alpha_seed) {
  TraversalResult result = empty_traversal_result();
  vec3 origin = ray.origin_tmin.xyz;
  vec3 dir = ray.dir_tmax.xyz;
  float tmin = ray.origin_tmin.w;
  if (!traceable(ray, instance_node_count)) return result;
  result.hit.t = ray.dir_tmax.w;
  SlabRay sr = make_slab_ray(origin, dir);
  bool has_parallel = any(sr.parallel);

  uint stack[TRAVERSAL_STACK_SIZE];
  uint sp = 0u;
  uint node = 0u;
  while (true) {
    result.nodes_visited++;
    BvhNode n = instance_nodes[node];
    float tnear0, tnear1;
    bool hit0, hit1;
    enter_children(sr, has_parallel, n, tmin, result.hit.t, hit0, hit1, tnear0, tnear1);
    // Instances are visited nearest box first, so that the closest hit
    // so far culls the farther ones.
    if (hit0 && hit1 && n.child[0].count != 0u && n.child[1].count != 0u && tnear1 < tnear0) {
      visit_instances(ray, n.child[1].ref, n.child[1].count, any_hit, alpha_seed, result);
      if (any_hit && result.hit.prim != HIT_NONE) break;
      hit1 = false;
    }
    if (hit0 && n.child[0].count != 0u) {
      visit_instances(ray, n.child[0].ref, n.child[0].count, any_hit, alpha_seed, result);
      hit0 = false;
      if (any_hit && result.hit.prim != HIT_NONE) break;
    }
    if (hit1 && n.child[1].count != 0u) {
      visit_instances(ray, n.child[1].ref, n.child[1].count, any_hit, alpha_seed, result);
      hit1 = false;
      if (any_hit && result.hit.prim != HIT_NONE) break;
    }
    if (hit0 && hit1) {
      uint near_child = tnear0 <= tnear1 ? n.child[0].ref : n.child[1].ref;
      uint far_child = tnear0 <= tnear1 ? n.child[1].ref : n.child[0].ref;
      if (sp == TRAVERSAL_STACK_SIZE) {  // impossible by construction (depth <= BVH_MAX_DEPTH)
        result.stack_overflow = true;
        break;
      }
      stack[sp++] = far_child;
      node = near_child;
    } else if (hit0) {
      node = n.child[0].ref;
    } else if (hit1) {
      node = n.child[1].ref;
    } else {
      if (sp == 0u) break;
      node = stack[--sp];
    }
  }
  if (result.hit.prim == HIT_NONE) result.hit.t = 1.0 / 0.0;
  return result;
}

#endif
