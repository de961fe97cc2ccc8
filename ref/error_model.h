// The error model: how far a correct float32 GL implementation may be from the oracle. Derivation
// (docs/error-model.md): §2.1.1 asks each floating-point operation to be accurate to about 1 part in
// 10^5 (ε = 1e-5) and fixes 0^0 = 1. A term computed with k dependent operations on values of
// magnitude M carries at most k·ε·M (first order); a function of such a term adds its derivative
// times that error. Each vertex's colour and window bounds come from its own values
// (ref/vertex_bounds.h); a scene's bound is the largest over its vertices. Conversion of a colour to
// the framebuffer may round: + ½ LSB of an 8-bit channel (§2.14.9). Window coordinates add the
// subpixel snapping of 2^-bits px. Every bound is an upper bound; none is widened to absorb a
//   difference the spec forbids (a decision at an exact threshold — spot edge, n·VP = 0 — is not
//   covered and must not be).
#pragma once
#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <string>
#include <vector>

#include "ref/features.h"
#include "ref/scalar.h"
#include "ref/state.h"

namespace ff::ref {

struct ErrorBounds {
  double color = 0;     // per channel, absolute, vertex colours
  double position = 0;  // window x/y, pixels
  double depth = 0;     // window z
  double gradient = 0;  // largest colour change per pixel along a drawn primitive (for the pixel layer)
  double clipW = 0;     // clip w (feedback's 4th coordinate, the raster position's w), absolute
  std::string derivation;
  // Draws with a vertex whose colour is a tie (ref/vertex_bounds.h): their colours are not compared.
  std::vector<int> colorTieDraws;
  void merge(const ErrorBounds& o) {
    color = std::max(color, o.color);
    position = std::max(position, o.position);
    depth = std::max(depth, o.depth);
    gradient = std::max(gradient, o.gradient);
    clipW = std::max(clipW, o.clipW);
    if (derivation.find(o.derivation) == std::string::npos)
      derivation += (derivation.empty() ? "" : "; ") + o.derivation;
    for (int d : o.colorTieDraws)
      if (std::find(colorTieDraws.begin(), colorTieDraws.end(), d) == colorTieDraws.end()) colorTieDraws.push_back(d);
  }
};

namespace errmodel {
inline constexpr double kEps = 1e-5;             // §2.1.1 per operation
inline constexpr double kHalfLsb = 0.5 / 255.0;  // §2.14.9 conversion to an 8-bit channel
// Operation counts (multiplies + adds + divides + square roots) along each term's dependency chain;
// the lighting terms' counts are in ref/vertex_bounds.h.
// 4x4 modelview then projection, 24 each: the row (7) on entries that carry their construction and
// one stack multiply (17), as ref/vertex_bounds.h's kOpsMatrixProduct.
inline constexpr int kOpsTransform = 48;
// A clip-generated vertex's colour a + s·(b − a) (§2.14.8) with s = d_a/(d_a − d_b): 2 distances, the
// difference, the quotient, the lerp's subtract-multiply-add. Colours are clamped to [0,1] before
// clipping (§2.14.6), so |b − a| <= 1 and the term is absolute. Whether a draw clips is not known when
// its bounds are derived, so every colour bound carries it (+6e-5 = 0.015 LSB for float32 GL).
inline constexpr int kOpsClip = 6;

}  // namespace errmodel

// The part of every colour bound that does not depend on the vertex: the clip lerp and the conversion
// to 8 bits. A lit vertex adds its own lighting terms (ref/vertex_bounds.h, vertex_color_bound).
inline ErrorBounds color_floor_bounds(const Features& f) {
  using namespace errmodel;
  ErrorBounds b;
  b.color = kOpsClip * kEps + kHalfLsb;
  b.derivation = (f.bits & kLighting) ? "lighting[" + f.describe() +
                                            "]: per vertex, Σ_i att_i·spot_i·terms from the "
                                            "vertex's own d, P̂V·ŝ, n·VP̂, n·ĥ (§2.1.1) + clip lerp 6 ops·1e-5 + ½ LSB"
                                      : "unlit: clip lerp 6 ops·1e-5 + ½ LSB";
  return b;
}

// Window-coordinate bound for a vertex that clipping generates (§2.12, §2.14.8), |NDC| at most
// `ndcMagnitude`: its inputs are the clipped endpoints, so the magnitude bound of 51 ops (48 transform,
// divide and viewport 3) over the viewport's half extent holds as long as the interpolation parameter
// is well conditioned (M/D < 10, docs/error-model.md §2). Vertices inside the view volume get their
// own bound (vertex_window_bound).
inline ErrorBounds position_bounds(double ndcMagnitude, int viewportW, int viewportH, int subpixelBits) {
  using namespace errmodel;
  ErrorBounds b;
  double extent = 0.5 * std::max(viewportW, viewportH);
  b.position = (kOpsTransform + 3) * kEps * extent * (1 + ndcMagnitude) + std::ldexp(1.0, -subpixelBits);
  b.depth = (kOpsTransform + 3) * kEps * (1 + ndcMagnitude) + std::ldexp(1.0, -24);
  b.derivation = "clip-generated vertices: (48+3) ops·1e-5·(viewport/2)·(1+|ndc|) + 2^-subpixel";
  return b;
}

// The same bounds for an implementation whose every operation has relative error at most `opEps`
// instead of §2.1.1's 1e-5, and whose outputs are neither converted to 8 bits nor snapped: the bound
// of a reference tier against the oracle (opEps = kTierEpsMultiple · that tier's epsilon). Every term
// of the model is first order, k·ε·M, so removing the constant terms (½ LSB, 2^-subpixel, 2^-24 depth
// quantum) and scaling by opEps/1e-5 gives it exactly. The gradient is a property of the scene: kept.
inline constexpr double kTierEpsMultiple =
    4.0;  // docs/error-model.md §5: 2 for u = ε/2 per op, ×2 for second order and the magnitude estimates
inline ErrorBounds tier_bounds(const ErrorBounds& gl, double opEps, int subpixelBits) {
  using namespace errmodel;
  const double k = opEps / kEps;
  ErrorBounds b;
  b.color = std::max(0.0, gl.color - kHalfLsb) * k;
  b.position = std::max(0.0, gl.position - std::ldexp(1.0, -subpixelBits)) * k;
  b.depth = std::max(0.0, gl.depth - std::ldexp(1.0, -24)) * k;
  b.gradient = gl.gradient;
  b.clipW = gl.clipW * k;
  b.colorTieDraws = gl.colorTieDraws;
  b.derivation = "tier: (" + gl.derivation + ") with 1e-5 -> " + std::to_string(opEps) + ", no conversion, no snapping";
  return b;
}

}  // namespace ff::ref
