// What every loaded scene must satisfy whatever the file held, checked by
// the fuzz targets after a load that succeeded: the renderer indexes with
// these numbers, so a scene that breaks one would crash or read out of
// bounds later, far from the input that caused it. Aborts naming the
// broken invariant (libFuzzer then saves the input).
#pragma once
#include "scene/scene.hpp"

namespace vkrt::fuzz {

void check_scene_invariants(const Scene& scene);

// Loads through the fuzz target's reader `load`, then checks the scene and
// makes the shading data from it (mip levels, packed materials, the light
// distribution over emissive triangles), as a render would; a vkrt::Error
// anywhere is accepted (fuzz_errors.hpp).
template <class Load>
void load_and_check(Load&& load);

}  // namespace vkrt::fuzz

#include "fuzz_errors.hpp"
#include "render/shading_data.hpp"

template <class Load>
void vkrt::fuzz::load_and_check(Load&& load) {
  expect_clean([&] {
    const Scene scene = load();
    check_scene_invariants(scene);
    make_shading_data(scene);
  });
}
