// A light-power distribution over emissive triangles: an alias table (Vose's
// method) that picks triangle k with probability power_k / total in O(1).
// shaders/shared/light_sampling.h holds the layout, the pick, uniform points
// on a triangle and the area-to-solid-angle conversion; pick() here calls
// the same functions the shaders do.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "light_sampling.h"

namespace vkrt {

struct LightDistribution {
  std::vector<gpu::LightAliasEntry> table;  // one entry per power given, in their order; empty: nothing to pick
  double total_power = 0.0;

  uint32_t size() const { return uint32_t(table.size()); }
  bool empty() const { return table.empty(); }
  // The index picked by u in [0,1)^2 and the probability of picking it.
  gpu::LightPick pick(glm::vec2 u) const;
  // The probability of picking index k.
  float probability(uint32_t k) const { return table[k].pdf; }
  gpu::GpuLightDistribution info() const { return {size(), float(total_power), 0u, 0u}; }
};

// powers: one per emissive triangle, proportional to the light it gives
// (area x luminance of its emission, computed by the caller), finite and
// non-negative (else an Error naming the first bad index). Triangles of power
// 0 are never picked. No powers, or all 0: an empty distribution. At most
// 2^32 - 1 entries.
LightDistribution make_light_distribution(std::span<const float> powers);

}  // namespace vkrt
