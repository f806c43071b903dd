// Lights against closed forms, pixel by pixel: a glTF plane under a
// directional, a point (with and without range) and a spot light against
// the irradiance KHR_lights_punctual defines; an emissive quad lighting a
// plane against the form factor of a rectangle. Both integrators, and the
// CPU mirror per pixel on the same scenes.
//
// The expected radiance of a plane point P seen from direction wo is
// bsdf_eval(wo, wi) x E, with E the irradiance the light brings to a surface
// facing it (bsdf_eval is f cos(theta_i), tests/test_bsdf.cpp checks it
// against Appendix B). E is written here from the extension's text, not
// from lights.h.
#include <cmath>

#include <gtest/gtest.h>

#include "bsdf.h"
#include "render_helpers.hpp"
#include "shading_scenes.hpp"

namespace vkrt {
namespace {

using test::Corner;
using test::SceneBuilder;

const Material PLANE = test::make_material(glm::vec3(0.8f, 0.7f, 0.6f), 0.0f, 0.6f);
const gpu::BsdfInput PLANE_BSDF{glm::vec3(0.8f, 0.7f, 0.6f), 0.0f, 0.6f};

// The plane z = 0, [-4, 4]^2, front +z, seen from above (it fills the image).
SceneBuilder plane_scene(const char* name) {
  SceneBuilder b(name);
  uint32_t m = b.material(PLANE);
  b.quad({glm::vec3(-4, -4, 0), glm::vec3(4, -4, 0), glm::vec3(4, 4, 0), glm::vec3(-4, 4, 0)}, m);
  b.look_at(glm::vec3(0, -0.6f, 3), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), glm::radians(60.0f));
  return b;
}

// Where the ray through image position `pos` meets z = 0 (it always does here).
glm::dvec3 plane_point(const gpu::RenderParams& params, glm::vec2 pos) {
  Ray r = camera_ray(params, pos);
  glm::dvec3 o(glm::vec3(r.origin_tmin)), d(glm::vec3(r.dir_tmax));
  return o - (o.z / d.z) * d;
}

glm::dvec3 camera_position(const gpu::RenderParams& params) { return glm::dvec3(glm::vec3(params.origin)); }

// The radiance leaving P towards the camera for light arriving from unit wi
// with irradiance E (on a surface facing wi).
glm::dvec3 reflected(const gpu::RenderParams& params, glm::dvec3 p, glm::dvec3 wi, glm::dvec3 e) {
  glm::vec3 wo = glm::vec3(glm::normalize(camera_position(params) - p));
  return glm::dvec3(gpu::bsdf_eval(PLANE_BSDF, wo, glm::vec3(wi))) * e;
}

// --- Punctual lights ------------------------------------------------------

struct PunctualCase {
  const char* name;
  Light light;
};
void PrintTo(const PunctualCase& c, std::ostream* os) { *os << c.name; }

// Irradiance at p from `l`, as KHR_lights_punctual defines it: a
// directional light's intensity in lux; a point or spot light's in candela
// over d^2, times the recommended range window clamp(1 - (d / range)^4, 0,
// 1) when a range is given, and for a spot the cone's clamp(cd * scale +
// offset, 0, 1)^2 with scale = 1 / (cos(inner) - cos(outer)), offset =
// -cos(outer) scale, cd the cosine between the spot's axis and the
// direction to p.
glm::dvec3 punctual_irradiance(const Light& l, glm::dvec3 p, glm::dvec3& wi) {
  glm::dvec3 intensity = glm::dvec3(l.colour) * double(l.intensity);
  if (l.type == Light::Type::Directional) {
    wi = -glm::normalize(glm::dvec3(l.direction));
    return intensity;
  }
  glm::dvec3 to = glm::dvec3(l.position) - p;
  double d = glm::length(to);
  wi = to / d;
  double a = 1.0 / (d * d);
  if (l.range > 0) a *= std::clamp(1.0 - std::pow(d / l.range, 4.0), 0.0, 1.0);
  if (l.type == Light::Type::Spot) {
    double cd = glm::dot(glm::normalize(glm::dvec3(l.direction)), -wi);
    double scale = 1.0 / (std::cos(double(l.inner_cone)) - std::cos(double(l.outer_cone)));
    double s = std::clamp(cd * scale - std::cos(double(l.outer_cone)) * scale, 0.0, 1.0);
    a *= s * s;
  }
  return intensity * a;
}

Light punctual(Light::Type type, glm::vec3 position, glm::vec3 direction, float intensity, float range = 0.0f) {
  Light l;
  l.type = type;
  l.colour = glm::vec3(1.0f, 0.8f, 0.5f);
  l.intensity = intensity;
  l.position = position;
  l.direction = glm::normalize(direction);
  l.range = range;
  l.inner_cone = 0.4f;
  l.outer_cone = 0.6f;
  return l;
}

class PunctualLight : public testing::TestWithParam<std::tuple<PunctualCase, uint32_t>> {};

// Every pixel whose footprint the light's irradiance crosses smoothly is
// within 0.2% of the closed form, plus what the samples' jitter allows
// (the expected value averages 4 x 4 points of the footprint, one per
// stratum of the 16 stratified samples); pixels on the edge of the lit
// region (the spot's cone, the range) are left out, and stay few. Where the closed
// form is 0 over the footprint (outside the cone or the range) the pixel is
// exactly 0: nothing else lights the plane.
TEST_P(PunctualLight, PlaneMatchesTheExtensionsIrradiance) {
  const auto& [c, integrator] = GetParam();
  SceneBuilder b = plane_scene(c.name);
  b.light(c.light);
  Scene scene = b.finish();
  RenderSettings s = test::small_settings(48, 48, 16, gpu::SAMPLER_STRATIFIED, gpu::FILTER_BOX);
  s.integrator = integrator;
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  size_t checked = 0, dark = 0, rough = 0, bad = 0;
  double worst = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      auto value = [&](glm::vec2 pos) {
        glm::dvec3 p = plane_point(r.params, glm::vec2(x, y) + pos), wi;
        glm::dvec3 e = punctual_irradiance(c.light, p, wi);
        return wi.z > 0 ? reflected(r.params, p, wi, e) : glm::dvec3(0.0);
      };
      // Where the light is off (or on) over the whole footprint, widened by
      // a tenth of a pixel: a 9 x 9 grid.
      bool any_lit = false, any_dark = false;
      for (int j = 0; j <= 8; ++j)
        for (int i = 0; i <= 8; ++i) {
          bool lit = value(glm::vec2(-0.1f + 1.2f * i / 8.0f, -0.1f + 1.2f * j / 8.0f)).x > 0.0;
          any_lit |= lit;
          any_dark |= !lit;
        }
      glm::dvec3 got(glm::vec3(r.out.image.pixels[y * s.width + x]));
      if (!any_lit) {
        ++dark;
        if (got != glm::dvec3(0.0) && bad++ < 5) ADD_FAILURE() << "pixel " << x << "," << y << " should be unlit, is " << got.x;
        continue;
      }
      glm::dvec3 expected(0.0);
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) expected += value(glm::vec2((i + 0.5f) / 4.0f, (j + 0.5f) / 4.0f)) / 16.0;
      // Left out: the footprint crosses the edge of the lit region.
      if (any_dark) {
        ++rough;
        continue;
      }
      // The 16 jittered samples' mean position is off the footprint's
      // centre by 0.018 pixels (standard deviation, per axis): a tolerance
      // of 0.2% plus 0.06 pixels' worth of the gradient.
      glm::dvec3 gx = value(glm::vec2(1.0f, 0.5f)) - value(glm::vec2(0.0f, 0.5f));
      glm::dvec3 gy = value(glm::vec2(0.5f, 1.0f)) - value(glm::vec2(0.5f, 0.0f));
      ++checked;
      for (int k = 0; k < 3; ++k) {
        double rel = std::abs(got[k] - expected[k]) / expected[k];
        double tolerance = 2e-3 + 0.06 * (std::abs(gx[k]) + std::abs(gy[k])) / expected[k];
        worst = std::max(worst, rel / tolerance);
        if (rel > tolerance && bad++ < 5)
          ADD_FAILURE() << "pixel " << x << "," << y << " channel " << k << ": " << got[k] << " vs " << expected[k];
      }
    }
  EXPECT_EQ(bad, 0u) << "largest error relative to the tolerance " << worst;
  EXPECT_GT(checked, s.width * s.height / 5) << checked << " pixels checked, " << rough << " left out";
  EXPECT_LT(rough, s.width * s.height / 8);
  if (c.light.type == Light::Type::Spot || c.light.range > 0) EXPECT_GT(dark, s.width * s.height / 10);
}

