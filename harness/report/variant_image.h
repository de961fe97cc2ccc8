// `ffconform run --variant NAME`: a named reference variant (ref/variant.h) drawn beside the reference
// and the implementation in the report, as a third picture. It is never judged, never a verdict's
// reference and never the default: the verdict still compares the implementation with GL's rule.
#pragma once
#include <string>
#include <string_view>

#include "harness/play/ref_context.h"
#include "harness/report/results.h"
#include "harness/case/scene.h"

namespace ff {

// The named variants, one list: X(name, report label, what it changes).
#define FF_NAMED_VARIANTS(X) X(phong, "Phong (not GL)", "smooth-shaded lit polygons lit per fragment (ref/phong.h)")

enum class NamedVariant {
#define FF_X(id, label, doc) id,
  FF_NAMED_VARIANTS(FF_X)
#undef FF_X
};

std::string_view variant_name(NamedVariant v);
std::string_view variant_label(NamedVariant v);  // the report's caption: says the picture is not GL
// The reference's variants with `v` applied over GL's defaults.
ref::Variants variants_for(NamedVariant v);
// Throws std::invalid_argument naming the known variants.
NamedVariant parse_named_variant(const std::string& name);

// Draws the scene through the live reference at `tier` with the variant and writes
// <dir>/<stem>.variant.png, recording its path and label in `c` (nothing when the image is empty).
void write_variant_image(const Scene& s, NamedVariant v, Tier tier, const std::string& dir, const std::string& stem,
                         CaseResult& c);

}  // namespace ff
