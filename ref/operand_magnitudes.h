// The operands' magnitudes a draw involves, for the loose precision bound (ref/precision_bound.h):
// pure functions of one clip coordinate or one eye position and the lights.
#pragma once
#include <algorithm>
#include <cmath>

#include "ref/scalar.h"
#include "ref/state.h"

namespace ff::ref {

// The largest |x|, |y|, |z| over w of a clip coordinate: the operands of clipping, unclamped. 0 when
// w is not positive (such a vertex is clipped away whole or split, §2.12) or the ratio is not finite.
template <class S>
double clip_magnitude(const Vec4<S>& c) {
  const double w = Traits<S>::to_double(c.w);
  if (!(w > 0)) return 0;
  const double m = std::max({std::fabs(Traits<S>::to_double(c.x)), std::fabs(Traits<S>::to_double(c.y)),
                             std::fabs(Traits<S>::to_double(c.z))}) /
                   w;
  return std::isfinite(m) ? m : 0;
}

// (|P| + |V|) / |P − V| over the enabled positional lights: how much of the operands' rounding the
// light vector's direction may carry. 0 without such a light; a light at the vertex (|P − V| = 0) or a
// non-finite ratio adds nothing.
template <class S>
double eye_conditioning(const LightingState<S>& lighting, const Vec3<S>& v) {
  auto len = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); };
  const double vx = Traits<S>::to_double(v.x), vy = Traits<S>::to_double(v.y), vz = Traits<S>::to_double(v.z);
  double worst = 0;
  for (int i = 0; i < gl::kMaxLights; ++i) {
    const LightState<S>& l = lighting.lights[i];
    const double w = Traits<S>::to_double(l.position.w);
    if (!l.enabled || w == 0) continue;
    const double px = Traits<S>::to_double(l.position.x) / w, py = Traits<S>::to_double(l.position.y) / w,
                 pz = Traits<S>::to_double(l.position.z) / w;
    const double d = len(px - vx, py - vy, pz - vz);
    const double r = (len(px, py, pz) + len(vx, vy, vz)) / d;
    if (d > 0 && std::isfinite(r)) worst = std::max(worst, r);
  }
  return worst;
}

}  // namespace ff::ref
