// The viewer's window-free logic: the progressive accumulation order
// (render/progressive.hpp) and its bit-identity with the headless render,
// the frame-time budget (render/frame_budget.hpp), view scripts and the
// frame summary (interactive/).
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "check.hpp"
#include "gpu/build_bvh.hpp"
#include "gpu/render_pass.hpp"
#include "render/gpu_shading.hpp"
#include "interactive/frame_log.hpp"
#include "interactive/view_script.hpp"
#include "render/camera_setup.hpp"
#include "render/frame_budget.hpp"
#include "render/progressive.hpp"
#include "scene/default_scene.hpp"
#include "test_support.hpp"

namespace vkrt {
namespace {

// Replays a schedule: every pixel must get samples 0, 1, 2, ... in order,
// each once, and no dispatch may exceed the ray budget.
struct Replay {
  std::vector<uint32_t> next_sample;
  uint64_t budget, rays_per_sample;
  size_t dispatches = 0;
  void apply(const std::vector<gpu::RenderTile>& pushes) {
    for (const gpu::RenderTile& p : pushes) {
      ++dispatches;
      ASSERT_GT(p.tile_pixels, 0u);
      ASSERT_GT(p.sample_count, 0u);
      ASSERT_LE(p.sample_count, MAX_SAMPLES_PER_PASS);
      ASSERT_TRUE(uint64_t(p.tile_pixels) * p.sample_count * rays_per_sample <= budget || p.tile_pixels == 1);
      for (uint32_t i = p.tile_first; i < p.tile_first + p.tile_pixels; ++i) {
        ASSERT_EQ(next_sample[i], p.sample_begin) << "pixel " << i << " got samples out of order";
        next_sample[i] += p.sample_count;
      }
    }
  }
};

TEST(ProgressiveSchedule, TheWorkedExampleOfTheHeader) {
  ProgressiveSchedule s;
  s.reset(10, 4, 1, 1000);
  std::vector<gpu::RenderTile> a = s.next(25);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].tile_first, 0u);
  EXPECT_EQ(a[0].tile_pixels, 10u);
  EXPECT_EQ(a[0].sample_begin, 0u);
  EXPECT_EQ(a[0].sample_count, 2u);
  EXPECT_EQ(a[1].tile_first, 0u);
  EXPECT_EQ(a[1].tile_pixels, 5u);
  EXPECT_EQ(a[1].sample_begin, 2u);
  EXPECT_EQ(a[1].sample_count, 1u);
  EXPECT_EQ(s.completed_spp(), 2u);
  std::vector<gpu::RenderTile> b = s.next(25);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].tile_first, 5u);
  EXPECT_EQ(b[0].tile_pixels, 5u);
  EXPECT_EQ(b[0].sample_begin, 2u);
  EXPECT_EQ(b[1].tile_pixels, 10u);
  EXPECT_EQ(b[1].sample_begin, 3u);
  EXPECT_EQ(b[1].sample_count, 1u);
  EXPECT_TRUE(s.done());
  EXPECT_EQ(s.pixel_samples_done(), 40u);
  EXPECT_TRUE(s.next(100).empty());
}

TEST(ProgressiveSchedule, EveryPixelGetsItsSamplesInOrderWithinTheRayBudget) {
  for (uint32_t pixels : {1u, 7u, 1000u, 4099u}) {
    for (uint64_t per_frame : {1ull, 3ull, 999ull, 20000ull, 1ull << 22}) {
      for (uint64_t rays : {1ull, 3ull}) {
        ProgressiveSchedule s;
        const uint64_t budget = 5000;
        s.reset(pixels, 70, rays, budget);
        Replay r{std::vector<uint32_t>(pixels, 0), budget, rays};
        for (int frame = 0; frame < 1000000 && !s.done(); ++frame) {
          uint64_t before = s.pixel_samples_done();
          r.apply(s.next(per_frame));
          ASSERT_GT(s.pixel_samples_done(), before) << "no progress";
          ASSERT_LE(s.pixel_samples_done() - before, std::max<uint64_t>(per_frame, 1)) << "over the frame's budget";
          uint32_t min_samples = *std::min_element(r.next_sample.begin(), r.next_sample.end());
          ASSERT_EQ(s.completed_spp(), min_samples);
        }
        ASSERT_TRUE(s.done()) << pixels << " pixels, " << per_frame << " per frame";
        for (uint32_t n : r.next_sample) ASSERT_EQ(n, 70u);
      }
    }
  }
}

