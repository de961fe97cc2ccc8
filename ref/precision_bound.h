// The loose precision bound: what GL 2.1 §2.1.1's "accurate to about 1 part in 10^5" per operation
// allows once the magnitudes a draw actually involves are counted, beside the tight bound of
// ref/error_model.h (docs/error-model.md, "The loose bound").
//
// The tight bound charges k·ε relative error against the magnitude of the *result* (|ndc| ≤ 1 for a
// clipped vertex, unit vectors for lighting). An implementation that works on the inputs as they are
// may lose k·ε of the *operands* instead: a clipped vertex computed as P_in + t·(P_out − P_in) carries
// k·ε·|P_out| of clip-space error, and a light vector P − V carries ε·(|P| + |V|) against a length of
// |P − V|. A result beyond the tight bound but within the loose one is QUALITY-WARNING (below what a
// careful float implementation achieves, within the spec's wording); beyond the loose one it is FAIL.
// Both bounds are inclusive; a NaN magnitude leaves the loose bound equal to the tight one.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include "ref/error_model.h"

namespace ff::ref {

// The magnitudes one scene's draws involve, gathered by the reference machine (ref/machine.h).
struct Magnitudes {
  double clip = 0;    // largest |x|,|y|,|z| / w of a vertex before clipping (w > 0), unclamped
  double eye = 1;     // largest (|P| + |V|) / |P − V| over lit vertices V and positional lights P (≥ 1)
  double extent = 0;  // half the largest viewport side, pixels
  int subpixelBits = 8;
  void merge(const Magnitudes& o) {
    if (std::isfinite(o.clip)) clip = std::max(clip, o.clip);
    if (std::isfinite(o.eye)) eye = std::max(eye, o.eye);
    extent = std::max(extent, o.extent);
    subpixelBits = std::min(subpixelBits, o.subpixelBits);
  }
};

struct LooseBounds {
  double color = 0, position = 0, depth = 0;
  std::string derivation;
};

// Operations along a clipped vertex's chain: the transform (14), the perspective division and
// viewport (3), and the clip interpolation (kOpsClip = 6: two distances, their difference, the
// quotient, the lerp), every one charged against the largest operand magnitude M = `clip`.
inline constexpr int kOpsLoosePosition = errmodel::kOpsTransform + 3 + errmodel::kOpsClip;

inline LooseBounds loose_bounds(const ErrorBounds& tight, const Magnitudes& m) {
  using namespace errmodel;
  LooseBounds b;
  const double mag = std::isfinite(m.clip) ? m.clip : 0;
  // §2.1.1 per operation, §2.11.1 (divide, viewport), §2.12 (clip): window x/y and z.
  b.position =
      std::max(tight.position, kOpsLoosePosition * kEps * m.extent * (1 + mag) + std::ldexp(1.0, -m.subpixelBits));
  b.depth = std::max(tight.depth, kOpsLoosePosition * kEps * (1 + mag) + std::ldexp(1.0, -24));
  // §2.14.1: the lighting terms scale with the light vector's conditioning (|P| + |V|) / |P − V|.
  const double eye = std::isfinite(m.eye) ? std::max(1.0, m.eye) : 1.0;
  b.color = tight.color + std::max(0.0, tight.color - kHalfLsb) * (eye - 1);
  b.derivation = "loose: (14+3+6) ops·1e-5·(viewport/2)·(1+|clip|/w = " + std::to_string(mag) +
                 ") + 2^-subpixel; colour × eye conditioning " + std::to_string(eye);
  return b;
}

}  // namespace ff::ref
