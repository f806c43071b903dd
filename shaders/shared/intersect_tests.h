// The ray/triangle and ray/box tests a traversal kernel uses, chosen by
// specialization constants (intersect.glsl): the trace and render kernels
// of every layout take them (`--tri-test`, `--box-test`). The defaults are
// the exact ones; the others exist to measure what exactness costs and
// buys (vkrt bench --numerics, docs/robustness.md).
#ifndef VKRT_INTERSECT_TESTS_H
#define VKRT_INTERSECT_TESTS_H
#include "glsl_cpp.h"
VKRT_NAMESPACE_BEGIN

// Specialization constant ids; above every pass's own ids (RENDER_SPEC_*, RADIX_SPEC_*).
VKRT_CONST(uint, INTERSECT_SPEC_TRI_TEST, 16u);
VKRT_CONST(uint, INTERSECT_SPEC_BOX_TEST, 17u);

// Woop, Benthin and Wald's watertight test (the default), or
// Moller-Trumbore's (edge vectors from v0: a shared edge is evaluated
// differently in its two triangles, so a ray through it can miss both).
VKRT_CONST(uint, TRI_TEST_WATERTIGHT, 0u);
VKRT_CONST(uint, TRI_TEST_MOLLER, 1u);
// Ize's robust slab test with parallel slabs handled by selects (the
// default), or the plain slab test: 1/dir may be inf, 0 * inf gives NaN
// for an origin on a slab plane, min/max decide what NaN means, and no
// rounding margin on tfar.
VKRT_CONST(uint, BOX_TEST_ROBUST, 0u);
VKRT_CONST(uint, BOX_TEST_FAST, 1u);

VKRT_NAMESPACE_END
#endif
