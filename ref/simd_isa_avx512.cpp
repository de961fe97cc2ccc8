// The batch kernels built for avx512 (16 lanes); ref/CMakeLists.txt gives this file its -m flags and
// FMA contraction. pow from SLEEF's u10 log2 and exp2 (docs/error-model.md §7).
#include <immintrin.h>
#include <sleef.h>

#define FF_SIMD_NS avx512
#define FF_SIMD_W 16

namespace ff::ref::simd::avx512 {
typedef float vf __attribute__((vector_size(64)));
typedef int vi __attribute__((vector_size(64)));
// The masked form: GCC 12 warns on _mm512_sqrt_ps's undefined source operand.
inline vf vsqrt(vf x) { return (vf)_mm512_mask_sqrt_ps((__m512)x, __mmask16(0xFFFF), (__m512)x); }
// x^y = 2^(y·log2 x) from SLEEF's u10 log2 and exp2 (each within 1.0 ULP): 2.5× faster than its u10 pow
// here, and within 1.55·2^-23 absolute for x in [0, 1], y > 0 (docs/error-model.md §7); log2 0 = −∞ gives 0.
inline vf vpow(vf x, vf y) {
  return (vf)Sleef_exp2f16_u10avx512f(((__m512)y) * (__m512)Sleef_log2f16_u10avx512f((__m512)x));
}
}  // namespace ff::ref::simd::avx512

#include "ref/simd_kernel_impl.h"
