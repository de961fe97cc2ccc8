#include "harness/play/ref_context.h"

#include <stdexcept>

namespace ff {

std::unique_ptr<RefContext> make_ref_context_float(const RefOptions&);
std::unique_ptr<RefContext> make_ref_context_double(const RefOptions&);
std::unique_ptr<RefContext> make_ref_context_long_double(const RefOptions&);
#ifndef FF_NO_SIMD_TIER
std::unique_ptr<RefContext> make_ref_context_simd_float(const RefOptions&);
#else
// The Clang fuzz build (CMakeLists.txt "fuzzing") compiles its harness sources without ffref's SIMD
// kernels (ref/simd_isa_*.cpp); asking it for the batch tier is a caller's error.
std::unique_ptr<RefContext> make_ref_context_simd_float(const RefOptions&) {
  throw std::invalid_argument("tier 'simd-float' is not built (FF_NO_SIMD_TIER)");
}
#endif
#ifndef FF_NO_EXTENDED_TIERS
std::unique_ptr<RefContext> make_ref_context_float128(const RefOptions&);
std::unique_ptr<RefContext> make_ref_context_mpfr(const RefOptions&);
#else
// A build without the extended tiers (the Clang fuzz build: ref/scalar.h FF_NO_EXTENDED_TIERS) has
// no float128 or MPFR machine; asking for one is a caller's error, not a silent downgrade.
std::unique_ptr<RefContext> make_ref_context_float128(const RefOptions&) {
  throw std::invalid_argument("tier 'float128' is not built (FF_NO_EXTENDED_TIERS)");
}
std::unique_ptr<RefContext> make_ref_context_mpfr(const RefOptions&) {
  throw std::invalid_argument("tier 'mpfr' is not built (FF_NO_EXTENDED_TIERS)");
}
#endif

std::unique_ptr<RefContext> make_ref_context(const RefOptions& o) {
  switch (o.tier) {
    case Tier::Float: return make_ref_context_float(o);
    case Tier::Double: return make_ref_context_double(o);
    case Tier::LongDouble: return make_ref_context_long_double(o);
    case Tier::Float128: return make_ref_context_float128(o);
    case Tier::Mpfr: return make_ref_context_mpfr(o);
    case Tier::SimdFloat: return make_ref_context_simd_float(o);
  }
  return make_ref_context_double(o);
}

RefRun run_reference(const Scene& s, const RefOptions& opt) {
  auto ctx = make_ref_context(opt);
  RefRun r;
  r.out = play(s, *ctx);
  r.bounds = ctx->bounds();
  r.features = ctx->draw_features();
  r.magnitudes = ctx->magnitudes();
  return r;
}

}  // namespace ff
