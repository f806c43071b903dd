// Vose's alias method ("A Linear Algorithm for Generating Random Numbers with
// a Given Distribution", IEEE TSE 17(9), 1991), in double, O(n).
#include "render/light_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "check.hpp"

namespace vkrt {

LightDistribution make_light_distribution(std::span<const float> powers) {
  CHECK(powers.size() < size_t(UINT32_MAX));
  double total = 0.0;
  for (size_t k = 0; k < powers.size(); ++k) {
    if (!std::isfinite(powers[k]) || powers[k] < 0.0f) {
      std::ostringstream msg;
      msg << "light power " << powers[k] << " of emissive triangle " << k << " (of " << powers.size()
          << "): powers must be finite and non-negative";
      throw Error(msg.str());
    }
    total += powers[k];
  }
  LightDistribution d;
  if (!(total > 0.0)) return d;
  const uint32_t n = uint32_t(powers.size());
  d.total_power = total;
  d.table.resize(n);

  // --- Split into the slots below their share (small) and the others ---------
  // scaled[k] = n p_k: the mass slot k must give to k, in units of one slot.
  std::vector<double> scaled(n);
  std::vector<uint32_t> small, large;
  for (uint32_t k = 0; k < n; ++k) {
    scaled[k] = double(powers[k]) / total * n;
    (scaled[k] < 1.0 ? small : large).push_back(k);
  }

  // --- Fill each small slot from a large entry, which may become small --------
  while (!small.empty() && !large.empty()) {
    uint32_t s = small.back(), l = large.back();
    small.pop_back();
    d.table[s].keep = float(scaled[s]);
    d.table[s].alias = l;
    scaled[l] = (scaled[l] + scaled[s]) - 1.0;  // Vose: better rounding than scaled[l] - (1 - scaled[s])
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // What is left is full up to rounding (a small one is at most a rounding
  // error below 1: never a triangle of power 0).
  for (uint32_t k : large) d.table[k] = {1.0f, k, 0.0f, 0.0f};
  for (uint32_t k : small) {
    CHECK_MSG(scaled[k] > 0.5, "alias table: slot " + std::to_string(k) + " left with " + std::to_string(scaled[k]));
    d.table[k] = {1.0f, k, 0.0f, 0.0f};
  }

  for (uint32_t k = 0; k < n; ++k) {
    gpu::LightAliasEntry& e = d.table[k];
    e.keep = std::clamp(e.keep, 0.0f, 1.0f);
    e.pdf = float(double(powers[k]) / total);
  }
  for (gpu::LightAliasEntry& e : d.table) e.alias_pdf = d.table[e.alias].pdf;
  return d;
}

gpu::LightPick LightDistribution::pick(glm::vec2 u) const {
  CHECK(!table.empty());
  gpu::LightSlot s = gpu::light_slot(size(), u);
  return gpu::light_pick(table[s.slot], s);
}

}  // namespace vkrt
