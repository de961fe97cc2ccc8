// The batch kernels built for sse2 (4 lanes); ref/CMakeLists.txt gives this file its -m flags and
// FMA contraction. pow from SLEEF's u10 log2 and exp2 (docs/error-model.md §7).
#include <immintrin.h>
#include <sleef.h>

#define FF_SIMD_NS sse2
#define FF_SIMD_W 4

namespace ff::ref::simd::sse2 {
typedef float vf __attribute__((vector_size(16)));
typedef int vi __attribute__((vector_size(16)));
inline vf vsqrt(vf x) { return (vf)_mm_sqrt_ps((__m128)x); }
// x^y = 2^(y·log2 x) from SLEEF's u10 log2 and exp2 (each within 1.0 ULP): 2.5× faster than its u10 pow
// here, and within 1.55·2^-23 absolute for x in [0, 1], y > 0 (docs/error-model.md §7); log2 0 = −∞ gives 0.
inline vf vpow(vf x, vf y) { return (vf)Sleef_exp2f4_u10sse2(((__m128)y) * (__m128)Sleef_log2f4_u10sse2((__m128)x)); }
}  // namespace ff::ref::simd::sse2

#include "ref/simd_kernel_impl.h"
