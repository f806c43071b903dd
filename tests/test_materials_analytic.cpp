// Materials against what they must do, pixel by pixel, on scenes built for
// each: an alpha-masked quad casts the shadow of its mask (and is seen only
// where opaque); a BLEND quad lets 1 - alpha of the light and the view
// through (stochastic transparency, in the mean); a normal-mapped plane
// shades as the same plane with the geometry displaced; a white furnace
// returns the environment times the BRDF's own directional albedo. Both
// integrators, and the CPU mirror per pixel on the same scenes.
#include <cmath>

#include <gtest/gtest.h>

#include "bsdf.h"
#include "render_helpers.hpp"
#include "shading_scenes.hpp"

namespace vkrt {
namespace {

using test::Corner;
using test::SceneBuilder;

std::string integrator_label(const testing::TestParamInfo<uint32_t>& info) {
  return info.param == gpu::INTEGRATOR_PATH ? "Path" : "Direct";
}

glm::dvec3 dvec(glm::vec4 v) { return glm::dvec3(glm::vec3(v)); }

// A ray through image position `pos`, in double.
struct DRay {
  glm::dvec3 o, d;
  glm::dvec3 at_z(double z) const { return o + ((z - o.z) / d.z) * d; }
};
DRay pixel_ray(const gpu::RenderParams& params, glm::vec2 pos) {
  Ray r = camera_ray(params, pos);
  return {dvec(r.origin_tmin), dvec(r.dir_tmax)};
}

// --- Alpha ----------------------------------------------------------------

const gpu::BsdfInput WHITE_BSDF{glm::vec3(0.8f), 0.0f, 0.7f};
const glm::vec3 TOWARDS_LIGHT = glm::normalize(glm::vec3(-0.8f, -0.5f, 1.0f));
constexpr float SUN_LUX = 3.0f;
constexpr double QUAD_Z = 0.7, QUAD_HALF = 0.6;
constexpr uint32_t MASK_CELLS = 6;  // the mask: a 6 x 6 checker, opaque where column + row is even

// The plane z = 0 ([-4, 4]^2) and a quad at z = 0.7 ([-0.6, 0.6]^2, uv =
// (x, y) mapped to [0, 1]^2) of material `quad`, lit by a sun 44 degrees
// up from -x, -y, seen from the other side so that the shadow shows.
Scene alpha_scene(const Material& quad, const Texture* mask) {
  SceneBuilder b("alpha quad over a plane");
  uint32_t plane = b.material(test::make_material(glm::vec3(0.8f), 0.0f, 0.7f));
  Material q = quad;
  if (mask) q.base_color_texture.texture = int32_t(b.texture(*mask));
  uint32_t m = b.material(q);
  b.quad({glm::vec3(-4, -4, 0), glm::vec3(4, -4, 0), glm::vec3(4, 4, 0), glm::vec3(-4, 4, 0)}, plane);
  float h = float(QUAD_HALF), z = float(QUAD_Z);
  b.quad({glm::vec3(-h, -h, z), glm::vec3(h, -h, z), glm::vec3(h, h, z), glm::vec3(-h, h, z)}, m);
  Light sun;
  sun.type = Light::Type::Directional;
  sun.intensity = SUN_LUX;
  sun.direction = -TOWARDS_LIGHT;
  b.light(sun);
  b.look_at(glm::vec3(1.2f, 1.0f, 3.0f), glm::vec3(-0.3f, -0.2f, 0), glm::vec3(0, 1, 0), glm::radians(50.0f));
  return b.finish();
}

Texture checker_mask() {
  std::vector<uint8_t> texels;
  for (uint32_t row = 0; row < MASK_CELLS; ++row)
    for (uint32_t col = 0; col < MASK_CELLS; ++col) texels.insert(texels.end(), {255, 255, 255, uint8_t((col + row) % 2 ? 0 : 255)});
  return test::make_texture(MASK_CELLS, MASK_CELLS, texels, true);
}

// Where the quad's plane is crossed at q: inside the quad, and on an opaque
// cell of the mask (texel (floor(u W), floor(v H)), row 0 at v = 0).
bool in_quad(glm::dvec3 q) { return std::abs(q.x) < QUAD_HALF && std::abs(q.y) < QUAD_HALF; }
bool opaque_at(glm::dvec3 q) {
  if (!in_quad(q)) return false;
  auto col = uint32_t((q.x + QUAD_HALF) / (2 * QUAD_HALF) * MASK_CELLS);
  auto row = uint32_t((q.y + QUAD_HALF) / (2 * QUAD_HALF) * MASK_CELLS);
  return (col + row) % 2 == 0;
}

enum class Seen { Quad, LitPlane, ShadowedPlane, Mixed };

// What a camera ray sees: the quad where it crosses an opaque cell, else
// the plane, lit unless the way to the sun crosses an opaque cell.
// `solid(q)`: whether the quad is there at q.
template <class Solid>
Seen seen_at(const gpu::RenderParams& params, glm::vec2 pos, Solid solid) {
  DRay r = pixel_ray(params, pos);
  if (solid(r.at_z(QUAD_Z))) return Seen::Quad;
  glm::dvec3 p = r.at_z(0.0);
  glm::dvec3 l(TOWARDS_LIGHT);
  glm::dvec3 q = p + (QUAD_Z / l.z) * l;
  return solid(q) ? Seen::ShadowedPlane : Seen::LitPlane;
}

// The same over the pixel's footprint widened by a tenth of a pixel (9 x 9
// points): Mixed unless every point agrees.
template <class Solid>
Seen seen_by_pixel(const gpu::RenderParams& params, uint32_t x, uint32_t y, Solid solid) {
  Seen first = seen_at(params, glm::vec2(x - 0.1f, y - 0.1f), solid);
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 8; ++i)
      if (seen_at(params, glm::vec2(x - 0.1f + 1.2f * i / 8.0f, y - 0.1f + 1.2f * j / 8.0f), solid) != first)
        return Seen::Mixed;
  return first;
}

// The sun's light reflected towards the camera by a surface facing +z at
// the pixel centre's hit on z = `z`.
glm::dvec3 sunlit(const gpu::RenderParams& params, uint32_t x, uint32_t y, double z) {
  DRay r = pixel_ray(params, glm::vec2(x + 0.5f, y + 0.5f));
  glm::vec3 wo = glm::vec3(glm::normalize(-r.d));
  return glm::dvec3(gpu::bsdf_eval(WHITE_BSDF, wo, TOWARDS_LIGHT)) * double(SUN_LUX);
}

bool near_rel(glm::dvec3 got, glm::dvec3 expected, double tolerance) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(got[k] - expected[k]) <= tolerance * expected[k])) return false;
  return true;
}

