// The reference side of the Context interface: plays calls into ref::Machine<S> at a chosen tier.
#pragma once
#include <memory>
#include <string>

#include "harness/play/context.h"
#include "ref/error_model.h"
#include "ref/features.h"
#include "ref/variant.h"

namespace ff {

// SimdFloat: the SIMD batch tier (ref/simd_batch.h), float32 with its own error bound (docs/error-model.md §6).
enum class Tier { Float, Double, LongDouble, Float128, Mpfr, SimdFloat };
std::string_view tier_name(Tier t);
Tier parse_tier(const std::string& s);   // "float" "double" "long-double" "float128" "mpfr" "simd-float"; throws std::invalid_argument

struct RefOptions {
  Tier tier = Tier::Double;
  ref::Variants variants;
  bool specialised = true;
};

class RefContext : public Context {
 public:
  // The error model's bounds and the features of each draw, valid after finish().
  virtual ref::ErrorBounds bounds() const = 0;
  virtual std::vector<ref::Features> draw_features() const = 0;
};

std::unique_ptr<RefContext> make_ref_context(const RefOptions& opt);

// Plays a scene through the reference (convenience).
struct RefRun {
  Outputs out;
  ref::ErrorBounds bounds;
  std::vector<ref::Features> features;
};
RefRun run_reference(const Scene& s, const RefOptions& opt);

}  // namespace ff
