// Geometric helpers over GLM containers, routed through Traits<S> so every tier (float … MPFR)
// uses its own sqrt. GLM supplies the containers, products, transpose and inverse.
#pragma once
#include "ref/scalar.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
S dot(const Vec4<S>& a, const Vec4<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return Vec3<S>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
template <class S>
S length(const Vec3<S>& v) {
  return Traits<S>::sqrt(dot(v, v));
}

// v/|v|. A zero vector stays zero (the spec leaves it undefined; zero keeps every later term finite).
// Scales by the largest component first so |v| from 1e-30 to 1e30 neither underflows nor overflows.
template <class S>
Vec3<S> normalize(const Vec3<S>& v) {
  S m = Traits<S>::abs(v.x);
  if (Traits<S>::abs(v.y) > m) m = Traits<S>::abs(v.y);
  if (Traits<S>::abs(v.z) > m) m = Traits<S>::abs(v.z);
  if (m == S(0) || !Traits<S>::isfinite(m)) return m == S(0) ? v : Vec3<S>(S(0), S(0), S(0));
  Vec3<S> s = v / m;
  return s / Traits<S>::sqrt(dot(s, s));
}

template <class S>
Vec3<S> xyz(const Vec4<S>& v) {
  return Vec3<S>(v.x, v.y, v.z);
}

// Converts a float-array input (what GL stored) into the tier exactly.
template <class S>
Vec4<S> vec4_from(const float* f) {
  return Vec4<S>(S(f[0]), S(f[1]), S(f[2]), S(f[3]));
}

}  // namespace ff::ref