// The same scenes on the CPU mirror, per pixel (both integrators).
TEST_P(PunctualLight, GpuMatchesCpuMirrorPerPixel) {
  const auto& [c, integrator] = GetParam();
  SceneBuilder b = plane_scene(c.name);
  b.light(c.light);
  RenderSettings s = test::small_settings(24, 24, 4, gpu::SAMPLER_SOBOL, gpu::FILTER_GAUSSIAN);
  s.integrator = integrator;
  test::expect_matches_cpu(b.finish(), s);
}

INSTANTIATE_TEST_SUITE_P(
    Lights, PunctualLight,
    testing::Combine(
        testing::Values(
            PunctualCase{"Directional", punctual(Light::Type::Directional, {}, glm::vec3(-0.3f, -0.2f, -1.0f), 2.0f)},
            PunctualCase{"Point", punctual(Light::Type::Point, glm::vec3(0.3f, -0.2f, 1.0f), {}, 3.0f)},
            PunctualCase{"PointWithRange", punctual(Light::Type::Point, glm::vec3(0.3f, -0.2f, 1.0f), {}, 3.0f, 1.5f)},
            PunctualCase{"Spot", punctual(Light::Type::Spot, glm::vec3(0.2f, 0.1f, 1.5f), glm::vec3(0.2f, 0.0f, -1.0f),
                                          4.0f)}),
        testing::Values(gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH)),
    [](const testing::TestParamInfo<std::tuple<PunctualCase, uint32_t>>& info) {
      return std::string(std::get<0>(info.param).name) +
             (std::get<1>(info.param) == gpu::INTEGRATOR_PATH ? "Path" : "Direct");
    });

