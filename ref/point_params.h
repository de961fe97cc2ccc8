// Point parameters (GL 2.1 §3.3, from GL 1.4): the derived point size from the eye distance, clamped
// to [POINT_SIZE_MIN, POINT_SIZE_MAX]. The point fade (POINT_FADE_THRESHOLD_SIZE) is stored but, as
// §3.3 says, applies only "if multisampling is enabled"; the suite refuses MULTISAMPLE, so the
// derived size goes to rasterization as the point width unchanged (§3.3.1 then rounds it).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "ref/glenum.h"
#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

struct PointParams {
  double sizeMin = 0;                                        // POINT_SIZE_MIN, initially 0
  double sizeMax = std::numeric_limits<double>::infinity();  // POINT_SIZE_MAX: the implementation's largest
  double a = 1, b = 0, c = 0;                                // POINT_DISTANCE_ATTENUATION, initially (1, 0, 0)
  double fadeThreshold = 1;                                  // POINT_FADE_THRESHOLD_SIZE, initially 1
  bool attenuated() const { return !(a == 1 && b == 0 && c == 0); }
};

// §3.3 eq. 3.1: derived_size = clamp(size · sqrt(1 / (a + b·d + c·d²))) with d the eye-coordinate
// distance from the eye to the vertex; clamped to [min, max] (min wins if min > max, as clamp(x) =
// max(min, min(x, max)) reads). A non-positive or NaN denominator gives an infinite or NaN factor:
// the clamp takes an infinity to a bound; NaN stays NaN and rasterizes as size 1 (raster_point.h).
inline double derived_point_size(double size, double d, const PointParams& p) {
  const double denom = p.a + p.b * d + p.c * d * d;
  const double s = size * std::sqrt(1.0 / denom);
  if (std::isnan(s)) return s;
  return std::max(p.sizeMin, std::min(s, p.sizeMax));
}

// The eye distance of eye-space point (x, y, z, w): |(x, y, z) / w|. w = 0 (a point at infinity) gives
// an infinite distance.
inline double eye_distance(double x, double y, double z, double w) {
  return std::sqrt(x * x + y * y + z * z) / std::fabs(w);
}

// glPointParameterf(v): v holds one value, or three for POINT_DISTANCE_ATTENUATION.
inline void set_point_parameter(PointParams& p, gl::Enum pname, const float* v) {
  switch (pname) {
    case gl::POINT_SIZE_MIN: p.sizeMin = v[0]; break;
    case gl::POINT_SIZE_MAX: p.sizeMax = v[0]; break;
    case gl::POINT_FADE_THRESHOLD_SIZE: p.fadeThreshold = v[0]; break;
    case gl::POINT_DISTANCE_ATTENUATION: p.a = v[0], p.b = v[1], p.c = v[2]; break;
    default: break;
  }
}

// The size a point at eye position `eye` rasterizes with: the state's size itself while the
// parameters are GL's initial ones (the clamp to [0, max] changes nothing), else the derived size.
template <class S>
S point_size_at(const S& size, const Vec4<S>& eye, const PointParams& p) {
  if (!p.attenuated() && p.sizeMin == 0 && p.sizeMax == std::numeric_limits<double>::infinity()) return size;
  const double d = eye_distance(Traits<S>::to_double(eye.x), Traits<S>::to_double(eye.y), Traits<S>::to_double(eye.z),
                                Traits<S>::to_double(eye.w));
  return S(derived_point_size(Traits<S>::to_double(size), p.attenuated() ? d : 0.0, p));
}

}  // namespace ff::ref
