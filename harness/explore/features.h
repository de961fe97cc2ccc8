// The features a case uses, read from its text: the lighting terms of ref/features.h (derived the
// same way from the state at each draw) plus the rasterization and transform state explore varies.
// Read from text, not from the parsed calls, so a signature names what the case file says.
#pragma once
#include <cstdint>
#include <string>

namespace ff::explore {

// X(bit, name, primitive-kind?). Names of the lighting terms are those of ref::Features::describe().
#define FF_EXPLORE_FEATURES(X)                                                                         \
  X(Lighting, "lighting", false)                                                                       \
  X(Positional, "positional", false)                                                                   \
  X(Attenuated, "attenuated", false)                                                                   \
  X(Spot, "spot", false)                                                                               \
  X(Specular, "specular", false)                                                                       \
  X(LocalViewer, "local-viewer", false)                                                                \
  X(TwoSide, "two-side", false)                                                                        \
  X(SeparateSpecular, "separate-specular", false)                                                      \
  X(Normalize, "normalize", false)                                                                     \
  X(Rescale, "rescale", false)                                                                         \
  X(ColorMaterial, "color-material", false)                                                            \
  X(BackMaterial, "back-material", false) /* Material BACK between Begin/End, or ColorMaterial BACK */ \
  X(Flat, "flat", false)                                                                               \
  X(ClipPlane, "clip-plane", false)                                                                    \
  X(Blend, "blend", false)                                                                             \
  X(Cull, "cull", false)                                                                               \
  X(WidePoint, "wide-point", false)                                                                    \
  X(WideLine, "wide-line", false)                                                                      \
  X(ClipW, "clip-w", false) /* a Vertex with w given */                                                \
  X(Points, "points", true)                                                                            \
  X(Lines, "lines", true)                                                                              \
  X(Polygons, "polygons", true)

enum Feature : std::uint32_t {
#define FF_X(bit, name, prim) k##bit,
  FF_EXPLORE_FEATURES(FF_X)
#undef FF_X
      kFeatureCount
};

using FeatureSet = std::uint32_t;
constexpr FeatureSet bit(Feature f) { return FeatureSet{1} << f; }
// The primitive-kind bits: they say where a difference shows, not which mechanism causes it.
FeatureSet primitive_bits();

// Union over the draws that have at least one vertex of the state in effect at each.
// Unknown lines are ignored (the parser decides validity, not this).
FeatureSet scan_features(const std::string& caseText);

// "lighting+spot+points" in the order of the list; "none" for the empty set.
std::string describe(FeatureSet f);
// The inverse of describe(); throws std::invalid_argument on an unknown name.
FeatureSet parse_features(const std::string& s);

}  // namespace ff::explore