// Each pixel that sees one thing over its whole footprint: an opaque cell
// of the quad, lit; the plane in the mask's shadow, exactly 0 (nothing else
// lights it); the plane in the sun, lit as without the quad (0.5%: the sun
// is the same everywhere, the view direction varies across a pixel). Direct
// light: with paths, light reaches the shadow from the plane by way of the
// quad's underside, as it should.
TEST(AlphaMask, QuadCastsTheShadowOfItsMask) {
  Material quad = test::make_material(glm::vec3(0.8f), 0.0f, 0.7f);
  quad.alpha_mode = AlphaMode::Mask;
  quad.alpha_cutoff = 0.5f;
  quad.double_sided = true;
  Texture mask = checker_mask();
  Scene scene = alpha_scene(quad, &mask);
  RenderSettings s = test::small_settings(64, 64, 4, gpu::SAMPLER_STRATIFIED, gpu::FILTER_BOX);
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  size_t count[4] = {}, bad = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      Seen seen = seen_by_pixel(r.params, x, y, opaque_at);
      ++count[int(seen)];
      glm::dvec3 got = dvec(r.out.image.pixels[y * s.width + x]);
      bool ok = true;
      if (seen == Seen::ShadowedPlane) ok = got == glm::dvec3(0.0);
      glm::dvec3 expected(0.0);
      if (seen == Seen::LitPlane) expected = sunlit(r.params, x, y, 0.0);
      if (seen == Seen::Quad) expected = sunlit(r.params, x, y, QUAD_Z);
      if (seen == Seen::LitPlane || seen == Seen::Quad) ok = near_rel(got, expected, 5e-3);
      if (!ok && bad++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << " (" << int(seen) << "): " << got.x << " " << got.y << " " << got.z
                      << ", expected " << expected.x;
    }
  EXPECT_EQ(bad, 0u);
  size_t pixels = s.width * s.height;
  EXPECT_GT(count[int(Seen::ShadowedPlane)], pixels / 40) << "shadowed pixels";
  EXPECT_GT(count[int(Seen::Quad)], pixels / 40) << "pixels of the quad's opaque cells";
  EXPECT_GT(count[int(Seen::LitPlane)], pixels / 2) << "lit pixels, through the mask's holes among them";
  EXPECT_LT(count[int(Seen::Mixed)], pixels / 4) << "pixels on an edge";
}

