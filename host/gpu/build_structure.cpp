#include "gpu/build_structure.hpp"

#include <algorithm>
#include <bit>
#include <chrono>

#include "bvh/metrics.hpp"
#include "check.hpp"
#include "gpu/grid_build_pass.hpp"

namespace vkrt {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <typename Node>
void upload(Context& context, const Scene& scene, GpuAccel& g, std::span<const Node> nodes,
            std::span<const uint32_t> refs) {
  g.nodes = make_storage_buffer(context, nodes);
  const std::vector<gpu::GpuTriangle> tris = triangles_in_order(scene.positions, refs);
  g.triangles = make_storage_buffer(context, std::span<const gpu::GpuTriangle>(tris));
  g.node_count = uint32_t(nodes.size());
  g.triangle_count = uint32_t(refs.size());
}

void set_box(GpuAccel& g, const Bounds& box) {
  g.cells.lo = glm::vec4(box.lo, 0.0f);
  g.cells.hi = glm::vec4(box.hi, 0.0f);
}

// The counts an octree and a k-d tree share, and their box.
template <typename Tree>
void record_tree(const Tree& t, StructureStats& s, GpuAccel& g) {
  set_box(g, t.box);
  s.nodes = t.nodes.size();
  s.leaves = t.leaves;
  s.empty_leaves = t.empty_leaves;
  s.refs = t.refs.size();
  s.depth = t.max_depth;
}

}  // namespace

BuiltStructure build_structure(Context& context, const Scene& scene, Accel kind, BuilderKind builder,
                               const StructureOptions& options, bool keep_host) {
  BuiltStructure out;
  out.kind = kind;
  out.gpu.accel = kind;
  StructureStats& s = out.stats;
  const uint32_t n = scene.triangle_count();
  switch (kind) {
    case Accel::Bvh2:
    case Accel::Bvh4:
    case Accel::Bvh8: {
      out.bvh = build_bvh(context, scene, builder);
      s.build_ms = out.bvh->host_ms;
      s.built_on = is_gpu_builder(builder) ? "gpu" : "cpu";
      encode_layout(context, scene, *out.bvh, kind);
      s.bytes = layout_bytes(out.bvh->gpu);
      s.nodes = out.bvh->gpu.node_count;
      s.refs = n;
      return out;
    }
    case Accel::None: {
      std::vector<uint32_t> ids(n);
      for (uint32_t i = 0; i < n; ++i) ids[i] = i;
      upload(context, scene, out.gpu, std::span<const gpu::GridCell>(), std::span<const uint32_t>(ids));
      out.gpu.node_count = n;  // nonzero: a scene to trace
      if (n > 0) set_box(out.gpu, scene.bounds());
      s.refs = n;
      s.bytes = 0;  // nothing beyond the triangles
      break;
    }
    case Accel::Grid: {
      if (options.grid_on_gpu) {
        GridBuildResult r = context.per_context<GridBuildPass>().build(scene.positions, options.grid_lambda);
        s.build_ms = r.host_ms;
        s.built_on = "gpu";
        out.gpu = std::move(r.gpu);
        s.nodes = s.leaves = r.frame.cell_count();
        s.refs = r.refs;
        s.res = r.frame.res;
        s.bytes = s.nodes * sizeof(gpu::GridCell) + 4 * s.refs;
        {  // read back (untimed): the empty cells for the stats, and the host form when asked
          Grid g = std::move(r.frame);
          if (n > 0) {
            g.cells = download<gpu::GridCell>(context, out.gpu.nodes, g.cell_count());
            const auto tris = download<gpu::GpuTriangle>(context, out.gpu.triangles, s.refs);
            g.refs.resize(tris.size());
            for (size_t i = 0; i < tris.size(); ++i) g.refs[i] = std::bit_cast<uint32_t>(tris[i].v0.w);
            // Increasing ids within a cell, as the host build has them (the atomics' order is not).
            for (const gpu::GridCell& c : g.cells) std::sort(g.refs.begin() + c.first, g.refs.begin() + c.first + c.count);
            for (const gpu::GridCell& c : g.cells) s.empty_leaves += c.count == 0;
          }
          if (keep_host) out.grid = std::move(g);
        }
        break;
      }
      const auto start = Clock::now();
      Grid g = build_grid(scene.positions, options.grid_lambda);
      s.build_ms = ms_since(start);
      upload(context, scene, out.gpu, std::span<const gpu::GridCell>(g.cells), std::span<const uint32_t>(g.refs));
      out.gpu.cells.lo = glm::vec4(g.lo, 0.0f);
      out.gpu.cells.hi = glm::vec4(g.hi(), 0.0f);
      out.gpu.cells.cell_size = glm::vec4(g.cell_size, 0.0f);
      out.gpu.cells.res = glm::uvec4(g.res, uint32_t(g.cell_count()));
      s.nodes = g.cells.size();
      for (const gpu::GridCell& c : g.cells) s.empty_leaves += c.count == 0;
      s.leaves = s.nodes;
      s.refs = g.refs.size();
      s.bytes = g.cells.size() * sizeof(gpu::GridCell) + 4 * s.refs;
      s.res = g.res;
      if (keep_host) out.grid = std::move(g);
      break;
    }
    case Accel::Octree: {
      const auto start = Clock::now();
      Octree t = build_octree(scene.positions, options);
      s.build_ms = ms_since(start);
      upload(context, scene, out.gpu, std::span<const gpu::OctNode>(t.nodes), std::span<const uint32_t>(t.refs));
      record_tree(t, s, out.gpu);
      s.bytes = t.nodes.size() * sizeof(gpu::OctNode) + 4 * s.refs;
      if (keep_host) out.octree = std::move(t);
      break;
    }
    case Accel::KdTree:
    case Accel::KdRopes: {
      const auto start = Clock::now();
      KdTree t = build_kdtree(scene.positions, options);
      std::vector<gpu::KdRopeNode> ropes;
      if (kind == Accel::KdRopes) ropes = build_kd_ropes(t);
      s.build_ms = ms_since(start);
      if (kind == Accel::KdRopes) {
        upload(context, scene, out.gpu, std::span<const gpu::KdRopeNode>(ropes), std::span<const uint32_t>(t.refs));
        s.bytes = ropes.size() * sizeof(gpu::KdRopeNode) + 4 * t.refs.size();
      } else {
        upload(context, scene, out.gpu, std::span<const gpu::KdNode>(t.nodes), std::span<const uint32_t>(t.refs));
        s.bytes = t.nodes.size() * sizeof(gpu::KdNode) + 4 * t.refs.size();
      }
      record_tree(t, s, out.gpu);
      if (keep_host) {
        out.kdtree = std::move(t);
        out.ropes = std::move(ropes);
      }
      break;
    }
  }
  return out;
}

}  // namespace vkrt
