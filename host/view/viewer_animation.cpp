// A scene's animation played in the viewer (docs/viewer.md "Animations"):
// its time advances with the wall clock (or by --animation-step per frame),
// loops at the end unless loop is off, and each new time poses the scene on
// the GPU and refits or rebuilds its BVH (gpu/deforming_accel.hpp), the
// renderer's shading normals posed with it. Space plays and pauses; the
// overlay's slider sets the time.
#include <algorithm>
#include <cmath>

#include "render_push.h"
#include "view/viewer_impl.hpp"
#include "vk/vk_check.hpp"

namespace vkrt::view {

void Viewer::start_animation() {
  scene_.deforming.reset();
  posed_time_ = -1;
  const Scene& scene = *scene_.scene;
  if (!scene.deformation) return;
  const Deformation& d = *scene.deformation;
  // The refit follows a GPU builder's parent links; a CPU builder's scene plays with the default builder's trees.
  const BuilderKind builder = is_gpu_builder(scene_.builder) ? scene_.builder : DEFAULT_BUILDER;
  if (builder != scene_.builder)
    say("note: " + builder_name(scene_.builder) + " is a CPU builder: the animation's trees are " +
        builder_name(builder) + "'s (refitted per frame)");
  if (options_.layout != Accel::Bvh2) say("note: the animation's BVH is traced in the bvh2 layout (refitted per frame)");
  const double start = options_.start_time && !anim_started_ ? *options_.start_time : d.start;
  scene_.deforming = std::make_shared<DeformingAccel>(context_, d, builder, start, DEFAULT_REBUILD_RATIO, scene.source);
  if (d.normals && (scene_.shading->features & gpu::RENDER_FEATURE_NORMALS))
    scene_.deforming->set_corner_normals(&scene_.shading->normals);
  controls_.anim_time = float(start);
  controls_.playing = !(options_.paused && !anim_started_);
  controls_.loop = options_.loop;
  posed_time_ = -1;  // the first frame poses (and writes the normals)
  anim_tick_ = Clock::now();
  anim_started_ = true;
  say(d.animation + " (" + std::to_string(d.start) + " to " + std::to_string(d.end) + " s): " +
      (controls_.playing ? "playing" : "paused") + (controls_.loop ? ", looping" : "") + " (space plays and pauses)");
}

void Viewer::advance_animation(FrameRecord& rec) {
  if (!scene_.deforming) return;
  const Deformation& d = *scene_.scene->deformation;
  const Clock::time_point now = Clock::now();
  const double dt = options_.animation_step > 0 ? options_.animation_step : ms_between(anim_tick_, now) / 1e3;
  anim_tick_ = now;
  double t = controls_.anim_time;
  if (controls_.playing && posed_time_ >= 0) {  // the first frame shows the start
    t += dt;
    const double length = d.end - d.start;
    if (controls_.loop && length > 0 && t >= d.end) {
      t = d.start + std::fmod(t - d.start, length);  // the end is the start again
    } else if (t > d.end) {  // no loop: it stops at the end
      t = d.end;
      controls_.playing = false;
    }
    controls_.anim_time = float(t);
  }
  if (double(controls_.anim_time) == posed_time_) return;
  t = controls_.anim_time;
  const Clock::time_point start = Clock::now();
  VK_CHECK(vkQueueWaitIdle(context_.queue()));  // frames in flight read the tree and the normals
  last_update_ = scene_.deforming->update(t);
  posed_time_ = t;
  if (last_update_.rebuilt && full_) rebind();  // a rebuilt tree is new buffers
  restart();
  rec.anim_time = t;
  rec.evaluate_ms = last_update_.evaluate_ms;
  rec.pose_ms = last_update_.pose_gpu_ms;
  rec.refit_ms = last_update_.refit_gpu_ms;
  rec.rebuilt = last_update_.rebuilt;
  rec.rebuild_ms = last_update_.rebuild_gpu_ms;
  rec.sah_ms = last_update_.sah_ms;
  rec.update_ms = ms_between(start, Clock::now());
}

}  // namespace vkrt::view
