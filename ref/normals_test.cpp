// ref/normals.h: face normals, averaged vertex normals, gradients of algebraic surfaces.
// Every expected value is a hand calculation, written next to the check.
#include "ref/normals.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ff::ref {
namespace {

using V = Vec3<double>;

void expect_vec_near(const V& got, const V& want, double tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

// A CCW triangle in the xy plane seen from +z: (1,0,0) x (0,1,0) = (0,0,1).
TEST(FaceNormal, CounterClockwiseSeenFromPlusZPointsToPlusZ) {
  expect_vec_near(face_normal<double>(V(0, 0, 0), V(1, 0, 0), V(0, 1, 0)), V(0, 0, 1), 0);
}

// Swapping two vertices makes the triangle clockwise from +z: (0,1,0) x (1,0,0) = (0,0,-1).
TEST(FaceNormal, ClockwiseGivesTheOppositeNormal) {
  expect_vec_near(face_normal<double>(V(0, 0, 0), V(0, 1, 0), V(1, 0, 0)), V(0, 0, -1), 0);
}

// (b-a) x (c-a) for a=(0,0,0), b=(2,0,0), c=(0,3,0) is (0,0,6): twice the area 3.
TEST(FaceCross, LengthIsTwiceTheArea) {
  expect_vec_near(face_cross<double>(V(0, 0, 0), V(2, 0, 0), V(0, 3, 0)), V(0, 0, 6), 0);
}

// A tilted triangle: a=(1,0,0), b=(0,1,0), c=(0,0,1). (b-a)=(-1,1,0), (c-a)=(-1,0,1);
// cross = (1*1-0*0, 0*(-1)-(-1)*1, (-1)*0-1*(-1)) = (1,1,1) -> (1,1,1)/sqrt(3).
TEST(FaceNormal, TiltedTriangle) {
  const double k = 1 / std::sqrt(3.0);
  expect_vec_near(face_normal<double>(V(1, 0, 0), V(0, 1, 0), V(0, 0, 1)), V(k, k, k), 1e-15);
}

// Collinear points have no normal: the cross product is zero and normalize keeps zero.
TEST(FaceNormal, DegenerateTriangleIsZero) {
  expect_vec_near(face_normal<double>(V(0, 0, 0), V(1, 1, 1), V(2, 2, 2)), V(0, 0, 0), 0);
}

// The unit cube, triangulated so each face's diagonal joins its two even-parity corners
// (x+y+z even). Each corner then touches its three faces equally often, so the average of
// the face normals (+-1,0,0), (0,+-1,0), (0,0,+-1) at corner (1,1,1) is (1,1,1)/sqrt(3) by hand.
std::vector<V> cube_positions() {
  std::vector<V> p;
  for (int i = 0; i < 8; ++i) p.push_back(V(i & 1, (i >> 1) & 1, (i >> 2) & 1));  // index = x + 2y + 4z
  return p;
}
std::vector<Triangle> cube_triangles_even_diagonals() {
  // Each face as a CCW quad (seen from outside) starting at an even corner: q0 q1 q2 q3 with q0, q2 even.
  const std::uint32_t quads[6][4] = {
      {0, 2, 3, 1},  // z=0, normal -z: 0(000) 2(010) 3(110) 1(100)
      {6, 4, 5, 7},  // z=1, normal +z: 6(011) 4(001) 5(101) 7(111)
      {0, 4, 6, 2},  // x=0, normal -x: 0(000) 4(001) 6(011) 2(010)
      {3, 7, 5, 1},  // x=1, normal +x: 3(110) 7(111) 5(101) 1(100)
      {0, 1, 5, 4},  // y=0, normal -y: 0(000) 1(100) 5(101) 4(001)
      {3, 2, 6, 7},  // y=1, normal +y: 3(110) 2(010) 6(011) 7(111)
  };
  std::vector<Triangle> t;
  for (const auto& q : quads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

TEST(AverageVertexNormals, CubeCornersPointAlongTheDiagonals) {
  const auto p = cube_positions();
  const auto n = average_vertex_normals<double>(p, cube_triangles_even_diagonals());
  const double k = 1 / std::sqrt(3.0);
  for (std::size_t i = 0; i < 8; ++i) {
    // Hand calc: corner (x,y,z) has outward directions (2x-1, 2y-1, 2z-1), each face counted equally.
    const V want((2 * p[i].x - 1) * k, (2 * p[i].y - 1) * k, (2 * p[i].z - 1) * k);
    SCOPED_TRACE(i);
    expect_vec_near(n[i], want, 1e-15);
  }
}

// The faces are oriented outward, which the average relies on: check the 12 face normals.
TEST(AverageVertexNormals, CubeFacesAreOutward) {
  const auto p = cube_positions();
  for (const Triangle& t : cube_triangles_even_diagonals()) {
    const V n = face_normal<double>(p[t[0]], p[t[1]], p[t[2]]);
    const V centroid = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
    EXPECT_GT(dot<double>(n, centroid - V(0.5, 0.5, 0.5)), 0);
  }
}

// The lecture's formula sums unit face normals once per triangle, so a corner in two triangles of
// one face and one of each other face leans to that face. Corner at the origin with faces -x (two
// triangles), -y, -z (one each): sum = (-2,-1,-1), normalized = (-2,-1,-1)/sqrt(6).
TEST(AverageVertexNormals, CountsEachTriangleOnce) {
  const std::vector<V> p = {V(0, 0, 0), V(0, 1, 0), V(0, 1, 1), V(0, 0, 1), V(1, 0, 0)};
  const std::vector<Triangle> t = {
      {0, 2, 1},
      {0, 3, 2},  // x=0 plane, seen from -x CCW: normal (-1,0,0) twice
      {0, 4, 3},  // y=0 plane: (1,0,0)x(0,0,1) = (0,-1,0)
      {0, 1, 4},  // z=0 plane: (0,1,0)x(1,0,0) = (0,0,-1)
  };
  const auto n = average_vertex_normals<double>(p, t);
  const double k = 1 / std::sqrt(6.0);
  expect_vec_near(n[0], V(-2 * k, -k, -k), 1e-15);
}

TEST(AverageVertexNormals, UnusedVertexIsZero) {
  const std::vector<V> p = {V(0, 0, 0), V(1, 0, 0), V(0, 1, 0), V(5, 5, 5)};
  const auto n = average_vertex_normals<double>(p, {{0, 1, 2}});
  expect_vec_near(n[3], V(0, 0, 0), 0);
  expect_vec_near(n[0], V(0, 0, 1), 0);
}

// Sphere: grad(x^2+y^2+z^2-r^2) = 2p, so the unit normal is p/r on the surface.
// p = (3,0,4) on r = 5: normal (0.6, 0, 0.8).
TEST(SphereGradient, NormalIsPositionOverRadius) {
  const V p(3, 0, 4);
  EXPECT_EQ(sphere_f<double>(p, 5), 0);  // 9 + 16 - 25
  expect_vec_near(sphere_gradient<double>(p), V(6, 0, 8), 0);
  expect_vec_near(gradient_normal<double>(sphere_gradient<double>(p)), p / 5.0, 1e-16);
}

// Ellipsoid a=2, b=3, c=1 at p = (sqrt2, 3/sqrt2, 0): f = 2/4 + 4.5/9 - 1 = 0.
// grad = (2 sqrt2/4, 2 (3/sqrt2)/9, 0) = (sqrt2/2, sqrt2/3, 0) ~ (3, 2, 0) -> (3,2,0)/sqrt(13).
TEST(EllipsoidGradient, HandComputedPoint) {
  const double s2 = std::sqrt(2.0);
  const V p(s2, 3 / s2, 0);
  EXPECT_NEAR(ellipsoid_f<double>(p, 2, 3, 1), 0, 1e-15);
  const double k = 1 / std::sqrt(13.0);
  expect_vec_near(gradient_normal<double>(ellipsoid_gradient<double>(p, 2, 3, 1)), V(3 * k, 2 * k, 0), 1e-15);
}

// Ellipsoid on its axes: the normal is the axis. (0,0,c) with c=0.5: grad (0,0,2*0.5/0.25) = (0,0,4).
TEST(EllipsoidGradient, PolesPointAlongTheAxes) {
  expect_vec_near(ellipsoid_gradient<double>(V(0, 0, 0.5), 2, 3, 0.5), V(0, 0, 4), 0);
  expect_vec_near(gradient_normal<double>(ellipsoid_gradient<double>(V(-2, 0, 0), 2, 3, 0.5)), V(-1, 0, 0), 0);
}

// Torus R=2, r=1 (axis z). Outer equator (3,0,0): q = 9+4-1 = 12, grad x = 4*3*12 - 32*3 = 48 -> +x.
// Inner equator (1,0,0): q = 1+4-1 = 4, grad x = 16 - 32 = -16 -> -x (towards the axis: out of the tube).
// Top (2,0,1): q = 4+1+4-1 = 8, grad = (64-64, 0, 32) -> +z.
TEST(TorusGradient, HandComputedPoints) {
  expect_vec_near(torus_gradient<double>(V(3, 0, 0), 2, 1), V(48, 0, 0), 0);
  expect_vec_near(torus_gradient<double>(V(1, 0, 0), 2, 1), V(-16, 0, 0), 0);
  expect_vec_near(torus_gradient<double>(V(2, 0, 1), 2, 1), V(0, 0, 32), 0);
  EXPECT_EQ(torus_f<double>(V(3, 0, 0), 2, 1), 0);  // 144 - 16*9
  EXPECT_EQ(torus_f<double>(V(2, 0, 1), 2, 1), 0);  // 64 - 16*4
}

// At tube angle 45 degrees the normal is the direction from the tube's centre circle:
// p = (2 + 1/sqrt2, 0, 1/sqrt2) -> (1/sqrt2, 0, 1/sqrt2). Rotated about z by 90 degrees likewise.
TEST(TorusGradient, NormalPointsAwayFromTheTubeCentre) {
  const double h = 1 / std::sqrt(2.0);
  expect_vec_near(gradient_normal<double>(torus_gradient<double>(V(2 + h, 0, h), 2, 1)), V(h, 0, h), 1e-15);
  expect_vec_near(gradient_normal<double>(torus_gradient<double>(V(0, 2 + h, -h), 2, 1)), V(0, h, -h), 1e-15);
}

// The same hand results in every tier (GLM containers of each scalar, maths through Traits).
template <class S>
class NormalsTier : public ::testing::Test {};
using Tiers = ::testing::Types<float, double, long double, Quad, Mpfr>;
TYPED_TEST_SUITE(NormalsTier, Tiers);

TYPED_TEST(NormalsTier, FaceNormalAndSphereGradient) {
  using S = TypeParam;
  using W = Vec3<S>;
  const W n = face_normal<S>(W(S(0), S(0), S(0)), W(S(1), S(0), S(0)), W(S(0), S(1), S(0)));
  EXPECT_EQ(Traits<S>::to_double(n.z), 1.0);  // (1,0,0)x(0,1,0) = (0,0,1), exact
  const W g = gradient_normal<S>(sphere_gradient<S>(W(S(3), S(0), S(4))));
  // 0.6 and 0.8 are not exact in binary; the tier's rounding is well under 1e-7.
  EXPECT_NEAR(Traits<S>::to_double(g.x), 0.6, 1e-7);
  EXPECT_NEAR(Traits<S>::to_double(g.z), 0.8, 1e-7);
}

}  // namespace
}  // namespace ff::ref
