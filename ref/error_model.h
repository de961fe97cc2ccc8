// The error model: how far a correct float32 GL implementation may be from the oracle, per term the
// draw uses (its Features mask). Derivation (docs/error-model.md):
//   §2.1.1 asks each floating-point operation to be accurate to about 1 part in 10^5 (ε = 1e-5) and
//   fixes 0^0 = 1. A term computed with k dependent operations on values of magnitude M carries at
//   most k·ε·M (first order). Exponentiation x^s multiplies a relative error δ of x by s (its
//   condition number), so (n⊙ĥ)^s carries (s+1)·k·ε relative. The sum over lights adds the bounds.
//   Conversion of a colour to the framebuffer may round: + ½ LSB of an 8-bit channel (§2.14.9).
//   Window coordinates: k operations over the clip-space magnitude, scaled by the viewport, plus the
//   subpixel snapping of 2^-bits px. Every bound is an upper bound; none is widened to absorb a
//   difference the spec forbids (a decision at an exact threshold — spot edge, n·VP = 0 — is not
//   covered and must not be).
#pragma once
#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <string>

#include "ref/features.h"
#include "ref/scalar.h"
#include "ref/state.h"

namespace ff::ref {

struct ErrorBounds {
  double color = 0;       // per channel, absolute, vertex colours
  double position = 0;    // window x/y, pixels
  double depth = 0;       // window z
  double gradient = 0;    // largest colour change per pixel along a drawn primitive (for the pixel layer)
  std::string derivation;
  void merge(const ErrorBounds& o) {
    color = std::max(color, o.color);
    position = std::max(position, o.position);
    depth = std::max(depth, o.depth);
    gradient = std::max(gradient, o.gradient);
    if (derivation.find(o.derivation) == std::string::npos) derivation += (derivation.empty() ? "" : "; ") + o.derivation;
  }
};

namespace errmodel {
inline constexpr double kEps = 1e-5;             // §2.1.1 per operation
inline constexpr double kHalfLsb = 0.5 / 255.0;  // §2.14.9 conversion to an 8-bit channel
// Operation counts (multiplies + adds + divides + square roots) along each term's dependency chain.
inline constexpr int kOpsTransform = 14;   // 4x4 modelview (7 deep) then projection (7 deep)
inline constexpr int kOpsNormal = 12;      // inverse-transpose 3x3 (5), rescale (3), normalise (4)
inline constexpr int kOpsLightVec = 10;    // VP = P − V, its length and normalisation
inline constexpr int kOpsDot = 5;
inline constexpr int kOpsHalf = 10;        // VP̂ + VP̂_e and its normalisation
inline constexpr int kOpsAtt = 8;          // d, d², the polynomial and its reciprocal
inline constexpr int kOpsProduct = 2;      // material × light, × factor
// A clip-generated vertex's colour a + s·(b − a) (§2.14.8) with s = d_a/(d_a − d_b): 2 distances, the
// difference, the quotient, the lerp's subtract-multiply-add. Colours are clamped to [0,1] before
// clipping (§2.14.6), so |b − a| <= 1 and the term is absolute. Whether a draw clips is not known when
// its bounds are derived, so every colour bound carries it (+6e-5 = 0.015 LSB for float32 GL).
inline constexpr int kOpsClip = 6;

template <class S> double mag3(const Vec4<S>& c) {
  return std::max({std::fabs(Traits<S>::to_double(c.x)), std::fabs(Traits<S>::to_double(c.y)),
                   std::fabs(Traits<S>::to_double(c.z))});
}
}  // namespace errmodel

// Colour bound for the lighting state current at a draw (one face; the larger of front and back).
template <class S> ErrorBounds lighting_bounds(const LightingState<S>& st, const Features& f) {
  using namespace errmodel;
  ErrorBounds b;
  if (!(f.bits & kLighting)) {
    b.color = kOpsClip * kEps + kHalfLsb;   // unlit: the colour passes through, clip lerp and conversion only
    b.derivation = "unlit: clip lerp 6 ops·1e-5 + ½ LSB";
    return b;
  }
  double worst = 0;
  for (int face = 0; face < ((f.bits & kTwoSide) ? 2 : 1); ++face) {
    const MaterialState<S>& m = st.material[face];
    // Colour material may replace a material colour by the current colour; the catalogue's colours lie
    // in [0,1], so those terms are bounded by 1.
    double cm = (f.bits & kColorMaterial) ? 1.0 : 0.0;
    double e = (mag3(m.emission) + mag3(m.ambient) * mag3(st.model.ambient) + cm) * kOpsProduct * kEps;
    for (int i = 0; i < gl::kMaxLights; ++i) {
      if (!((f.lightMask >> i) & 1u)) continue;
      const LightState<S>& l = st.lights[i];
      const LightFeatures& lf = f.light[i];
      double amb = (std::max(mag3(m.ambient), cm)) * mag3(l.ambient);
      double dif = (std::max(mag3(m.diffuse), cm)) * mag3(l.diffuse);
      double spe = (std::max(mag3(m.specular), cm)) * mag3(l.specular);
      double shin = Traits<S>::to_double(m.shininess);
      // Relative error of each factor, first order.
      double relDot = (kOpsNormal + kOpsLightVec + kOpsDot) * kEps;
      double relSpec = lf.specular ? (shin + 1) * (kOpsNormal + kOpsLightVec + kOpsHalf + kOpsDot) * kEps : 0;
      double relAtt = lf.attenuated ? kOpsAtt * kEps : 0;
      double relSpot = lf.spot ? (Traits<S>::to_double(l.spotExponent) + 1) * (kOpsLightVec + kOpsDot) * kEps : 0;
      // The attenuation/spot factors are at most 1 (k0 ≥ 1 is not guaranteed: bound by 1/k0 when k1=k2=0).
      double scale = 1.0;
      if (lf.attenuated) {
        double k0 = Traits<S>::to_double(l.constantAtt);
        scale = k0 > 0 ? std::max(1.0, 1.0 / k0) : 1e30;
      }
      double sum = amb + dif + (lf.specular ? spe : 0);
      e += scale * (amb * kOpsProduct * kEps + dif * (relDot + kOpsProduct * kEps) +
                    (lf.specular ? spe * (relSpec + kOpsProduct * kEps) : 0) + sum * (relAtt + relSpot));
    }
    worst = std::max(worst, e);
  }
  b.color = worst + kOpsClip * kEps + kHalfLsb;
  b.derivation = "lighting[" + f.describe() + "]: Σ terms·ops·1e-5 (§2.1.1) + clip lerp 6 ops·1e-5 + ½ LSB";
  return b;
}

// Window-coordinate bound for a vertex whose |NDC| is at most `ndcMagnitude` (§2.11.1).
inline ErrorBounds position_bounds(double ndcMagnitude, int viewportW, int viewportH, int subpixelBits) {
  using namespace errmodel;
  ErrorBounds b;
  double extent = 0.5 * std::max(viewportW, viewportH);
  b.position = (kOpsTransform + 3) * kEps * extent * (1 + ndcMagnitude) + std::ldexp(1.0, -subpixelBits);
  b.depth = (kOpsTransform + 3) * kEps * (1 + ndcMagnitude) + std::ldexp(1.0, -24);
  b.derivation = "window: (14+3) ops·1e-5·(viewport/2)·(1+|ndc|) + 2^-subpixel";
  return b;
}

// The same bounds for an implementation whose every operation has relative error at most `opEps`
// instead of §2.1.1's 1e-5, and whose outputs are neither converted to 8 bits nor snapped: the bound
// of a reference tier against the oracle (opEps = kTierEpsMultiple · that tier's epsilon). Every term
// of the model is first order, k·ε·M, so removing the constant terms (½ LSB, 2^-subpixel, 2^-24 depth
// quantum) and scaling by opEps/1e-5 gives it exactly. The gradient is a property of the scene: kept.
inline constexpr double kTierEpsMultiple = 4.0;   // docs/error-model.md §5: 2 for u = ε/2 per op, ×2 for second order and the magnitude estimates
inline ErrorBounds tier_bounds(const ErrorBounds& gl, double opEps, int subpixelBits) {
  using namespace errmodel;
  const double k = opEps / kEps;
  ErrorBounds b;
  b.color = std::max(0.0, gl.color - kHalfLsb) * k;
  b.position = std::max(0.0, gl.position - std::ldexp(1.0, -subpixelBits)) * k;
  b.depth = std::max(0.0, gl.depth - std::ldexp(1.0, -24)) * k;
  b.gradient = gl.gradient;
  b.derivation = "tier: (" + gl.derivation + ") with 1e-5 -> " + std::to_string(opEps) + ", no conversion, no snapping";
  return b;
}

}  // namespace ff::ref
