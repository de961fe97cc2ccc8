// The SIMD batch tier as a reference context: ref::Machine<float> with the per-vertex path in the batch
// (ref/simd_batch.h), on as many threads as the machine has (only draws of 2^15 vertices or more split).
#include <thread>

#include "harness/play/ref_context_impl.h"

namespace ff {
std::unique_ptr<RefContext> make_ref_context_simd_float(const RefOptions& o) {
  const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return std::make_unique<RefContextT<float>>(o, &ref::simd::run, threads);
}
}  // namespace ff