// --- An emissive quad -----------------------------------------------------

// The form factor from a point to a rectangle in a parallel plane at height
// h, the rectangle [x0, x1] x [y0, y1] relative to the point's foot: the
// corner formula F(a, b) = (a / sqrt(a^2 + h^2) atan(b / sqrt(a^2 + h^2)) +
// b / sqrt(b^2 + h^2) atan(a / sqrt(b^2 + h^2))) / (2 pi) for the rectangle
// [0, a] x [0, b], added and subtracted over the four corners.
double corner_form_factor(double a, double b, double h) {
  double sa = std::sqrt(a * a + h * h), sb = std::sqrt(b * b + h * h);
  return (a / sa * std::atan(b / sa) + b / sb * std::atan(a / sb)) / (2.0 * M_PI);
}

double rectangle_form_factor(double x0, double x1, double y0, double y1, double h) {
  auto s = [&](double x, double y) {
    double sign = (x < 0 ? -1.0 : 1.0) * (y < 0 ? -1.0 : 1.0);
    return sign * corner_form_factor(std::abs(x), std::abs(y), h);
  };
  return s(x1, y1) - s(x0, y1) - s(x1, y0) + s(x0, y0);
}

constexpr double EMITTER_HALF = 0.3, EMITTER_HEIGHT = 0.5;
const glm::dvec3 EMISSION(3.0, 2.5, 2.0);

