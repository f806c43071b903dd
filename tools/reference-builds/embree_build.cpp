#include "embree_build.hpp"
#include "util/summary.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>

#include "check.hpp"

namespace vkrt::reference {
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

// Owners of an Embree device and scene (released on every path).
struct Device {
  RTCDevice handle = nullptr;
  explicit Device(const std::string& config) {
    handle = rtcNewDevice(config.c_str());
    if (!handle) throw Error("rtcNewDevice(\"" + config + "\") failed: " + error_name(rtcGetDeviceError(nullptr)));
  }
  ~Device() { rtcReleaseDevice(handle); }
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;
  void check(const char* what) const {
    RTCError error = rtcGetDeviceError(handle);
    if (error != RTC_ERROR_NONE) throw Error(std::string("Embree ") + what + ": " + error_name(error));
  }
};

struct Scene {
  RTCScene handle = nullptr;
  explicit Scene(RTCDevice device) : handle(rtcNewScene(device)) {}
  ~Scene() {
    if (handle) rtcReleaseScene(handle);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
};

RTCBuildQuality rtc_quality(EmbreeQuality quality) {
  switch (quality) {
    case EmbreeQuality::Low: return RTC_BUILD_QUALITY_LOW;
    case EmbreeQuality::Medium: return RTC_BUILD_QUALITY_MEDIUM;
    case EmbreeQuality::High: return RTC_BUILD_QUALITY_HIGH;
  }
  return RTC_BUILD_QUALITY_MEDIUM;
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

EmbreeTiming time_embree_build(std::span<const glm::vec3> positions, EmbreeQuality quality, int threads,
                               int reps) {
  CHECK_MSG(positions.size() % 3 == 0, "time_embree_build: positions must hold 3 per triangle");
  CHECK_MSG(threads >= 1, "time_embree_build: threads must be at least 1");
  reps = std::max(reps, 1);
  const size_t vertex_count = positions.size();
  const size_t triangle_count = vertex_count / 3;

  // Shared buffers, made once: Embree reads the last vertex with a 16-byte
  // load, so the vertex array has one float of padding.
  std::vector<float> vertices(3 * vertex_count + 1, 0.0f);
  for (size_t i = 0; i < vertex_count; ++i) {
    vertices[3 * i + 0] = positions[i].x;
    vertices[3 * i + 1] = positions[i].y;
    vertices[3 * i + 2] = positions[i].z;
  }
  std::vector<uint32_t> indices(3 * triangle_count);
  for (size_t i = 0; i < indices.size(); ++i) indices[i] = uint32_t(i);

  Device device("threads=" + std::to_string(threads));
  device.check("rtcNewDevice");
  const RTCBuildQuality q = rtc_quality(quality);
  std::vector<double> times;
  for (int rep = 0; rep <= reps; ++rep) {  // rep 0 is the warm-up
    Scene scene(device.handle);
    device.check("rtcNewScene");
    rtcSetSceneBuildQuality(scene.handle, q);
    rtcSetSceneFlags(scene.handle, RTC_SCENE_FLAG_NONE);
    RTCGeometry geometry = rtcNewGeometry(device.handle, RTC_GEOMETRY_TYPE_TRIANGLE);
    device.check("rtcNewGeometry");
    rtcSetGeometryBuildQuality(geometry, q);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices.data(), 0,
                               3 * sizeof(float), vertex_count);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices.data(), 0,
                               3 * sizeof(uint32_t), triangle_count);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene.handle, geometry);
    rtcReleaseGeometry(geometry);
    device.check("geometry set-up");

    auto start = std::chrono::steady_clock::now();
    rtcCommitScene(scene.handle);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    device.check("rtcCommitScene");
    if (rep > 0) times.push_back(ms);
  }

  Summary t = summarize(times);
  EmbreeTiming out;
  out.ms = t.median;
  out.ms_min = t.min;
  out.ms_max = t.max;
  return out;
}

std::string embree_version() {
  Device device("threads=1");
  ssize_t v = rtcGetDeviceProperty(device.handle, RTC_DEVICE_PROPERTY_VERSION);  // e.g. 31305
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

}  // namespace vkrt::reference
