#include "ref/embree_reference.hpp"

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <unordered_map>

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

const char* embree_api_name(EmbreeApi api) { return api == EmbreeApi::Packet8 ? "packet8" : "single"; }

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
  std::vector<float> vertices;   // welded, 3 floats each, and one of padding
  std::vector<uint32_t> indices;  // 3 per triangle
  uint32_t vertex_count = 0;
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
  // Weld: equal positions (bit for bit) become one vertex, as an indexed
  // mesh from a file shares them.
  struct KeyHash {
    size_t operator()(const glm::uvec3& k) const { return (size_t(k.x) * 73856093u) ^ (size_t(k.y) * 19349663u) ^ (size_t(k.z) * 83492791u); }
  };
  std::unordered_map<glm::uvec3, uint32_t, KeyHash> index_of;
  index_of.reserve(positions.size());
  state_->indices.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::uvec3 key(std::bit_cast<uint32_t>(positions[i].x), std::bit_cast<uint32_t>(positions[i].y),
                         std::bit_cast<uint32_t>(positions[i].z));
    auto [it, added] = index_of.try_emplace(key, uint32_t(state_->vertices.size() / 3));
    if (added)
      for (int k = 0; k < 3; ++k) state_->vertices.push_back(positions[i][k]);
    state_->indices[i] = it->second;
  }
  state_->vertex_count = uint32_t(state_->vertices.size() / 3);
  state_->vertices.push_back(0.0f);  // Embree reads the last vertex with a 16-byte load
}

uint32_t EmbreeReference::vertex_count() const { return state_->vertex_count; }

bool EmbreeReference::native_packets() const {
  return rtcGetDeviceProperty(state_->device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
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
  const size_t vertex_count = s.vertex_count, triangle_count = s.indices.size() / 3;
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

namespace {

void fill_ray(RTCRay& ray, const gpu::Ray& r) {
  ray.org_x = r.origin_tmin.x;
  ray.org_y = r.origin_tmin.y;
  ray.org_z = r.origin_tmin.z;
  ray.tnear = r.origin_tmin.w;
  ray.dir_x = r.dir_tmax.x;
  ray.dir_y = r.dir_tmax.y;
  ray.dir_z = r.dir_tmax.z;
  ray.tfar = r.dir_tmax.w;
  ray.time = 0;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
}

void trace_single(RTCScene scene, std::span<const gpu::Ray> rays, bool any_hit, gpu::Hit* hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  for (size_t i = 0; i < rays.size(); ++i) {
    const gpu::Ray& r = rays[i];
    RTCRayHit rh;
    fill_ray(rh.ray, r);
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
}

// Packets of 8 consecutive rays (the last one partial, with lanes off).
void trace_packets(RTCScene scene, std::span<const gpu::Ray> rays, bool any_hit, gpu::Hit* hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (size_t first = 0; first < rays.size(); first += 8) {
    alignas(32) int valid[8];
    alignas(32) RTCRayHit8 rh;
    const size_t n = std::min<size_t>(8, rays.size() - first);
    for (size_t k = 0; k < 8; ++k) {
      valid[k] = k < n ? -1 : 0;
      const gpu::Ray& r = rays[first + std::min(k, n - 1)];
      rh.ray.org_x[k] = r.origin_tmin.x;
      rh.ray.org_y[k] = r.origin_tmin.y;
      rh.ray.org_z[k] = r.origin_tmin.z;
      rh.ray.tnear[k] = r.origin_tmin.w;
      rh.ray.dir_x[k] = r.dir_tmax.x;
      rh.ray.dir_y[k] = r.dir_tmax.y;
      rh.ray.dir_z[k] = r.dir_tmax.z;
      rh.ray.tfar[k] = r.dir_tmax.w;
      rh.ray.time[k] = 0;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = uint32_t(k);
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    if (any_hit) rtcOccluded8(valid, scene, &context, &rh.ray);
    else rtcIntersect8(valid, scene, &context, &rh);
    for (size_t k = 0; k < n; ++k) {
      gpu::Hit& h = hits[first + k];
      h = {INFINITY, gpu::HIT_NONE, 0, 0};
      if (any_hit) {
        if (rh.ray.tfar[k] == -INFINITY) h = {rays[first + k].origin_tmin.w, HIT_UNKNOWN_PRIM, 0, 0};
      } else if (rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID) {
        h = {rh.ray.tfar[k], rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k]};
      }
    }
  }
}

}  // namespace

std::vector<gpu::Hit> EmbreeReference::trace(std::span<const gpu::Ray> rays, bool any_hit, int threads, double* ms,
                                             EmbreeApi api) const {
  CHECK_MSG(state_->scene != nullptr, "EmbreeReference::trace before build");
  CHECK_MSG(threads >= 1, "EmbreeReference::trace: threads must be at least 1");
  RTCScene scene = state_->scene;
  std::vector<gpu::Hit> hits(rays.size());
  // Each thread takes the next chunk until none is left: rays that cost
  // more (a part of the image with more geometry) do not leave a thread idle.
  std::atomic<size_t> next{0};
  auto work = [&] {
    while (true) {
      const size_t first = next.fetch_add(EMBREE_CHUNK_RAYS, std::memory_order_relaxed);
      if (first >= rays.size()) return;
      const std::span<const gpu::Ray> chunk = rays.subspan(first, std::min(EMBREE_CHUNK_RAYS, rays.size() - first));
      if (api == EmbreeApi::Packet8) trace_packets(scene, chunk, any_hit, hits.data() + first);
      else trace_single(scene, chunk, any_hit, hits.data() + first);
    }
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (ms) *ms = ms_since(start);
  return hits;
}

}  // namespace vkrt
