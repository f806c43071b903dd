// A scene's animation played in the viewer (docs/viewer.md "Animations"):
// its time advances with the wall clock (or by --animation-step per frame),
// loops at the end unless loop is off, and each new time poses the scene on
// the GPU and refits or rebuilds its BVH (gpu/deforming_accel.hpp), the
// renderer's shading normals posed with it. Space plays and pauses; the
// overlay's slider sets the time.
#include <algorithm>
#include <cmath>

#include "gpu/rigid_instances.hpp"
#include "render_push.h"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

void Viewer::start_animation(ViewerScene& next, bool new_scene) {
  const Scene& scene = *next.scene;
  if (!scene.deformation) return;
  const Deformation& d = *scene.deformation;
  // The refit follows a GPU builder's parent links; a CPU builder's scene plays with the default builder's trees.
  const BuilderKind builder = is_gpu_builder(next.builder) ? next.builder : DEFAULT_BUILDER;
  // A builder switch keeps the animation where it is; a new scene starts it.
  const bool keep = !new_scene && scene_.animated;
  const double start = keep ? double(controls_.anim_time)
                            : options_.start_time && !anim_started_ ? *options_.start_time : d.start;
  // Made before the viewer's scene is replaced: a failure keeps the old one whole.
  if (next.two) {  // rigid motion: the top level alone (gpu/rigid_instances.hpp)
    next.animated = std::make_shared<RigidInstancesAccel>(context_, d, *scene.instances, next.two, start);
  } else {
    if (!keep) say("preparing the animation's per-frame update (its kernels compile once per Mesa cache)");
    auto deforming = std::make_shared<DeformingAccel>(context_, d, builder, start, DEFAULT_REBUILD_RATIO, scene.source);
    if (d.normals && (next.shading->features & gpu::RENDER_FEATURE_NORMALS))
      deforming->set_corner_normals(&next.shading->normals);
    next.animated = std::move(deforming);
  }
  if (next.animated->kernels_compiled())
    say("compiled " + std::to_string(next.animated->kernels_compiled()) + " kernels of the update in " +
        std::to_string(int(next.animated->compile_ms())) + " ms");
  posed_ = false;  // the next frame poses into the new tree (and writes the normals)
  anim_tick_ = Clock::now();
  if (keep) return;
  hold_first_ = true;  // a new scene's first frame shows its start
  if (builder != next.builder && !next.two)
    say("note: " + builder_name(next.builder) + " is a CPU builder: the animation's trees are " +
        builder_name(builder) + "'s (refitted per frame)");
  if (options_.layout != Accel::Bvh2 && !next.two)
    say("note: the animation's BVH is traced in the bvh2 layout (refitted per frame)");
  if (next.two) say("the animation moves instances only: each frame rebuilds the top level");
  controls_.anim_time = float(start);
  controls_.playing = !(options_.paused && !anim_started_);
  controls_.loop = options_.loop;
  anim_started_ = true;
  say(d.animation + " (" + std::to_string(d.start) + " to " + std::to_string(d.end) + " s): " +
      (controls_.playing ? "playing" : "paused") + (controls_.loop ? ", looping" : "") + " (space plays and pauses)");
}

void Viewer::advance_animation(FrameRecord& rec) {
  if (!scene_.animated) return;
  const Deformation& d = *scene_.scene->deformation;
  const Clock::time_point now = Clock::now();
  const double dt = options_.animation_step > 0 ? options_.animation_step : ms_between(anim_tick_, now) / 1e3;
  anim_tick_ = now;
  double t = controls_.anim_time;
  if (controls_.playing && !hold_first_) {
    if (!controls_.loop && t >= d.end) t = d.start;  // played again after it stopped at the end
    t += dt;
    const double length = d.end - d.start;
    if (controls_.loop && length > 0 && t >= d.end) {
      t = d.start + std::fmod(t - d.start, length);  // the end is the start again
    } else if (t >= d.end) {  // no loop: it stops at the end
      t = d.end;
      controls_.playing = false;
    }
    controls_.anim_time = float(t);
  }
  if (posed_ && double(controls_.anim_time) == posed_time_) return;
  t = controls_.anim_time;
  const Clock::time_point start = Clock::now();
  VK_CHECK(vkQueueWaitIdle(context_.queue()));  // frames in flight read the tree and the normals
  last_update_ = scene_.animated->update(t);
  posed_time_ = t;
  posed_ = true;
  hold_first_ = false;
  if (last_update_.rebuilt && full_) rebind();  // a rebuilt tree is new buffers
  restart();
  rec.posed = true;
  rec.anim_time = t;
  rec.evaluate_ms = last_update_.evaluate_ms;
  rec.pose_ms = last_update_.pose_gpu_ms;
  rec.refit_ms = last_update_.refit_gpu_ms;
  rec.rebuilt = last_update_.rebuilt;
  rec.rebuild_ms = last_update_.rebuild_gpu_ms;
  rec.sah_ms = last_update_.sah_ms;
  rec.top_gpu_ms = last_update_.top_gpu_ms;
  rec.update_ms = ms_between(start, Clock::now());
}

}  // namespace vkrt::view