// The radiance a plane point reflects towards the camera from the emitter:
// the emitter's radiance times bsdf_eval times cos(theta_light) / d^2,
// integrated over its area by the midpoint rule on n x n cells. With
// `lambert` the integrand is cos(theta_p) cos(theta_light) / d^2 instead,
// whose integral is pi times the form factor.
glm::dvec3 emitter_integral(const gpu::RenderParams& params, glm::dvec3 p, int n, bool lambert) {
  glm::dvec3 sum(0.0);
  double cell = 2.0 * EMITTER_HALF / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      glm::dvec3 q(-EMITTER_HALF + (i + 0.5) * cell, -EMITTER_HALF + (j + 0.5) * cell, EMITTER_HEIGHT);
      glm::dvec3 to = q - p;
      double d2 = glm::dot(to, to);
      glm::dvec3 wi = to / std::sqrt(d2);
      double cos_light = wi.z;  // the emitter faces -z
      glm::dvec3 e = EMISSION * (cos_light / d2 * cell * cell);
      sum += lambert ? e * wi.z : reflected(params, p, wi, e);
    }
  return sum;
}

Scene emitter_scene() {
  SceneBuilder b = plane_scene("emissive quad");
  Material light = test::make_material(glm::vec3(0.0f), 0.0f, 1.0f);
  light.emissive = glm::vec3(EMISSION);
  uint32_t m = b.material(light);
  float h = float(EMITTER_HALF), z = float(EMITTER_HEIGHT);
  // Counter-clockwise seen from below: the front faces the plane.
  b.quad({glm::vec3(-h, -h, z), glm::vec3(-h, h, z), glm::vec3(h, h, z), glm::vec3(h, -h, z)}, m);
  b.look_at(glm::vec3(0, -2.6f, 1.6f), glm::vec3(0, 0.2f, 0), glm::vec3(0, 0, 1), glm::radians(55.0f));
  return b.finish();
}

// The test's own integral first: for a Lambertian integrand it is pi times
// the closed-form form factor, to 1e-4, below, beside and far from the
// emitter.
TEST(EmissiveQuad, QuadratureReproducesTheFormFactor) {
  gpu::RenderParams params{};
  for (glm::dvec3 p : {glm::dvec3(0, 0, 0), glm::dvec3(0.1, -0.2, 0), glm::dvec3(0.9, 0.4, 0), glm::dvec3(-1.5, 1.2, 0)}) {
    double f = rectangle_form_factor(-EMITTER_HALF - p.x, EMITTER_HALF - p.x, -EMITTER_HALF - p.y, EMITTER_HALF - p.y,
                                     EMITTER_HEIGHT);
    glm::dvec3 e = emitter_integral(params, p, 64, true);
    EXPECT_NEAR(e.x / (M_PI * EMISSION.x), f, 1e-4 * f) << p.x << "," << p.y;
  }
}

// The plane lit by the quad: every pixel within 4% of the integral (noise:
// 1024 samples per pixel of one light sample and one BSDF sample each,
// combined by MIS), the image mean within 0.5%. Pixels that see the
// emitter itself or its edge are left out.
class EmissiveQuadLighting : public testing::TestWithParam<uint32_t> {};