class AlphaMaskMirror : public testing::TestWithParam<uint32_t> {};

TEST_P(AlphaMaskMirror, GpuMatchesCpuMirrorPerPixel) {
  Material quad = test::make_material(glm::vec3(0.8f), 0.0f, 0.7f);
  quad.alpha_mode = AlphaMode::Mask;
  Texture mask = checker_mask();
  RenderSettings s = test::small_settings(32, 32, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_TENT);
  s.integrator = GetParam();
  test::expect_matches_cpu(alpha_scene(quad, &mask), s);
}

// The alpha test samples level 0 through a function of its own
// (sample_texture_level0): a mask under KHR_texture_transform (rotated a
// quarter turn, scaled by 1.5, offset) matches the CPU mirror per pixel too.
TEST_P(AlphaMaskMirror, TransformedMaskMatchesCpuMirrorPerPixel) {
  Material quad = test::make_material(glm::vec3(0.8f), 0.0f, 0.7f);
  quad.alpha_mode = AlphaMode::Mask;
  quad.base_color_texture.transform = glm::mat3x2(0.0f, 1.5f, -1.5f, 0.0f, 0.25f, 0.1f);
  Texture mask = checker_mask();
  RenderSettings s = test::small_settings(32, 32, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_TENT);
  s.integrator = GetParam();
  test::expect_matches_cpu(alpha_scene(quad, &mask), s);
}

INSTANTIATE_TEST_SUITE_P(Integrators, AlphaMaskMirror, testing::Values(gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH),
                         integrator_label);

// BLEND with alpha 0.3: in the mean over the pixels of each kind, the
// plane in the quad's shadow receives 0.7 of the sun, and a pixel that
// sees the lit plane through the quad shows 0.3 of the quad's colour and
// 0.7 of the plane's; each within 0.03 (64 samples per pixel, over a
// hundred pixels).
TEST(AlphaBlend, StochasticTransparencyPassesOneMinusAlpha) {
  Material quad = test::make_material(glm::vec3(0.8f), 0.0f, 0.7f);
  quad.alpha_mode = AlphaMode::Blend;
  quad.base_color.w = 0.3f;
  quad.double_sided = true;
  Scene scene = alpha_scene(quad, nullptr);
  RenderSettings s = test::small_settings(48, 48, 64, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  double shadow_got = 0, shadow_lit = 0, through_got = 0, through_expected = 0;
  size_t shadow_n = 0, through_n = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      glm::dvec3 got = dvec(r.out.image.pixels[y * s.width + x]);
      Seen seen = seen_by_pixel(r.params, x, y, in_quad);
      if (seen == Seen::ShadowedPlane) {
        shadow_got += got.y;
        shadow_lit += sunlit(r.params, x, y, 0.0).y;
        ++shadow_n;
      }
      // Through the quad onto the plane in the sun (the sun's way from the
      // plane point misses the quad).
      if (seen == Seen::Quad) {
        bool plane_lit = true;
        for (glm::vec2 o : {glm::vec2(-0.1f), glm::vec2(1.1f), glm::vec2(-0.1f, 1.1f), glm::vec2(1.1f, -0.1f)}) {
          glm::dvec3 p = pixel_ray(r.params, glm::vec2(x, y) + o).at_z(0.0);
          plane_lit &= !in_quad(p + (QUAD_Z / double(TOWARDS_LIGHT.z)) * glm::dvec3(TOWARDS_LIGHT));
        }
        if (!plane_lit) continue;
        through_got += got.y;
        through_expected += 0.3 * sunlit(r.params, x, y, QUAD_Z).y + 0.7 * sunlit(r.params, x, y, 0.0).y;
        ++through_n;
      }
    }
  ASSERT_GT(shadow_n, 100u);
  ASSERT_GT(through_n, 50u);
  EXPECT_NEAR(shadow_got / shadow_lit, 0.7, 0.03);
  EXPECT_NEAR(through_got / through_expected, 1.0, 0.03);
}

// --- Normal maps ------------------------------------------------------------

// A corrugated surface, z = h(x) - B y, with h a triangle wave of slope -A
// on even stripes [2k w, (2k + 1) w) and +A on odd ones (h(0) = 0): facet
// normals (+-A, B, 1) / |.|. Its normal map holds exactly these normals:
// code 150 for x = 300 / 255 - 1 = A, code 105 for -A, code 128 for y =
// 1 / 255 = B, code 255 for z = 1, and the plane's tangent frame is (+x,
// +y, +z), so the decoded normal is the facet's to the float rounding.
constexpr double A = 300.0 / 255.0 - 1.0, B = 256.0 / 255.0 - 1.0, STRIPE = 0.25;
constexpr int STRIPES = 24;  // x in [-3, 3)

