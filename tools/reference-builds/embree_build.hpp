// Embree 3 BVH build times of a triangle soup, for vkrt-reference-builds.
#pragma once
#include <span>
#include <string>

#include <glm/glm.hpp>

namespace vkrt::reference {

enum class EmbreeQuality { Low, Medium, High };  // RTC_BUILD_QUALITY_*

const char* embree_quality_name(EmbreeQuality quality);  // "low", "medium", "high"

struct EmbreeTiming {
  double ms = 0, ms_min = 0, ms_max = 0;  // rtcCommitScene wall time: median, min, max
};

// Builds the triangles (`positions`: 3 per triangle) into a static Embree
// scene of one triangle geometry (scene and geometry at `quality`) on a
// device made with "threads=N": one warm-up build, then `reps` timed builds
// (at least 1), each a fresh scene; only rtcCommitScene is timed. Throws
// vkrt::Error naming the Embree error.
EmbreeTiming time_embree_build(std::span<const glm::vec3> positions, EmbreeQuality quality, int threads,
                               int reps);

// "3.13.5" (the library's, not the header's).
std::string embree_version();

}  // namespace vkrt::reference