TEST(ProgressiveSchedule, NoPixelsIsDoneAtOnce) {
  ProgressiveSchedule s;
  s.reset(0, 16, 1, 100);
  EXPECT_TRUE(s.done());
  EXPECT_TRUE(s.next(10).empty());
}

// The viewer's order (sample by sample over the image, small uneven
// chunks) gives the same sums as the headless render (tile by tile), bit
// for bit, through the same RenderPass::record.
TEST(ProgressiveSchedule, AccumulatesTheHeadlessRenderBitForBit) {
  Context& ctx = test::context();
  Scene scene = load_default_scene();
  BuiltBvh bvh = build_bvh(ctx, scene, DEFAULT_BUILDER);
  GpuShading shading = upload_shading(ctx, scene);
  RenderSettings settings;
  settings.width = 37;
  settings.height = 23;
  settings.spp = 9;
  settings.sampler = gpu::SAMPLER_STRATIFIED;
  settings.ao_samples = 2;
  settings.integrator = gpu::INTEGRATOR_DIRECT;
  gpu::RenderParams params =
      make_render_params(scene_camera(scene, settings.width, settings.height), settings, scene.bounds(), bvh.gpu.node_count, shading.lighting);
  RenderPass pass(ctx);
  RenderOutput headless = pass.render(bvh.gpu, shading, params);

  RenderTarget target(ctx, params.width, params.height, false);
  RenderBinding binding = pass.bind(bvh.gpu, shading, target);
  ProgressiveSchedule schedule;
  schedule.reset(params.width * params.height, params.spp, rays_per_sample(params), 2000);
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { pass.record_params(cmd, binding, params); });
  size_t frames = 0;
  while (!schedule.done()) {
    std::vector<gpu::RenderTile> pushes = schedule.next(333 + 17 * frames++);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
      for (const gpu::RenderTile& p : pushes) pass.record(cmd, binding, p);
    });
  }
  EXPECT_GT(frames, 5u);
  Image progressive = target.download_linear(ctx);
  ASSERT_EQ(progressive.pixels.size(), headless.image.pixels.size());
  size_t differ = 0;
  for (size_t i = 0; i < progressive.pixels.size(); ++i)
    differ += std::memcmp(&progressive.pixels[i], &headless.image.pixels[i], sizeof(glm::vec4)) != 0;
  EXPECT_EQ(differ, 0u) << "pixels that differ in some bit";
}

TEST(FrameBudget, UnmeasuredDefaultsThenFitsTheTarget) {
  FrameBudget b(30.0);
  EXPECT_EQ(b.still_pixel_samples(), 1u << 14);
  EXPECT_FLOAT_EQ(b.preview_scale(1000000), 0.25f);
  b.record(100000, 5.0, 10.0);  // 5e-5 ms per pixel-sample, 10 ms besides
  EXPECT_DOUBLE_EQ(b.cost_ms_per_pixel_sample(), 5e-5);
  EXPECT_EQ(b.still_pixel_samples(), 200000u);  // (30 - 10) / 5e-5 = 400000, at most twice the last frame's
  b.record(200000, 10.0, 10.0);
  EXPECT_EQ(b.still_pixel_samples(), 400000u);  // now within twice the last
  // s^2 * 1e6 * 5e-5 <= 20  ->  s <= 0.632, stepped down to 5/8.
  EXPECT_FLOAT_EQ(b.preview_scale(1000000), 0.625f);
  EXPECT_FLOAT_EQ(b.preview_scale(10), 1.0f);
  b.reset();
  EXPECT_EQ(b.still_pixel_samples(), 1u << 14);
}

TEST(FrameBudget, OneSlowFrameDoesNotShrinkTheNext) {
  FrameBudget b(30.0);
  for (int i = 0; i < 4; ++i) b.record(100000, 20.0, 10.0);
  b.record(100000, 8000.0, 10.0);  // a shader compiled on first use
  EXPECT_EQ(b.still_pixel_samples(), 100000u);
  // A lasting change is followed within three frames.
  for (int i = 0; i < 2; ++i) b.record(100000, 80.0, 10.0);
  EXPECT_EQ(b.still_pixel_samples(), 25000u);
}

