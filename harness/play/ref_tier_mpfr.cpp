// The reference context instantiated at one tier (one file per tier keeps builds parallel).
#include "harness/play/ref_context_impl.h"

namespace ff {
std::unique_ptr<RefContext> make_ref_context_mpfr(const RefOptions& o) {
  return std::make_unique<RefContextT<ref::Mpfr>>(o);
}
}  // namespace ff
