// Embree 3 as a reference a user would pick instead of vkrt: build times at
// RTC_BUILD_QUALITY_LOW/MEDIUM/HIGH on a device of N threads, and its own
// single-ray trace (rtcIntersect1 / rtcOccluded1) on N std::threads.
// Compiled only when CMake finds Embree 3 (VKRT_HAVE_EMBREE).
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ray.h"

namespace vkrt {

enum class EmbreeQuality { Low, Medium, High };  // RTC_BUILD_QUALITY_*

const char* embree_quality_name(EmbreeQuality quality);  // "low", "medium", "high"

// "3.13.5" (the library's, not the header's).
std::string embree_version();

// One static triangle geometry over `positions` (3 per triangle; primitive
// id = triangle index), default scene flags (not RTC_SCENE_FLAG_ROBUST), on
// a device made with "threads=N". Throws vkrt::Error naming the Embree error.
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
  // (contiguous slices): closest hit (t, prim, u, v), or with any_hit
  // rtcOccluded1 (t = tmin and prim HIT_UNKNOWN_PRIM for an occluded ray, a miss otherwise).
  // *ms: wall time of the trace.
  std::vector<gpu::Hit> trace(std::span<const gpu::Ray> rays, bool any_hit, int threads, double* ms) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vkrt
