# The kernel table: every compute kernel vkrt runs, one row per variant,
#   vkrt_kernel(NAME SOURCE [DEFINE ...])
# NAME is the host's Kernel::NAME (the generated kernel_table.hpp) and the
# SPIR-V array NAME_spv; SOURCE is a .comp file here with a main(); each
# DEFINE is a -D macro. A variant is a row, never a file of its own. What
# a variant costs at run time: on lavapipe each pipeline a process uses is
# compiled once (then cached by Mesa), 0.2-10 s (docs/rendering-benchmarks.md);
# the host creates a pipeline on first use, once per Context
# (gpu/kernel_cache.hpp).

# ---- The LBVH builders' passes (docs/bvh.md): through descriptor bindings,
# and through buffer device addresses (lbvh_pipeline.hpp picks).
vkrt_kernel(lbvh_bounds lbvh_bounds.comp)
vkrt_kernel(lbvh_bounds_address lbvh_bounds.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_bounds_finalize lbvh_bounds_finalize.comp)
vkrt_kernel(lbvh_morton lbvh_morton.comp)
vkrt_kernel(lbvh_morton_address lbvh_morton.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_karras lbvh_karras.comp)
vkrt_kernel(lbvh_karras_address lbvh_karras.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_fit_boxes lbvh_fit_boxes.comp)
vkrt_kernel(lbvh_fit_boxes_address lbvh_fit_boxes.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_single_pass lbvh_single_pass.comp)
vkrt_kernel(lbvh_single_pass_address lbvh_single_pass.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_hploc lbvh_hploc.comp)
vkrt_kernel(lbvh_hploc_address lbvh_hploc.comp LBVH_DEVICE_ADDRESSES)
vkrt_kernel(lbvh_collapse lbvh_collapse.comp)
vkrt_kernel(lbvh_collapse_address lbvh_collapse.comp LBVH_DEVICE_ADDRESSES)

# ---- The pose pass (pose_pass.hpp): a deforming scene's vertices moved
# by morph targets and skins each frame, then gathered into triangles, and
# the level-order refit (level_refit.hpp) of its tree and its SAH cost
# (bvh_sah_pass.hpp: the rebuild rule).
vkrt_kernel(pose_vertices pose_vertices.comp)
vkrt_kernel(pose_gather pose_gather.comp)
vkrt_kernel(refit_levels refit_levels.comp)
vkrt_kernel(bvh_sah bvh_sah.comp)

# ---- The GPU radix sort (radix_sort.hpp): 32- and 64-bit keys, 64-bit
# counters as uint pairs or, where the device has shaderInt64, as uint64_t.
vkrt_kernel(radix_hist radix_hist.comp)
vkrt_kernel(radix_scan radix_scan.comp)
vkrt_kernel(radix_scatter32 radix_scatter.comp)
vkrt_kernel(radix_scatter32_int64 radix_scatter.comp RADIX_INT64)
vkrt_kernel(radix_scatter64 radix_scatter.comp RADIX_KEY64)
vkrt_kernel(radix_scatter64_int64 radix_scatter.comp RADIX_KEY64 RADIX_INT64)

# ---- The GPU wide-BVH encoder (wide_encode_pass.hpp) and grid build
# (grid_build_pass.hpp).
vkrt_kernel(wide_encode4 wide_encode.comp BVH_WIDTH=4)
vkrt_kernel(wide_encode8 wide_encode.comp BVH_WIDTH=8)
vkrt_kernel(grid_count grid_count.comp)
vkrt_kernel(grid_scan_blocks grid_scan_blocks.comp)
vkrt_kernel(grid_scan_sums grid_scan_sums.comp)
vkrt_kernel(grid_scan_add grid_scan_add.comp)
vkrt_kernel(grid_scatter grid_scatter.comp)

# ---- Tracing (trace_pass.hpp): one kernel per acceleration structure
# (accel/accel.hpp) and access, shared by vkrt trace, vkrt bench and the
# renderer's closest-hit and any-hit stages. Specialization constants
# choose the intersection tests, the alpha test and BVH depth tracking.
vkrt_kernel(trace_none trace.comp ACCEL_NONE)
vkrt_kernel(trace_none_address trace.comp ACCEL_NONE BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_grid trace.comp ACCEL_GRID)
vkrt_kernel(trace_grid_address trace.comp ACCEL_GRID BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_octree trace.comp ACCEL_OCTREE)
vkrt_kernel(trace_octree_address trace.comp ACCEL_OCTREE BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_kdtree trace.comp ACCEL_KDTREE)
vkrt_kernel(trace_kdtree_address trace.comp ACCEL_KDTREE BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_kdropes trace.comp ACCEL_KDROPES)
vkrt_kernel(trace_kdropes_address trace.comp ACCEL_KDROPES BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_bvh2 trace.comp ACCEL_BVH2)
vkrt_kernel(trace_bvh2_address trace.comp ACCEL_BVH2 BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_bvh4 trace.comp ACCEL_BVH4)
vkrt_kernel(trace_bvh4_address trace.comp ACCEL_BVH4 BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_bvh8 trace.comp ACCEL_BVH8)
vkrt_kernel(trace_bvh8_address trace.comp ACCEL_BVH8 BVH_DEVICE_ADDRESSES)
# Two levels (two_level_accel.hpp): instances over bottom-level BVHs of
# each layout; the top level is binary.
vkrt_kernel(trace_bvh2_two_level trace.comp ACCEL_BVH2 TRACE_TWO_LEVEL)
vkrt_kernel(trace_bvh4_two_level trace.comp ACCEL_BVH4 TRACE_TWO_LEVEL)
vkrt_kernel(trace_bvh8_two_level trace.comp ACCEL_BVH8 TRACE_TWO_LEVEL)
vkrt_kernel(trace_bvh2_two_level_address trace.comp ACCEL_BVH2 TRACE_TWO_LEVEL BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_bvh4_two_level_address trace.comp ACCEL_BVH4 TRACE_TWO_LEVEL BVH_DEVICE_ADDRESSES)
vkrt_kernel(trace_bvh8_two_level_address trace.comp ACCEL_BVH8 TRACE_TWO_LEVEL BVH_DEVICE_ADDRESSES)
# The binary BVH in subgroup packets (vkrt trace/bench --kernel packet).
vkrt_kernel(trace_bvh2_packet trace.comp ACCEL_BVH2 TRACE_PACKETS)
vkrt_kernel(trace_bvh2_packet_address trace.comp ACCEL_BVH2 TRACE_PACKETS BVH_DEVICE_ADDRESSES)
# The driver's acceleration structure by ray query (driver_as_build.hpp).
vkrt_kernel(trace_ray_query trace_ray_query.comp)

# ---- The wavefront renderer's stages (render_pass.hpp, docs/architecture.md):
# camera rays, shading of the closest hits (no traversal; the triangles
# read through bindings or device addresses, as the trace kernels read
# them), shadow-ray resolution, accumulation, and the queue bookkeeping.
vkrt_kernel(wf_generate wf_generate.comp)
vkrt_kernel(wf_shade wf_shade.comp)
vkrt_kernel(wf_shade_address wf_shade.comp BVH_DEVICE_ADDRESSES)
vkrt_kernel(wf_resolve wf_resolve.comp)
vkrt_kernel(wf_accumulate wf_accumulate.comp)
vkrt_kernel(wf_queue wf_queue.comp)

# ---- The display pass (display_pass.hpp): sums -> 8-bit image.
vkrt_kernel(display display.comp)
