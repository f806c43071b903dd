#include "ref/embree_reference.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>

#include <embree3/rtcore.h>

#include "check.hpp"
#include "ref/brute_force.hpp"

namespace vkrt {
namespace {

const char* error_name(RTCError error) {
  switch (error) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "RTC_ERROR_?";
}

void check(RTCDevice device, const char* what) {
  RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) throw Error(std::string("Embree ") + what + ": " + error_name(error));
}

RTCBuildQuality rtc_quality(EmbreeQuality quality) {
  switch (quality) {
    case EmbreeQuality::Low: return RTC_BUILD_QUALITY_LOW;
    case EmbreeQuality::Medium: return RTC_BUILD_QUALITY_MEDIUM;
    case EmbreeQuality::High: return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

const char* embree_quality_name(EmbreeQuality quality) {
  switch (quality) {
    case EmbreeQuality::Low: return "low";
    case EmbreeQuality::Medium: return "medium";
    case EmbreeQuality::High: return "high";
  }
  return "?";
}

std::string embree_version() {
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw Error("rtcNewDevice failed");
  ssize_t v = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION);  // e.g. 31305
  rtcReleaseDevice(device);
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

struct EmbreeReference::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // Shared with Embree: it reads the last vertex with a 16-byte load, so the
  // vertex array has one float of padding.
  std::vector<float> vertices;
  std::vector<uint32_t> indices;
  ~State() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

EmbreeReference::EmbreeReference(std::span<const glm::vec3> positions, int threads) : state_(new State) {
  CHECK_MSG(positions.size() % 3 == 0, "EmbreeReference: positions must hold 3 per triangle");
  CHECK_MSG(threads >= 1, "EmbreeReference: threads must be at least 1");
  const std::string config = "threads=" + std::to_string(threads);
  state_->device = rtcNewDevice(config.c_str());
  if (!state_->device)
    throw Error("rtcNewDevice(\"" + config + "\") failed: " + error_name(rtcGetDeviceError(nullptr)));
  state_->vertices.assign(3 * positions.size() + 1, 0.0f);
  for (size_t i = 0; i < positions.size(); ++i)
    for (int k = 0; k < 3; ++k) state_->vertices[3 * i + k] = positions[i][k];
  state_->indices.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) state_->indices[i] = uint32_t(i);
}

EmbreeReference::~EmbreeReference() = default;

double EmbreeReference::build(EmbreeQuality quality) {
  State& s = *state_;
  if (s.scene) rtcReleaseScene(s.scene);
  s.scene = rtcNewScene(s.device);
  check(s.device, "rtcNewScene");
  const RTCBuildQuality q = rtc_quality(quality);
  rtcSetSceneBuildQuality(s.scene, q);
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_NONE);
  const size_t vertex_count = s.indices.size(), triangle_count = vertex_count / 3;
  RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  check(s.device, "rtcNewGeometry");
  rtcSetGeometryBuildQuality(geometry, q);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, s.vertices.data(), 0,
                             3 * sizeof(float), vertex_count);
  rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, s.indices.data(), 0,
                             3 * sizeof(uint32_t), triangle_count);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(s.scene, geometry);
  rtcReleaseGeometry(geometry);
  check(s.device, "geometry set-up");
  const auto start = std::chrono::steady_clock::now();
  rtcCommitScene(s.scene);
  const double ms = ms_since(start);
  check(s.device, "rtcCommitScene");
  return ms;
}

std::vector<gpu::Hit> EmbreeReference::trace(std::span<const gpu::Ray> rays, bool any_hit, int threads,
                                             double* ms) const {
  CHECK_MSG(state_->scene != nullptr, "EmbreeReference::trace before build");
  CHECK_MSG(threads >= 1, "EmbreeReference::trace: threads must be at least 1");
  RTCScene scene = state_->scene;
  std::vector<gpu::Hit> hits(rays.size());
  auto work = [&](size_t begin, size_t end) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = begin; i < end; ++i) {
      const gpu::Ray& r = rays[i];
      RTCRayHit rh;
      rh.ray.org_x = r.origin_tmin.x;
      rh.ray.org_y = r.origin_tmin.y;
      rh.ray.org_z = r.origin_tmin.z;
      rh.ray.tnear = r.origin_tmin.w;
      rh.ray.dir_x = r.dir_tmax.x;
      rh.ray.dir_y = r.dir_tmax.y;
      rh.ray.dir_z = r.dir_tmax.z;
      rh.ray.tfar = r.dir_tmax.w;
      rh.ray.time = 0;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      gpu::Hit& h = hits[i];
      h = {INFINITY, gpu::HIT_NONE, 0, 0};
      if (any_hit) {
        rtcOccluded1(scene, &context, &rh.ray);
        if (rh.ray.tfar == -INFINITY) h = {r.origin_tmin.w, HIT_UNKNOWN_PRIM, 0, 0};
        continue;
      }
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rh);
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) h = {rh.ray.tfar, rh.hit.primID, rh.hit.u, rh.hit.v};
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back(work, rays.size() * t / threads, rays.size() * (t + 1) / threads);
  work(0, rays.size() / threads);
  for (auto& t : pool) t.join();
  if (ms) *ms = ms_since(start);
  return hits;
}

}  // namespace vkrt
