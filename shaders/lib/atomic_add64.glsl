// A 64-bit sum in a storage buffer kept as a lo/hi pair of uints: ADD64 adds
// `value` to lo atomically and carries into hi when lo wraps around.
#ifndef VKRT_ATOMIC_ADD64_GLSL
#define VKRT_ATOMIC_ADD64_GLSL

#define ADD64(lo, hi, value)                        \
  {                                                 \
    uint old_ = atomicAdd(lo, value);               \
    if (old_ + (value) < old_) atomicAdd(hi, 1u);   \
  }

#endif
