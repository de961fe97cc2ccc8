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

// §4.1.8 equation FUNC_ADD: C = Cs·S + Cd·D per channel, alpha included, clamped to [0,1] as GL 2.1
// does for a fixed-point buffer (§4.1.8 "the result is clamped"). The reference's buffer holds
// floats, so the destination is read back unrounded; cases keep sums below 1 so a float buffer
// (which skips the clamp) agrees. NaN in a source propagates (NaN·w is NaN; the clamp keeps it).
template <class S>
Vec4<S> blend_func_add(const Vec4<S>& src, const float* dst, gl::Enum sfactor, gl::Enum dfactor) {
  const S sw = blend_weight(sfactor, src.w), dw = blend_weight(dfactor, src.w);
  const Vec4<S> d = vec4_from<S>(dst);
  return clamp01(Vec4<S>(src.x * sw + d.x * dw, src.y * sw + d.y * dw, src.z * sw + d.z * dw, src.w * sw + d.w * dw));
}

}  // namespace ff::ref
