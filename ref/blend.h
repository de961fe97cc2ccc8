// The per-fragment colour arithmetic of §4.1.8 (blending) and the clamp to [0,1] that precedes the
// colour buffer (§2.14.6, §4.1.8), for every tier.
#pragma once
#include "ref/glenum.h"
#include "ref/vecmath.h"

namespace ff::ref {

// Each channel clamped to [0,1]; bounds inclusive. NaN is kept (neither comparison holds), so a NaN
// colour stays visible to the robustness checks.
template <class S>
Vec4<S> clamp01(const Vec4<S>& c) {
  auto cl = [](S v) { return v < S(0) ? S(0) : (v > S(1) ? S(1) : v); };
  return Vec4<S>(cl(c.x), cl(c.y), cl(c.z), cl(c.w));
}

// The blend factors the reference models (§4.1.8 Table 4.2); others are refused by the parser.
inline bool is_modelled_factor(gl::Enum f) {
  return f == gl::ZERO || f == gl::ONE || f == gl::SRC_ALPHA || f == gl::ONE_MINUS_SRC_ALPHA;
}

// §4.1.8 Table 4.2: the weight a factor gives, from the source alpha As (the four modelled factors).
template <class S>
S blend_weight(gl::Enum factor, S srcAlpha) {
  switch (factor) {
    case gl::ZERO: return S(0);
    case gl::SRC_ALPHA: return srcAlpha;
    case gl::ONE_MINUS_SRC_ALPHA: return S(1) - srcAlpha;
    default: return S(1);  // ONE
  }
}

}  // namespace ff::ref
