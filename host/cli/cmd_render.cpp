// vkrt render: one ray per pixel centre, Lambert shading, PNG output.
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/trace_pass.hpp"
#include "render/camera_setup.hpp"

namespace vkrt::cli {

int run_render(int argc, char** argv) {
  Args args(argc, argv, 2, with_common_valued({"-o", "--width", "--height", "--builder"}), with_common_flags({}));
  if (args.positional().size() > 1) throw Error("render takes at most one scene");
  std::string scene_path = args.positional().empty() ? "" : args.positional()[0];
  std::string output = args.value_or("-o", "out/render.png");
  uint32_t width = args.uint_or("--width", 512, 1, 16384);
  uint32_t height = args.uint_or("--height", 512, 1, 16384);
  BuilderKind builder = parse_builder(args.value_or("--builder", builder_name(DEFAULT_BUILDER)));

  Stopwatch total;
  Scene scene = load_scene_logged(scene_path);
  Context context(context_options(args));
  BuiltBvh bvh = build_bvh(context, scene, builder);
  std::fprintf(stderr, "vkrt: built %s BVH on %s: %u nodes in %.1f ms\n", builder_name(builder).c_str(),
               context.info().name.c_str(), bvh.gpu.node_count, bvh.host_ms);
  GpuShading shading = upload_shading(context, scene);
  RenderPass pass(context);
  RenderOutput out = pass.render(bvh.gpu, shading, make_render_push(scene_camera(scene), width, height, {},
                                                                     bvh.gpu.node_count));
  if (out.stats.stack_overflows) throw Error(std::to_string(out.stats.stack_overflows) + " rays overflowed the traversal stack");
  std::filesystem::path path(output);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_png(output, out.image);
  double rays = double(width) * height;
  double mrays = out.gpu_ms > 0 ? rays / (out.gpu_ms * 1e3) : 0.0;
  double nodes = double(nodes_visited(out.stats)) / rays, tris = double(tris_tested(out.stats)) / rays;
  std::printf("%s: %ux%u, render %.1f ms GPU (%.2f Mrays/s, %.1f nodes and %.1f triangles per ray), total %.1f ms\n",
              output.c_str(), width, height, out.gpu_ms, mrays, nodes, tris, total.ms());
  return 0;
}

}  // namespace vkrt::cli
