// How the GPU LBVH builder makes the hierarchy and its boxes from the
// sorted Morton codes (docs/bvh.md).
#pragma once

namespace vkrt {

enum class LbvhHierarchy {
  SinglePass,  // lbvh_single_pass.comp: one bottom-up walk (Apetrei 2014), pass "single_pass"
  Karras,      // lbvh_karras.comp, then lbvh_fit_boxes.comp (passes "karras", "fit_boxes")
  Hploc,       // lbvh_hploc.comp: H-PLOC (Benthin et al. 2024), a different tree (pass "hploc")
};

}  // namespace vkrt
