// Per-vertex error bounds (docs/error-model.md §2–§3): the colour and window-coordinate bounds of one
// vertex from the values the draw actually computes there — the vertex's distance to each light, its
// attenuation, its spot and specular dot products, its normal's length, the magnitudes its transform
// chain adds up and its own clip w. A term whose first derivative is bounded on the interval the
// §2.1.1 operation errors can reach gets derivative × input error (first order, §2.1.1); a term whose
// value may jump inside that interval (spot cone edge, f_i at n·VP̂ = 0) or whose derivative is
// unbounded there (x^e with 0 < e < 1 near x = 0, 1/0 attenuation, VP̂ or ĥ of a zero vector) makes the
// vertex's colour a tie: no bound is claimed and the draw's colours are not compared (a note says
// why), as a decision at an exact threshold is decided exactly rather than widened.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>

#include "ref/error_model.h"
#include "ref/features.h"
#include "ref/scalar.h"
#include "ref/state.h"
#include "ref/vecmath.h"

namespace ff::ref {

// |m_ij| of a matrix, column-major as glm, and |A|·v: the magnitudes a matrix product adds up, which
// bound its rounding error (§2.1.1 charges each operation against the size of its operands).
using AbsMatrix = std::array<double, 16>;
template <class S>
AbsMatrix abs_matrix(const Mat4<S>& m) {
  AbsMatrix a{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a[c * 4 + r] = std::fabs(Traits<S>::to_double(m[c][r]));
  return a;
}
inline void abs_times(const AbsMatrix& a, const double in[4], double out[4]) {
  for (int r = 0; r < 4; ++r) out[r] = a[r] * in[0] + a[4 + r] * in[1] + a[8 + r] * in[2] + a[12 + r] * in[3];
}

struct VertexColorBound {
  double color = 0;           // per channel, absolute: the lighting terms only (no clip lerp, no ½ LSB)
  const char* tie = nullptr;  // non-null: the colour is not determined to §2.1.1's precision (why)
};

namespace vbound {
using errmodel::kEps;  // §2.1.1
// One matrix product with a vector: the row's 4 mul + 3 add (7), on a matrix whose entries carry
// errors of their own: their construction (≤ 10 ops: rotate's axis normalisation, cos, sin, 1 − c and
// the products) and one stack multiply (7). 7 + 17 = 24 per product.
inline constexpr int kOpsMatrixProduct = 24;
inline constexpr int kOpsNormal = 12 + 17;  // inverse-transpose (5), rescale (3), normalise (4), matrix entries
inline constexpr int kOpsNormalise = 4;     // dot, sqrt, divide per component
inline constexpr int kOpsDot = 5;
inline constexpr int kOpsAtt = 8;      // the polynomial k0 + k1·d + k2·d² and its reciprocal
inline constexpr int kOpsProduct = 2;  // material × light, × factor

// A term that may jump (a decision within its input's error of the threshold) by at most this much
// is added to the bound instead of making the vertex a tie: below the ½ LSB conversion term, so the
// bound grows by less than one 8-bit step.
inline constexpr double kMaxJump = 0.5 / 255.0;

template <class S>
double dbl(const S& v) {
  return Traits<S>::to_double(v);
}
template <class S>
double len3(const Vec3<S>& v) {
  const double x = dbl(v.x), y = dbl(v.y), z = dbl(v.z);
  return std::sqrt(x * x + y * y + z * z);
}
template <class S>
double chan(const Vec4<S>& c, int k) {
  return std::fabs(dbl(k == 0 ? c.x : k == 1 ? c.y : c.z));
}

// x^e (0^0 = 1, §2.1.1) for x in [0, 1] known to ±dx: the largest change over [x − dx, x + dx] ∩ [0, 1]
// by the mean value theorem. e ≥ 1: the derivative e·ξ^(e−1) grows with ξ, take ξ = min(1, x + dx).
// 0 < e < 1: it grows as ξ falls, take ξ = x − dx; unbounded when that reaches 0 (returns +inf).
// e = 0: constant. NaN in: NaN out (the caller treats a non-finite result as a tie).
inline double pow_change(double x, double dx, double e) {
  if (e == 0) return 0;
  if (e >= 1) return e * std::pow(std::min(1.0, x + dx), e - 1) * dx;
  const double lo = x - dx;
  return lo > 0 ? e * std::pow(lo, e - 1) * dx : INFINITY;
}
inline double pow0(double x, double e) { return e == 0 ? 1.0 : (x <= 0 ? 0.0 : std::pow(x, e)); }
}  // namespace vbound

// What one vertex knows about itself, for the bound: V (eye position after the divide by w_e) and the
// magnitude its modelview products add up to (max over x, y, z of Σ_j |M_ij|·|obj_j|, over |w_e|),
// the normal after the §2.11.3 stage and the object normal's length (for NORMALIZE's range).
template <class S>
struct VertexBoundInput {
  Vec3<S> eyePos;
  double eyeMag = 0;
  Vec3<S> normal;
  double objectNormalLength = 1;
};

// One light's error at the vertex for one face (n already negated for the back face), colour channel k.
template <class S>
VertexColorBound light_bound(const LightingState<S>& st, const LightState<S>& l, const LightFeatures& lf,
                             const MaterialState<S>& m, double cm, const VertexBoundInput<S>& in, const Vec3<S>& n,
                             int k) {
  using namespace vbound;
  VertexColorBound out;
  const double amb = std::max(chan(m.ambient, k), cm) * chan(l.ambient, k);
  const double dif = std::max(chan(m.diffuse, k), cm) * chan(l.diffuse, k);
  const double spe = lf.specular ? std::max(chan(m.specular, k), cm) * chan(l.specular, k) : 0.0;
  if (amb + dif + spe == 0) return out;
  const bool positional = l.position.w != S(0);
  // VP (§2.14.1): the light's direction, or P/w − V. Its direction error: the light position was
  // transformed at glLight time and V by the modelview (24 ops each over their magnitudes), the
  // subtract adds one; over ‖VP‖ that is a direction error, unbounded as the vertex reaches the light.
  const Vec3<S> vp = positional ? Vec3<S>(xyz(l.position) / l.position.w - in.eyePos) : xyz(l.position);
  const double d = len3(vp);
  if (!(d > 0) || !std::isfinite(d)) {
    out.tie = "VP is zero or not finite: VP̂ undefined";
    return out;
  }
  const double pMag = positional ? len3(Vec3<S>(xyz(l.position) / l.position.w)) : d;
  const double relD =
      positional ? (kOpsMatrixProduct + 1) * kEps * (pMag + in.eyeMag) / d + kOpsDot * kEps : kOpsMatrixProduct * kEps;
  const double dl = relD + kOpsNormalise * kEps;  // |error| of the unit vector VP̂
  // att_i = 1/P(d), P = k0 + k1·d + k2·d² (k ≥ 0, §2.14.2): relative error ops·ε plus d's relative
  // error times P's condition number d·P'(d)/P(d) = (k1·d + 2·k2·d²)/P ≤ 2. P = 0 is 1/0: a tie.
  double att = 1, relAtt = 0;
  if (lf.attenuated) {
    const double k0 = dbl(l.constantAtt), k1 = dbl(l.linearAtt), k2 = dbl(l.quadraticAtt);
    const double p = k0 + k1 * d + k2 * d * d;
    if (!(p > 0) || !std::isfinite(p)) {
      out.tie = "attenuation k0 + k1·d + k2·d² = 0: att_i = 1/0";
      return out;
    }
    att = 1 / p;
    relAtt = kOpsAtt * kEps + (k1 * d + 2 * k2 * d * d) / p * relD;
  }
  // spot_i = (P̂V·ŝ)^x inside the cone, 0 outside (§2.14.1). A vertex whose P̂V·ŝ lies within the
  // dot's error of cos(cutoff) — but not exactly on it, which is decided exactly — may be lit or not:
  // a tie unless the light's term there is at most kMaxJump (then added to the bound). Outside by
  // more than the error: the light adds nothing.
  double spot = 1, dSpot = 0, jumps = 0;
  if (lf.spot) {
    const S tS = dot(-normalize(vp), normalize(l.spotDirection));
    const S cS = Traits<S>::cos_deg(l.spotCutoff);
    const double t = dbl(tS), c = dbl(cS), x = dbl(l.spotExponent);
    const double dt = dl + (kOpsMatrixProduct + kOpsNormalise + kOpsDot) * kEps;
    const double edge = pow0(std::max(c, 0.0), x);
    if (!(tS == cS) && std::fabs(t - c) <= dt) {
      const double jump = att * edge * (amb + dif + spe);  // the light's whole term may come or go
      if (jump > kMaxJump) {
        out.tie = "spot: P̂V·ŝ within its error of cos(cutoff)";
        return out;
      }
      jumps += jump;
    }
    if (!(tS >= cS)) {  // outside the cone (or NaN): contributes 0, or the jump when within the error
      out.color = jumps;
      return out;
    }
    spot = pow0(std::max(t, 0.0), x);
    dSpot = pow_change(std::max(t, 0.0), dt, x) + kEps * spot;
    if (!std::isfinite(dSpot)) {
      out.tie = "spot: exponent below 1 with P̂V·ŝ near 0 (unbounded derivative)";
      return out;
    }
  }
  const double nLen = len3(n);
  const S xS = dot(n, normalize(vp));
  const double x = dbl(xS), xc = std::max(x, 0.0);
  const double dx = nLen * (kOpsNormal * kEps + dl + kOpsDot * kEps);  // n⊙VP̂ is 1-Lipschitz in n·VP̂
  const double dxc = x + dx > 0 ? dx : 0.0;  // n·VP̂ below −dx: n⊙VP̂ is exactly 0 in every such GL
  double sp = 0, dSp = 0;
  if (spe > 0) {
    // ĥ = normalize(VP̂ + VP̂_e): the sum's error over its length, unbounded as VP̂ → −VP̂_e.
    const bool local = st.model.localViewer;
    const double vLen = len3(in.eyePos);
    if (local && !(vLen > 0)) {
      out.tie = "local viewer at the vertex: VP̂_e undefined";
      return out;
    }
    const Vec3<S> e = local ? normalize(-in.eyePos) : Vec3<S>(S(0), S(0), S(1));
    const Vec3<S> hsum = normalize(vp) + e;
    const double hLen = len3(hsum);
    const double de = local ? (kOpsMatrixProduct + 1) * kEps * in.eyeMag / vLen + kOpsNormalise * kEps : 0.0;
    if (!(hLen > 0)) {
      out.tie = "VP̂ = −VP̂_e: ĥ undefined";
      return out;
    }
    const double dh = (dl + de + kEps * 2) / hLen + kOpsNormalise * kEps;
    const double y = std::max(dbl(dot(n, normalize(hsum))), 0.0);
    const double dy = nLen * (kOpsNormal * kEps + dh + kOpsDot * kEps);
    const double shin = dbl(m.shininess);
    const double value = pow0(y, shin);
    // f_i = 1 iff n·VP̂ > 0: within its error of 0 (not exactly 0) GL may add the highlight or not.
    if (!(xS == S(0)) && std::fabs(x) <= dx) {
      const double jump = att * spot * spe * std::min(1.0, value + pow_change(y, dy, shin));
      if (!(jump <= kMaxJump)) {
        out.tie = "f_i: n·VP̂ within its error of 0 under a highlight";
        return out;
      }
      jumps += jump;
    }
    if (xS > S(0)) {
      sp = value;
      dSp = pow_change(y, dy, shin) + kEps * value;
      if (!std::isfinite(dSp)) {
        out.tie = "specular: shininess below 1 with n·ĥ near 0 (unbounded derivative)";
        return out;
      }
    }
  }
  const double g = att * spot;
  const double sum = amb + dif * xc + spe * sp;
  out.color =
      g * (amb * kOpsProduct * kEps + dif * (dxc + xc * kOpsProduct * kEps) + spe * (dSp + sp * kOpsProduct * kEps)) +
      sum * (att * dSpot + g * relAtt + kOpsProduct * kEps * g) + jumps;
  return out;
}

// §2.14.6 clamps each colour component to [0, 1]: a component whose unclamped value lies beyond 1 (or
// below 0) by more than its bound comes out exactly 1 (or 0) in every implementation the bound covers.
inline bool surely_clamped(double unclamped, double bound) { return unclamped - bound > 1 || unclamped + bound < 0; }

// The lighting part of a vertex's colour bound, per channel then the largest: e_cm and a_cm·a_cs
// (2 ops each) and the sum over lights, for each face lit; a channel whose unclamped colour
// (`unclamped[face]`, null when not known) surely clamps adds nothing. NORMALIZE of a normal whose
// square leaves float's range (|n| outside 2^±60, beyond §2.1.1's 2^32) or of a zero normal is
// undefined: a tie.
template <class S>
VertexColorBound vertex_color_bound(const LightingState<S>& st, const Features& f, const VertexBoundInput<S>& in,
                                    const Vec4<S>* unclamped = nullptr) {
  using namespace vbound;
  VertexColorBound out;
  if (!(f.bits & kLighting)) return out;
  if ((f.bits & kNormalize) && !(in.objectNormalLength >= 0x1p-60 && in.objectNormalLength <= 0x1p60)) {
    out.tie = "NORMALIZE of a normal outside 2^±60 (or zero): undefined";
    return out;
  }
  const double cm = (f.bits & kColorMaterial) ? 1.0 : 0.0;
  for (int face = 0; face < ((f.bits & kTwoSide) ? 2 : 1); ++face) {
    const MaterialState<S>& m = st.material[face];
    const Vec3<S> n = face == 0 ? in.normal : -in.normal;  // back faces light with −n (§2.14.1)
    for (int k = 0; k < 3; ++k) {
      double e = (chan(m.emission, k) + chan(m.ambient, k) * chan(st.model.ambient, k) + cm) * kOpsProduct * kEps;
      for (int i = 0; i < gl::kMaxLights; ++i) {
        if (!((f.lightMask >> i) & 1u)) continue;
        VertexColorBound lb = light_bound(st, st.lights[i], f.light[i], m, cm, in, n, k);
        if (lb.tie) return lb;
        e += lb.color;
      }
      const Vec4<S>* u = unclamped ? &unclamped[face] : nullptr;
      if (u && surely_clamped(dbl(k == 0 ? u->x : k == 1 ? u->y : u->z), e)) e = 0;
      out.color = std::max(out.color, e);
    }
  }
  if (!std::isfinite(out.color)) out.tie = "colour bound not finite (inputs outside §2.1.1's ranges)";
  return out;
}

// Window x/y/z bounds of one vertex inside the view volume (§2.11.1), first order: the two 4x4 products
// carry 2·24·ε·mag_i on clip coordinate i (mag = |P|·|M|·|obj|, component-wise absolute values); the
// divide gives (δc_i + |ndc_i|·δw)/|w| + ε·|ndc_i|; the viewport's multiply-add 2·ε over its operands.
// The derivative 1/w of the divide is unbounded only at w = 0, which the view volume excludes; a
// vertex close to it gets the large bound its own w gives. Plus the subpixel snap and depth quantum.
struct WindowBound {
  double position = 0, depth = 0;
};
inline WindowBound vertex_window_bound(const double clip[4], const double mag[4], double vpX, double vpY, double vpW,
                                       double vpH, double depthN, double depthF, int subpixelBits) {
  using namespace vbound;
  const double w = std::fabs(clip[3]), dw = 2 * kOpsMatrixProduct * kEps * mag[3];
  double ndcErr[3], ndc[3];
  for (int i = 0; i < 3; ++i) {
    ndc[i] = std::fabs(clip[i]) / w;
    ndcErr[i] = (2 * kOpsMatrixProduct * kEps * mag[i] + ndc[i] * dw) / w + kEps * ndc[i];
  }
  auto axis = [&](double extent, double origin, int i) {
    return 0.5 * extent * ndcErr[i] + 2 * kEps * (0.5 * extent * ndc[i] + std::fabs(origin + 0.5 * extent));
  };
  WindowBound b;
  b.position = std::max(axis(vpW, vpX, 0), axis(vpH, vpY, 1)) + std::ldexp(1.0, -subpixelBits);
  const double half = 0.5 * std::fabs(depthF - depthN), mid = 0.5 * std::fabs(depthF + depthN);
  b.depth = half * ndcErr[2] + 2 * kEps * (half * ndc[2] + mid) + std::ldexp(1.0, -24);
  if (!std::isfinite(b.position)) b.position = INFINITY;
  return b;
}

}  // namespace ff::ref
