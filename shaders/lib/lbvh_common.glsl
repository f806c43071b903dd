// Helpers shared by the LBVH passes.
#ifndef VKRT_LBVH_COMMON_GLSL
#define VKRT_LBVH_COMMON_GLSL

// Order-preserving float <-> uint encoding: a < b as floats iff
// float_to_ordered(a) < float_to_ordered(b) as uints (finite, no NaN), so
// that bounds reduce with atomicMin/atomicMax. -0 is encoded as +0.
uint float_to_ordered(float f) {
  uint u = floatBitsToUint(f);
  if (u == 0x80000000u) u = 0u;
  return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}

float ordered_to_float(uint u) {
  return uintBitsToFloat((u & 0x80000000u) != 0u ? (u & 0x7FFFFFFFu) : ~u);
}

// 2^k / x correctly rounded (round to nearest even) for a positive normal
// float x, without relying on the precision of GPU division (GLSL allows
// 2.5 ulp): long division of the 24-bit mantissa. Returns 0 for x <= 2^-100
// (a flat axis) so that callers never multiply by inf.
float exact_pow2_div(int k, float x) {
  if (!(x > uintBitsToFloat(0x0D800000u))) return 0.0;  // 2^-100
  uint bits = floatBitsToUint(x);
  uint m = (bits & 0x7FFFFFu) | 0x800000u;        // x = m * 2^(e - 23)
  int e = int((bits >> 23) & 0xFFu) - 127;
  // q = floor(2^48 / m), 25 or 26 bits; rem = the remainder.
  uint q = 0u, rem = 1u;
  for (int i = 0; i < 48; ++i) {
    rem <<= 1;
    q <<= 1;
    if (rem >= m) { rem -= m; q |= 1u; }
  }
  // 2^k / x = q * 2^(k - e + 23 - 48) (+ rem); round q to 24 significant bits.
  int scale = k - e + 23 - 48;
  if (q >= (1u << 25)) return ldexp(float(q >> 2), scale + 2);  // m = 2^23: exact power of two
  uint mant = q >> 1;
  bool guard = (q & 1u) != 0u, sticky = rem != 0u;
  if (guard && (sticky || (mant & 1u) != 0u)) mant += 1u;
  return ldexp(float(mant), scale + 1);
}

// Half the surface area of a box, (xy + yz) + zx, without fused operations:
// the SAH costs of H-PLOC and the leaf collapse, equal to the host's
// (host/bvh/leaf_collapse.cpp collapse_area).
float precise_half_area(vec3 lo, vec3 hi) {
  vec3 e = hi - lo;
  precise float xy = e.x * e.y;
  precise float yz = e.y * e.z;
  precise float zx = e.z * e.x;
  precise float sum = xy + yz;
  precise float area = sum + zx;
  return area;
}

#endif