TEST(FrameBudget, PreviewScaleStaysInItsSteps) {
  FrameBudget b(33.0);
  b.record(1000, 1000.0, 0.0);  // extremely slow
  EXPECT_FLOAT_EQ(b.preview_scale(1000000), 0.125f);
  EXPECT_GE(b.still_pixel_samples(), 1u);
}

TEST(ViewScript, ParsesActionsInFrameOrder) {
  auto actions = parse_view_script("# a comment\n5 builder sah-sweep\n2 resize 320 200  # trailing\n\n9 minimise\n",
                                   "s.txt");
  ASSERT_EQ(actions.size(), 3u);
  EXPECT_EQ(actions[0].frame, 2u);
  EXPECT_EQ(actions[0].name, "resize");
  EXPECT_EQ(actions[0].args, (std::vector<std::string>{"320", "200"}));
  EXPECT_EQ(actions[1].name, "builder");
  EXPECT_EQ(actions[2].line, 5);
}

TEST(ViewScript, MalformedLinesNameFileAndLine) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {{"x resize 1 2", "s.txt:1: 'x' is not a frame number"},
               {"1\n2 jump", "s.txt:1: an action must follow"},
               {"1 jump", "s.txt:1: unknown action 'jump'"},
               {"\n1 resize 10", "s.txt:2: resize takes 2 argument(s), not 1"},
               {"1 zoom far", "s.txt:1: zoom: 'far' is not a number"},
               {"-1 restore", "s.txt:1: '-1' is not a frame number"},
               {"1 resize 0 10", "s.txt:1: resize: '0' is outside [1, 16384]"},
               {"1 resize 10 2.5", "s.txt:1: resize: '2.5' is not an integer"},
               {"1 ao -1", "s.txt:1: ao: '-1' is outside [0, 1024]"},
               {"1 ao-distance inf", "s.txt:1: ao-distance: 'inf' is not a number"},
               {"1 ao-distance nan", "s.txt:1: ao-distance: 'nan' is not a number"},
               {"1 exposure 99", "s.txt:1: exposure: '99' is outside [-64, 64]"},
               {"1 spp-per-frame many", "s.txt:1: spp-per-frame: 'many' is not a number"},
               {"1 builder bogus", "s.txt:1: builder: unknown builder 'bogus'"},
               {"1 view fancy", "s.txt:1: view: unknown view mode 'fancy'"},
               {"1 shadows maybe", "s.txt:1: shadows: 'maybe' is not on or off"},
               {"1 key z", "s.txt:1: key: unknown key 'z'"}};
  for (const Case& c : cases) {
    try {
      parse_view_script(c.text, "s.txt");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_view_script(test::temp_path("no-such-script.txt")), Error);
}

TEST(FrameLog, SummaryUsesRenderedFramesAfterTheWarmUp) {
  std::vector<FrameRecord> frames;
  for (uint32_t i = 0; i < 30; ++i) {
    FrameRecord r;
    r.frame = i;
    r.rendered = i != 12;                  // one minimised frame
    r.moving = i % 2 == 1;
    r.ms = i < 10 ? 500.0 : 10.0 + i;      // a slow warm-up
    r.render_ms = r.ms / 2;
    r.rays = 1000000;
    frames.push_back(r);
  }
  FrameSummary all = summarize_frames(frames, 10);
  EXPECT_EQ(all.frames, 19u);  // 20 after the warm-up, less the minimised one
  EXPECT_DOUBLE_EQ(all.ms.max, 39.0);
  // Nearest rank: the 95th percentile of 19 values is the 19th (ceil(18.05)).
  EXPECT_DOUBLE_EQ(all.ms.p95, 39.0);
  EXPECT_NEAR(all.share_render, 0.5, 1e-12);
  FrameSummary moving = summarize_frames(frames, 10, 1);
  EXPECT_EQ(moving.frames, 10u);
  EXPECT_DOUBLE_EQ(moving.ms.min, 21.0);
  EXPECT_NEAR(moving.fps, 1000.0 / 30.0, 1e-9);  // median of 21, 23, ..., 39
}

}  // namespace
}  // namespace vkrt