double wave(double x) {
  double t = (x + 3.0) / STRIPE;  // stripes counted from x = -3 (an even stripe)
  double k = std::floor(t), f = t - k;
  bool even = int(k) % 2 == 0;
  return even ? -A * STRIPE * f : -A * STRIPE * (1.0 - f);
}

const Material NORMAL_MAPPED_BASE = test::make_material(glm::vec3(0.7f, 0.6f, 0.5f), 0.0f, 0.5f);

Scene flat_normal_mapped_plane() {
  SceneBuilder b("normal-mapped plane");
  Material m = NORMAL_MAPPED_BASE;
  std::vector<uint8_t> texels = {150, 128, 255, 255, 105, 128, 255, 255};
  m.normal_texture.texture = int32_t(b.texture(test::make_texture(2, 1, texels, true)));
  uint32_t id = b.material(m);
  // u = (x + 3) / (2 w): texel 0 on even stripes, 1 on odd ones.
  double u_max = 6.0 / (2 * STRIPE);
  glm::vec3 n(0, 0, 1);
  glm::vec4 t(1, 0, 0, 1);
  b.quad({glm::vec3(-3, -3, 0), glm::vec3(3, -3, 0), glm::vec3(3, 3, 0), glm::vec3(-3, 3, 0)}, id,
         {Corner{n, glm::vec2(0, 0.5f), t}, Corner{n, glm::vec2(float(u_max), 0.5f), t},
          Corner{n, glm::vec2(float(u_max), 0.5f), t}, Corner{n, glm::vec2(0, 0.5f), t}});
  return b.finish();
}

Scene displaced_plane() {
  SceneBuilder b("displaced plane");
  uint32_t id = b.material(NORMAL_MAPPED_BASE);
  for (int k = 0; k < STRIPES; ++k) {
    float x0 = float(-3.0 + k * STRIPE), x1 = float(-3.0 + (k + 1) * STRIPE);
    float h0 = float(wave(x0)), h1 = float(k % 2 == 0 ? -A * STRIPE : 0.0);
    auto z = [&](float h, float y) { return h - float(B) * y; };
    b.quad({glm::vec3(x0, -3, z(h0, -3)), glm::vec3(x1, -3, z(h1, -3)), glm::vec3(x1, 3, z(h1, 3)),
            glm::vec3(x0, 3, z(h0, 3))},
           id);
  }
  return b.finish();
}

void add_view_and_sun(Scene& scene) {
  Camera c;
  c.position = glm::vec3(0.1f, -0.3f, 8.0f);
  c.forward = glm::normalize(glm::vec3(0.0f, 0.3f, 0.0f) - c.position);
  c.up = glm::normalize(glm::vec3(0, 1, 0) - glm::dot(glm::vec3(0, 1, 0), c.forward) * c.forward);
  c.yfov = glm::radians(30.0f);
  scene.cameras = {{c, "test"}};
  Light sun;
  sun.type = Light::Type::Directional;
  sun.intensity = 2.0f;
  sun.direction = glm::normalize(glm::vec3(0.4f, 0.2f, -1.0f));  // 66 degrees up: no facet shadows another
  scene.lights.push_back(sun);
}