TEST_P(EmissiveQuadLighting, PlaneMatchesTheIntegral) {
  Scene scene = emitter_scene();
  RenderSettings s = test::small_settings(20, 20, 1024, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
  s.integrator = GetParam();
  s.aovs = true;
  test::GpuRender r = test::render_gpu(scene, s);
  ASSERT_TRUE(test::all_finite(r.out.image));
  double got_sum = 0, expected_sum = 0, worst = 0;
  size_t checked = 0, bad = 0;
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      // The footprint's corners and centre must all see the plane.
      bool plane_only = true;
      for (glm::vec2 o : {glm::vec2(0.5f), glm::vec2(0.0f), glm::vec2(1.0f), glm::vec2(0, 1), glm::vec2(1, 0)}) {
        Ray ray = camera_ray(r.params, glm::vec2(x, y) + o);
        glm::dvec3 org(glm::vec3(ray.origin_tmin)), d(glm::vec3(ray.dir_tmax));
        glm::dvec3 q = org + ((EMITTER_HEIGHT - org.z) / d.z) * d;
        if (std::abs(q.x) < EMITTER_HALF + 0.02 && std::abs(q.y) < EMITTER_HALF + 0.02 && d.z < 0) plane_only = false;
        glm::dvec3 p = org - (org.z / d.z) * d;
        if (!(d.z < 0) || std::abs(p.x) > 3.9 || std::abs(p.y) > 3.9) plane_only = false;
      }
      if (!plane_only) continue;
      glm::dvec3 expected(0.0);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
          expected += emitter_integral(r.params, plane_point(r.params, glm::vec2(x + 0.25f + 0.5f * i, y + 0.25f + 0.5f * j)),
                                       24, false) / 4.0;
      glm::dvec3 got(glm::vec3(r.out.image.pixels[y * s.width + x]));
      ++checked;
      got_sum += got.x + got.y + got.z;
      expected_sum += expected.x + expected.y + expected.z;
      for (int k = 0; k < 3; ++k) {
        double rel = std::abs(got[k] - expected[k]) / expected[k];
        worst = std::max(worst, rel);
        if (rel > 0.04 && bad++ < 5)
          ADD_FAILURE() << "pixel " << x << "," << y << " channel " << k << ": " << got[k] << " vs " << expected[k];
      }
    }
  EXPECT_EQ(bad, 0u) << "largest relative error " << worst;
  EXPECT_GT(checked, s.width * s.height / 2);
  EXPECT_NEAR(got_sum / expected_sum, 1.0, 5e-3);
}

TEST_P(EmissiveQuadLighting, GpuMatchesCpuMirrorPerPixel) {
  RenderSettings s = test::small_settings(24, 24, 4, gpu::SAMPLER_R2, gpu::FILTER_TENT);
  s.integrator = GetParam();
  test::expect_matches_cpu(emitter_scene(), s);
}

INSTANTIATE_TEST_SUITE_P(Integrators, EmissiveQuadLighting,
                         testing::Values(gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH),
                         [](const testing::TestParamInfo<uint32_t>& info) {
                           return std::string(info.param == gpu::INTEGRATOR_PATH ? "Path" : "Direct");
                         });

}  // namespace
}  // namespace vkrt

