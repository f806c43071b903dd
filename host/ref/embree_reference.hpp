// Embree 3 as a reference a user would pick instead of vkrt, used as its
// users use it: an indexed triangle mesh (vertices shared where the scene's
// positions are equal), build times at RTC_BUILD_QUALITY_LOW/MEDIUM/HIGH on
// a device of N threads (timed builds follow a warm-up build, so its thread
// pool is running), and its trace on N std::threads that take rays in
// dynamic chunks of EMBREE_CHUNK_RAYS: single rays (rtcIntersect1 /
// rtcOccluded1) or packets of 8 consecutive rays (rtcIntersect8 /
// rtcOccluded8, with the coherent-rays context flag), the API Embree's
// users pick for coherent rays. Calibrated against Embree's own
// `buildbench` in docs/benchmarks.md. Compiled only when CMake finds
// Embree 3 (VKRT_HAVE_EMBREE).
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ray.h"

namespace vkrt {

enum class EmbreeQuality { Low, Medium, High };  // RTC_BUILD_QUALITY_*
enum class EmbreeApi { Single, Packet8 };         // rtcIntersect1 / rtcIntersect8

inline constexpr size_t EMBREE_CHUNK_RAYS = 4096;

const char* embree_quality_name(EmbreeQuality quality);  // "low", "medium", "high"
const char* embree_api_name(EmbreeApi api);              // "single", "packet8"

// "3.13.5" (the library's, not the header's).
std::string embree_version();

// One static triangle geometry over `positions` (3 per triangle; primitive
// id = triangle index), welded into shared vertices and indices; default
// scene flags (not RTC_SCENE_FLAG_ROBUST), on a device made with
// "threads=N". Throws vkrt::Error naming the Embree error.
class EmbreeReference {
 public:
  EmbreeReference(std::span<const glm::vec3> positions, int threads);
  ~EmbreeReference();
  EmbreeReference(const EmbreeReference&) = delete;
  EmbreeReference& operator=(const EmbreeReference&) = delete;

  // Builds a fresh scene at `quality` (scene and geometry) and keeps it for
  // trace(); returns the wall time of rtcCommitScene only, in ms.
  double build(EmbreeQuality quality);

  // Traces the rays through the last built scene on `threads` std::threads
  // (dynamic chunks): closest hit (t, prim, u, v), or with any_hit
  // rtcOccluded (t = tmin and prim HIT_UNKNOWN_PRIM for an occluded ray, a
  // miss otherwise). *ms: wall time of the trace.
  std::vector<gpu::Hit> trace(std::span<const gpu::Ray> rays, bool any_hit, int threads, double* ms,
                              EmbreeApi api = EmbreeApi::Single) const;

  uint32_t vertex_count() const;  // after welding
  bool native_packets() const;    // RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vkrt