// Pixels whose footprint lies inside one stripe on both surfaces (the
// displaced one is at most A w = 0.044 from z = 0, so the stripes shift by
// parallax; 0.02 of margin) agree within 0.3%. Direct light only: the path
// tracer rightly differs, light bouncing between the displaced facets of a
// groove where the flat plane has none.
TEST(NormalMap, ShadesAsTheDisplacedGeometry) {
  Scene mapped = flat_normal_mapped_plane(), displaced = displaced_plane();
  add_view_and_sun(mapped);
  add_view_and_sun(displaced);
  ASSERT_FALSE(mapped.tangents.empty());
  RenderSettings s = test::small_settings(64, 64, 4, gpu::SAMPLER_STRATIFIED, gpu::FILTER_BOX);
  test::GpuRender a = test::render_gpu(mapped, s), b = test::render_gpu(displaced, s);
  size_t checked = 0, bad = 0, tilted[2] = {};
  double stripe_mean[2] = {};
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      int stripe = -1;
      bool inside = true;
      for (glm::vec2 o : {glm::vec2(0.0f), glm::vec2(1.0f), glm::vec2(0, 1), glm::vec2(1, 0)}) {
        glm::dvec3 p = pixel_ray(a.params, glm::vec2(x, y) + o).at_z(0.0);
        double t = (p.x + 3.0) / STRIPE, f = t - std::floor(t);
        if (f * STRIPE < 0.02 || (1 - f) * STRIPE < 0.02 || std::abs(p.x) > 2.9 || std::abs(p.y) > 2.9) inside = false;
        if (stripe >= 0 && stripe != int(std::floor(t))) inside = false;
        stripe = int(std::floor(t));
      }
      if (!inside) continue;
      ++checked;
      ++tilted[stripe % 2];
      glm::dvec3 pa = dvec(a.out.image.pixels[y * s.width + x]), pb = dvec(b.out.image.pixels[y * s.width + x]);
      stripe_mean[stripe % 2] += pa.y;
      if (!near_rel(pa, pb, 3e-3) && bad++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << ": normal-mapped " << pa.x << " " << pa.y << " " << pa.z
                      << ", displaced " << pb.x << " " << pb.y << " " << pb.z;
    }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(checked, s.width * s.height / 2);
  EXPECT_GT(tilted[0], checked / 4);
  EXPECT_GT(tilted[1], checked / 4);
  // The two facet kinds differ by far more than the tolerance: the map does something.
  EXPECT_GT(std::abs(stripe_mean[0] / double(tilted[0]) - stripe_mean[1] / double(tilted[1])),
            0.05 * stripe_mean[0] / double(tilted[0]));
}

class NormalMapMirror : public testing::TestWithParam<uint32_t> {};

TEST_P(NormalMapMirror, GpuMatchesCpuMirrorPerPixel) {
  Scene mapped = flat_normal_mapped_plane();
  add_view_and_sun(mapped);
  RenderSettings s = test::small_settings(32, 32, 4, gpu::SAMPLER_R2, gpu::FILTER_GAUSSIAN);
  s.integrator = GetParam();
  test::expect_matches_cpu(mapped, s);
}

INSTANTIATE_TEST_SUITE_P(Integrators, NormalMapMirror, testing::Values(gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH),
                         integrator_label);

// --- White furnace ------------------------------------------------------------

// The directional albedo of the BRDF for view cosine mu: the integral of
// bsdf_eval (f cos) over the hemisphere, by the midpoint rule in (cos
// theta, phi) on 256 x 256 cells (the specular lobes here are wide:
// roughness >= 0.5).
double directional_albedo(const gpu::BsdfInput& m, double mu) {
  glm::vec3 wo(float(std::sqrt(1 - mu * mu)), 0.0f, float(mu));
  const int n = 256;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double c = (i + 0.5) / n, phi = 2 * M_PI * (j + 0.5) / n, sn = std::sqrt(1 - c * c);
      glm::vec3 wi(float(sn * std::cos(phi)), float(sn * std::sin(phi)), float(c));
      sum += gpu::bsdf_eval(m, wo, wi).y;  // bsdf_eval is f cos; d omega = d(cos theta) d phi
    }
  return sum * (1.0 / n) * (2 * M_PI / n);
}

struct FurnaceCase {
  const char* name;
  gpu::BsdfInput bsdf;
};
void PrintTo(const FurnaceCase& c, std::ostream* os) { *os << c.name; }

class WhiteFurnace : public testing::TestWithParam<FurnaceCase> {};

