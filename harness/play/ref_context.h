// The reference side of the Context interface: plays calls into ref::Machine<S> at a chosen tier.
#pragma once
#include <memory>
#include <string>

#include "harness/play/context.h"
#include "harness/play/tier.h"
#include "ref/error_model.h"
#include "ref/precision_bound.h"
#include "ref/features.h"
#include "ref/variant.h"

namespace ff {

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
  // The magnitudes the draws involved (ref/precision_bound.h), valid after finish().
  virtual ref::Magnitudes magnitudes() const = 0;
};

std::unique_ptr<RefContext> make_ref_context(const RefOptions& opt);

// Plays a scene through the reference (convenience).
struct RefRun {
  Outputs out;
  ref::ErrorBounds bounds;
  std::vector<ref::Features> features;
  ref::Magnitudes magnitudes;
};
RefRun run_reference(const Scene& s, const RefOptions& opt);

}  // namespace ff
