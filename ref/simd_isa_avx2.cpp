// The batch kernels built for avx2 (8 lanes); ref/CMakeLists.txt gives this file its -m flags and
// FMA contraction. pow from SLEEF's u10 log2 and exp2 (docs/error-model.md §7).
#include <immintrin.h>
#include <sleef.h>

#define FF_SIMD_NS avx2
#define FF_SIMD_W 8

namespace ff::ref::simd::avx2 {
typedef float vf __attribute__((vector_size(32)));
typedef int vi __attribute__((vector_size(32)));
inline vf vsqrt(vf x) { return (vf)_mm256_sqrt_ps((__m256)x); }
// x^y = 2^(y·log2 x) from SLEEF's u10 log2 and exp2 (each within 1.0 ULP): 2.5× faster than its u10 pow
// here, and within 1.55·2^-23 absolute for x in [0, 1], y > 0 (docs/error-model.md §7); log2 0 = −∞ gives 0.
inline vf vpow(vf x, vf y) { return (vf)Sleef_exp2f8_u10avx2(((__m256)y) * (__m256)Sleef_log2f8_u10avx2((__m256)x)); }
}  // namespace ff::ref::simd::avx2

#include "ref/simd_kernel_impl.h"