namespace vkrt {
namespace {

// Which files keep the default light: none with a punctual light or a
// uniformly emissive surface (a light panel); a file whose only emission
// is textured (a glowing visor) keeps it, and its emitters are still
// sampled.
TEST(DefaultLight, StaysUnlessTheFileBringsItsOwnLight) {
  auto lighting = [](bool emissive, bool textured, bool punctual) {
    test::SceneBuilder b("default light");
    Material plain = test::make_material(glm::vec3(0.5f), 0.0f, 1.0f);
    Material glow = plain;
    glow.emissive = emissive ? glm::vec3(1.0f) : glm::vec3(0.0f);
    if (textured) glow.emissive_texture.texture = int32_t(b.texture(test::make_texture(1, 1, {255, 255, 255, 255}, true)));
    b.quad({glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)}, b.material(plain));
    b.quad({glm::vec3(-1, -1, 1), glm::vec3(-1, 1, 1), glm::vec3(1, 1, 1), glm::vec3(1, -1, 1)}, b.material(glow));
    if (punctual) {
      Light l;
      l.type = Light::Type::Point;
      l.position = glm::vec3(0, 0, 0.5f);
      b.light(l);
    }
    b.look_at(glm::vec3(0, -3, 0.5f), glm::vec3(0, 0, 0.5f), glm::vec3(0, 0, 1), 0.8f);
    return make_lighting_data(b.finish(), RenderSettings{});
  };
  LightingData none = lighting(false, false, false);
  EXPECT_TRUE(none.info.default_light);
  EXPECT_EQ(none.info.summary, "no light in the file: lit by the default light (a directional light and a constant sky)");
  LightingData panel = lighting(true, false, false);
  EXPECT_FALSE(panel.info.default_light);
  EXPECT_EQ(panel.emitters.size(), 2u);
  EXPECT_EQ(panel.info.summary, "lit by 2 emissive triangles");
  LightingData decal = lighting(true, true, false);
  EXPECT_TRUE(decal.info.default_light);
  EXPECT_EQ(decal.emitters.size(), 2u) << "textured emitters are still sampled";
  EXPECT_NE(decal.info.features & gpu::RENDER_FEATURE_AREA_LIGHTS, 0u);
  EXPECT_EQ(decal.info.summary, "no light in the file but textured emission (2 emissive triangles, glowing and sampled): "
                                "lit by the default light (a directional light and a constant sky)");
  // A zero-area emitter lights nothing and is no light panel.
  {
    test::SceneBuilder b("degenerate emitter");
    Material glow = test::make_material(glm::vec3(0.5f), 0.0f, 1.0f);
    glow.emissive = glm::vec3(1.0f);
    b.quad({glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)},
           b.material(test::make_material(glm::vec3(0.5f), 0.0f, 1.0f)));
    b.triangle({glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)}, b.material(glow));
    b.look_at(glm::vec3(0, -3, 0.5f), glm::vec3(0, 0, 0.5f), glm::vec3(0, 0, 1), 0.8f);
    LightingData degenerate = make_lighting_data(b.finish(), RenderSettings{});
    EXPECT_TRUE(degenerate.info.default_light);
    EXPECT_TRUE(degenerate.emitters.empty());
  }
  LightingData lamp = lighting(true, true, true);
  EXPECT_FALSE(lamp.info.default_light);
  EXPECT_EQ(lamp.info.summary, "lit by 1 punctual light and 2 emissive triangles");
}

// The default light and textured emitters together: the GPU matches the
// CPU mirror per pixel, both integrators.
TEST(DefaultLight, WithTexturedEmissionMatchesCpuMirror) {
  test::SceneBuilder b("default light and a glowing quad");
  Material plain = test::make_material(glm::vec3(0.6f), 0.0f, 0.8f);
  Material glow = plain;
  glow.emissive = glm::vec3(2.0f);
  glow.emissive_texture.texture =
      int32_t(b.texture(test::make_texture(2, 2, {255, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 255, 0, 255}, true)));
  b.quad({glm::vec3(-2, -2, 0), glm::vec3(2, -2, 0), glm::vec3(2, 2, 0), glm::vec3(-2, 2, 0)}, b.material(plain));
  b.quad({glm::vec3(-0.5f, 0, 0.2f), glm::vec3(0.5f, 0, 0.2f), glm::vec3(0.5f, 0, 1.2f), glm::vec3(-0.5f, 0, 1.2f)},
         b.material(glow));
  b.look_at(glm::vec3(0, -3, 2), glm::vec3(0, 0, 0.4f), glm::vec3(0, 0, 1), 0.9f);
  Scene scene = b.finish();
  for (uint32_t integrator : {gpu::INTEGRATOR_DIRECT, gpu::INTEGRATOR_PATH}) {
    RenderSettings s = test::small_settings(24, 18, 2, gpu::SAMPLER_SOBOL, gpu::FILTER_BOX);
    s.integrator = integrator;
    s.max_bounces = 3;
    SCOPED_TRACE(integrator_name(integrator));
    test::expect_matches_cpu(scene, s);
  }
}

}  // namespace
}  // namespace vkrt
