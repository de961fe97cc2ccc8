// Surface normals, as the seed lecture ("Computing Surface Normals") teaches them:
//   face normals by cross product (flat shading), vertex normals by averaging the face normals of
//   the faces that share a vertex (Gouraud shading), and normals of algebraic surfaces f(x,y,z) = 0
//   by the gradient (df/dx, df/dy, df/dz), normalized.
// These feed glNormal (§2.7: the current normal is whatever the application sends; GL does not
// compute normals); @mesh uses them to generate scenes. Maths through Traits<S> (ref/vecmath.h).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "ref/vecmath.h"

namespace ff::ref {

using Triangle = std::array<std::uint32_t, 3>;  // indices into a position list, CCW seen from outside

// Unnormalized face normal (b-a) x (c-a): its length is twice the triangle's area, and it points to
// the side from which a, b, c run counter-clockwise (right-hand rule).
template <class S>
Vec3<S> face_cross(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) {
  return cross<S>(b - a, c - a);
}

// Unit face normal n = (b-a) x (c-a) / |(b-a) x (c-a)|. A degenerate (zero-area) triangle gives the
// zero vector (normalize keeps zero), so it adds nothing to a vertex average.
template <class S>
Vec3<S> face_normal(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) {
  return normalize<S>(face_cross<S>(a, b, c));
}

// Per-vertex normals n_v = normalize(sum of the unit face normals of the triangles using v), the
// lecture's formula (each face counts once, whatever its area). A vertex no triangle uses, or whose
// face normals cancel, gets the zero vector. Indices must be < positions.size().
template <class S>
std::vector<Vec3<S>> average_vertex_normals(const std::vector<Vec3<S>>& positions,
                                            const std::vector<Triangle>& triangles) {
  std::vector<Vec3<S>> sum(positions.size(), Vec3<S>(S(0), S(0), S(0)));
  for (const Triangle& t : triangles) {
    const Vec3<S> n = face_normal<S>(positions[t[0]], positions[t[1]], positions[t[2]]);
    for (std::uint32_t i : t) sum[i] = sum[i] + n;
  }
  for (Vec3<S>& n : sum) n = normalize<S>(n);
  return sum;
}

// --- Algebraic surfaces: f and its analytic gradient (outward where f > 0 outside) ---

// Sphere of radius r at the origin: f = x^2 + y^2 + z^2 - r^2, grad f = 2 (x, y, z).
template <class S>
S sphere_f(const Vec3<S>& p, const S& r) {
  return dot<S>(p, p) - r * r;
}
template <class S>
Vec3<S> sphere_gradient(const Vec3<S>& p) {
  return p * S(2);
}

// Axis-aligned ellipsoid with semi-axes a, b, c: f = x^2/a^2 + y^2/b^2 + z^2/c^2 - 1,
// grad f = (2x/a^2, 2y/b^2, 2z/c^2).
template <class S>
S ellipsoid_f(const Vec3<S>& p, const S& a, const S& b, const S& c) {
  return p.x * p.x / (a * a) + p.y * p.y / (b * b) + p.z * p.z / (c * c) - S(1);
}
template <class S>
Vec3<S> ellipsoid_gradient(const Vec3<S>& p, const S& a, const S& b, const S& c) {
  return Vec3<S>(S(2) * p.x / (a * a), S(2) * p.y / (b * b), S(2) * p.z / (c * c));
}

// Torus around the z axis, ring radius R, tube radius r:
//   f = (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2)
//   grad f = (4x q - 8R^2 x, 4y q - 8R^2 y, 4z q) with q = x^2 + y^2 + z^2 + R^2 - r^2.
// The gradient vanishes only off the surface (on the z axis at q = 2R^2 and on the ring circle).
template <class S>
S torus_q(const Vec3<S>& p, const S& R, const S& r) {
  return dot<S>(p, p) + R * R - r * r;
}
template <class S>
S torus_f(const Vec3<S>& p, const S& R, const S& r) {
  const S q = torus_q<S>(p, R, r);
  return q * q - S(4) * R * R * (p.x * p.x + p.y * p.y);
}
template <class S>
Vec3<S> torus_gradient(const Vec3<S>& p, const S& R, const S& r) {
  const S q = torus_q<S>(p, R, r), k = S(8) * R * R;
  return Vec3<S>(S(4) * p.x * q - k * p.x, S(4) * p.y * q - k * p.y, S(4) * p.z * q);
}

// The unit normal of an algebraic surface at p: grad f / |grad f| (zero where the gradient is zero).
template <class S>
Vec3<S> gradient_normal(const Vec3<S>& gradient) {
  return normalize<S>(gradient);
}

}  // namespace ff::ref