// A sphere of the material in a uniform sky of radiance 1, path traced: a
// convex surface sends each path to the sky after one bounce, so a pixel
// returns the directional albedo at its view angle. The mean of pixel /
// albedo over the sphere's pixels (view cosine >= 0.3, away from the
// silhouette, where the tessellation's shading normals part from its
// facets) is 1 within 1%, and every such pixel within 6% (256 samples per
// pixel); the sky pixels are exactly 1.
TEST_P(WhiteFurnace, SphereReturnsTheSkyTimesItsAlbedo) {
  const FurnaceCase& c = GetParam();
  SceneBuilder b(c.name);
  Material m = test::make_material(c.bsdf.base_color, c.bsdf.metallic, c.bsdf.roughness);
  b.sphere(glm::vec3(0.0f), 1.0f, 48, 96, b.material(m));
  b.look_at(glm::vec3(0, 0, 4), glm::vec3(0.0f), glm::vec3(0, 1, 0), glm::radians(36.0f));
  Scene scene = b.finish();
  RenderSettings s = test::small_settings(32, 32, 256, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.integrator = gpu::INTEGRATOR_PATH;
  s.max_bounces = 4;
  s.lighting.sky = glm::vec3(1.0f);
  s.aovs = true;
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  std::vector<double> albedo(101);
  for (int i = 0; i <= 100; ++i) albedo[i] = directional_albedo(c.bsdf, std::max(0.01 * i, 1e-3));
  double ratio_sum = 0;
  size_t sphere = 0, sky = 0, bad = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      size_t i = y * s.width + x;
      glm::dvec3 got = dvec(r.out.image.pixels[i]);
      // 3 x 3 points of the footprint: all on the sphere with mu >= 0.3, or all off it.
      int on = 0;
      double mu_lo = 1;
      for (glm::vec2 o : {glm::vec2(0.0f), glm::vec2(1.0f), glm::vec2(0, 1), glm::vec2(1, 0), glm::vec2(0.5f, 0),
                          glm::vec2(0.5f, 1), glm::vec2(0, 0.5f), glm::vec2(1, 0.5f), glm::vec2(0.5f)}) {
        DRay ray = pixel_ray(r.params, glm::vec2(x, y) + o);
        glm::dvec3 d = glm::normalize(ray.d);
        double bq = glm::dot(ray.o, d), disc = bq * bq - (glm::dot(ray.o, ray.o) - 1.0);
        if (disc < 0) continue;
        glm::dvec3 hit = ray.o + (-bq - std::sqrt(disc)) * d;
        mu_lo = std::min(mu_lo, glm::dot(hit, -d));
        ++on;
      }
      if (on == 0) {
        ++sky;
        if (got != glm::dvec3(1.0) && bad++ < 5) ADD_FAILURE() << "sky pixel " << x << "," << y << ": " << got.x;
        continue;
      }
      if (on < 9 || mu_lo < 0.3) continue;
      DRay centre = pixel_ray(r.params, glm::vec2(x + 0.5f, y + 0.5f));
      glm::dvec3 d = glm::normalize(centre.d);
      double bq = glm::dot(centre.o, d), disc = bq * bq - (glm::dot(centre.o, centre.o) - 1.0);
      double mu = glm::dot(centre.o + (-bq - std::sqrt(disc)) * d, -d);
      double k = mu * 100, f = k - std::floor(k);
      double e = albedo[size_t(k)] * (1 - f) + albedo[std::min<size_t>(size_t(k) + 1, 100)] * f;
      double ratio = got.y / e;
      ratio_sum += ratio;
      ++sphere;
      if (std::abs(ratio - 1) > 0.06 && bad++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << " (mu " << mu << "): " << got.y << " vs albedo " << e;
    }
  EXPECT_EQ(bad, 0u);
  ASSERT_GT(sphere, 200u);
  EXPECT_GT(sky, 100u);
  EXPECT_NEAR(ratio_sum / double(sphere), 1.0, 0.01) << "the mean over " << sphere << " pixels";
}

TEST_P(WhiteFurnace, GpuMatchesCpuMirrorPerPixel) {
  const FurnaceCase& c = GetParam();
  SceneBuilder b(c.name);
  b.sphere(glm::vec3(0.0f), 1.0f, 12, 24,
           b.material(test::make_material(c.bsdf.base_color, c.bsdf.metallic, c.bsdf.roughness)));
  b.look_at(glm::vec3(0, 0.5f, 4), glm::vec3(0.0f), glm::vec3(0, 1, 0), glm::radians(36.0f));
  RenderSettings s = test::small_settings(24, 24, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.integrator = gpu::INTEGRATOR_PATH;
  s.lighting.sky = glm::vec3(1.0f, 0.9f, 0.8f);
  test::expect_matches_cpu(b.finish(), s);
}

INSTANTIATE_TEST_SUITE_P(Materials, WhiteFurnace,
                         testing::Values(FurnaceCase{"WhiteDielectricRough", {glm::vec3(1.0f), 0.0f, 1.0f}},
                                         FurnaceCase{"WhiteDielectricSemiRough", {glm::vec3(1.0f), 0.0f, 0.5f}},
                                         FurnaceCase{"WhiteMetalRough", {glm::vec3(1.0f), 1.0f, 0.7f}},
                                         FurnaceCase{"WhiteMetalSemiRough", {glm::vec3(1.0f), 1.0f, 0.5f}}),
                         [](const testing::TestParamInfo<FurnaceCase>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace vkrt
