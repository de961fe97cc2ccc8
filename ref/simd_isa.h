// The per-instruction-set builds of the batch kernels (ref/simd_kernel_impl.h) as the dispatcher
// (ref/simd_dispatch.cpp) sees them: one kernel-selecting function per ISA namespace.
#pragma once
#include <cstddef>
#include <cstdint>

#include "ref/simd_batch.h"

namespace ff::ref::simd {

// Processes vertices [b, e) (b a multiple of kMaxLanes) of component planes `in`/`out` of `stride` floats.
using KernelFn = void (*)(const BatchState&, const float* in, float* out, std::uint16_t* code, std::size_t stride,
                          std::size_t b, std::size_t e);

using PowFn = void (*)(const float* x, float y, float* out, std::size_t n);  // n a multiple of the lanes

namespace avx512 {
KernelFn select(const BatchState& s);
void pow_array(const float*, float, float*, std::size_t);
}  // namespace avx512
namespace avx2 {
KernelFn select(const BatchState& s);
void pow_array(const float*, float, float*, std::size_t);
}  // namespace avx2
namespace sse2 {
KernelFn select(const BatchState& s);
void pow_array(const float*, float, float*, std::size_t);
}  // namespace sse2

}  // namespace ff::ref::simd
