// Per-vertex work before lighting (GL 2.1 §2.11): object → eye → clip coordinates, and the normal's
// path to eye space: n·M⁻¹ (inverse-transpose), RESCALE_NORMAL, NORMALIZE (§2.11.3).
#pragma once
#include "ref/transform.h"
#include "ref/variant.h"

namespace ff::ref {

// §2.11.3. n' = n·M⁻¹; RESCALE_NORMAL multiplies by f = 1/√(m31²+m32²+m33²) of M⁻¹ (its third row);
// NORMALIZE divides by ‖n''‖. A zero normal stays zero under NORMALIZE (the spec leaves 0/0 undefined).
template <class S>
Vec3<S> eye_normal(const Vec3<S>& n, const Mat3<S>& mInv, bool rescale, bool normalizeOn,
                   Mutant mutant = Mutant::None) {
  // Row vector times matrix: component j is n · (column j of M⁻¹).
  Vec3<S> e(dot(n, Vec3<S>(mInv[0])), dot(n, Vec3<S>(mInv[1])), dot(n, Vec3<S>(mInv[2])));
  if (rescale) {  // then NORMALIZE, in the spec's order (the two agree up to rounding)
    S r2 = mInv[0][2] * mInv[0][2] + mInv[1][2] * mInv[1][2] + mInv[2][2] * mInv[2][2];
    e = e * (S(1) / Traits<S>::sqrt(r2));
  }
  if (normalizeOn && mutant != Mutant::NoNormalize) e = normalize(e);
  return e;
}

// Eye coordinates divided by w_e (the point the lighting equation calls V).
template <class S>
Vec3<S> eye_point(const Vec4<S>& e) {
  return xyz(e) / e.w;
}

}  // namespace ff::ref
