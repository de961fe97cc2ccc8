// @mesh generators: geometry, orientation and normals of the generated triangles.
// Expected values are hand calculations (stated at each check) or geometric facts of the surface.
#include "harness/case/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace ff {
namespace {

using V = ref::Vec3<double>;

struct Corner {
  V normal, position;
};

// The (Normal, Vertex) pairs between Begin TRIANGLES and End.
std::vector<Corner> corners(const std::vector<Call>& calls) {
  EXPECT_GE(calls.size(), 2u);
  EXPECT_EQ(calls.front().op, Op::Begin);
  EXPECT_EQ(calls.front().e, std::vector<gl::Enum>{gl::TRIANGLES});
  EXPECT_EQ(calls.back().op, Op::End);
  std::vector<Corner> out;
  for (std::size_t i = 1; i + 1 < calls.size(); i += 2) {
    EXPECT_EQ(calls[i].op, Op::Normal);
    EXPECT_EQ(calls[i + 1].op, Op::Vertex);
    const auto& n = calls[i].v;
    const auto& p = calls[i + 1].v;
    out.push_back({V(n[0], n[1], n[2]), V(p[0], p[1], p[2])});
  }
  EXPECT_EQ(out.size() % 3, 0u);
  return out;
}

double len(const V& v) { return std::sqrt(ref::dot<double>(v, v)); }

MeshSpec sphere(double radius, int slices, int stacks, MeshNormals n) {
  MeshSpec s;
  s.kind = MeshKind::Sphere;
  s.radius = radius, s.slices = slices, s.stacks = stacks, s.normals = n;
  return s;
}

// Hand calc: for f = |p|^2 - r^2, grad f = 2p, so the gradient normal at a surface point is p/r.
// Vertices are binary32-rounded (|p| = r within 2^-24 relative), normals rounded too: 1e-6.
TEST(Mesh, SphereGradientNormalIsPositionOverRadius) {
  const auto c = corners(mesh_calls(sphere(2.0, 12, 6, MeshNormals::Gradient), 1, 1));
  ASSERT_FALSE(c.empty());
  for (const Corner& k : c) {
    EXPECT_NEAR(len(k.position), 2.0, 1e-6);
    EXPECT_NEAR(k.normal.x, k.position.x / 2.0, 1e-6);
    EXPECT_NEAR(k.normal.y, k.position.y / 2.0, 1e-6);
    EXPECT_NEAR(k.normal.z, k.position.z / 2.0, 1e-6);
  }
}

// Hand count: a latitude-longitude sphere with S slices and T stacks has S triangles per pole cap
// and 2S per inner band (T-2 bands): 2S(T-1) triangles. S=12, T=6: 120 triangles, 360 corners.
TEST(Mesh, SphereTriangleCount) {
  EXPECT_EQ(tessellate(sphere(1, 12, 6, MeshNormals::Face)).triangles.size(), 120u);
  EXPECT_EQ(mesh_calls(sphere(1, 12, 6, MeshNormals::Face), 1, 1).size(), 1u + 360u * 2 + 1u);
}

// CCW seen from outside: the cross-product normal of every triangle points away from the centre.
TEST(Mesh, SphereFacesAreCounterClockwiseFromOutside) {
  const TriMesh m = tessellate(sphere(1, 9, 5, MeshNormals::Face));
  for (const ref::Triangle& t : m.triangles) {
    const V n = ref::face_cross<double>(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
    const V centroid = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
    EXPECT_GT(ref::dot<double>(n, centroid), 0);
  }
}

// normals=face: the three corners of a triangle carry the same, unit, cross-product normal.
TEST(Mesh, FaceNormalsAreFlatPerTriangle) {
  const auto c = corners(mesh_calls(sphere(1, 8, 4, MeshNormals::Face), 1, 1));
  for (std::size_t i = 0; i < c.size(); i += 3) {
    const V n = ref::face_normal<double>(c[i].position, c[i + 1].position, c[i + 2].position);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(c[i + k].normal.x, n.x, 1e-7);
      EXPECT_NEAR(c[i + k].normal.y, n.y, 1e-7);
      EXPECT_NEAR(c[i + k].normal.z, n.z, 1e-7);
    }
    EXPECT_NEAR(len(c[i].normal), 1.0, 1e-6);
  }
}

// normals=average at the north pole: the cap's S face normals are symmetric about z, so their sum
// is along +z (hand: the x and y parts cancel over a full turn). Symmetry holds to float rounding.
TEST(Mesh, AverageNormalAtThePoleIsTheAxis) {
  const auto c = corners(mesh_calls(sphere(1, 8, 4, MeshNormals::Average), 1, 1));
  int poles = 0;
  for (const Corner& k : c)
    if (k.position == V(0, 0, 1)) {
      ++poles;
      EXPECT_NEAR(k.normal.x, 0, 1e-6);
      EXPECT_NEAR(k.normal.y, 0, 1e-6);
      EXPECT_NEAR(k.normal.z, 1, 1e-6);
    }
  EXPECT_EQ(poles, 8);  // the pole is a corner of each of the 8 cap triangles
}

// Averaged normals of a fine sphere approach the radial direction (within the facet angle).
TEST(Mesh, AverageNormalsAreNearlyRadial) {
  const auto c = corners(mesh_calls(sphere(3, 32, 16, MeshNormals::Average), 1, 1));
  for (const Corner& k : c) EXPECT_GT(ref::dot<double>(k.normal, k.position / len(k.position)), 0.99);
}

// Every edge of a closed mesh is shared by exactly two triangles, once in each direction
// (consistent orientation). Fails on cracks, seams that do not wrap, or a flipped triangle.
void expect_closed_and_oriented(const TriMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const ref::Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "->" << edge.second;
  }
}

TEST(Mesh, SphereAndTorusAreClosedAndConsistentlyOriented) {
  expect_closed_and_oriented(tessellate(sphere(1, 7, 5, MeshNormals::Face)));
  MeshSpec t;
  t.kind = MeshKind::Torus, t.R = 1, t.r = 0.25, t.slices = 10, t.stacks = 6;
  expect_closed_and_oriented(tessellate(t));
}

// Torus, hand geometry: the outward normal at p is the direction from the nearest point of the
// tube's centre circle, c = R (x, y, 0)/|(x, y)|. Gradient normals equal it; face normals point out.
TEST(Mesh, TorusNormalsPointOutOfTheTube) {
  MeshSpec t;
  t.kind = MeshKind::Torus, t.R = 2, t.r = 0.5, t.slices = 16, t.stacks = 8, t.normals = MeshNormals::Gradient;
  const auto c = corners(mesh_calls(t, 1, 1));
  EXPECT_EQ(c.size(), 2u * 16 * 8 * 3);  // hand count: 2 triangles per grid cell
  for (const Corner& k : c) {
    const double rho = std::hypot(k.position.x, k.position.y);
    const V centre(2 * k.position.x / rho, 2 * k.position.y / rho, 0);
    const V out = (k.position - centre) / len(k.position - centre);
    EXPECT_NEAR(ref::dot<double>(k.normal, out), 1.0, 1e-6);
  }
  const TriMesh m = tessellate(t);
  for (const ref::Triangle& tri : m.triangles) {
    const V cen = (m.positions[tri[0]] + m.positions[tri[1]] + m.positions[tri[2]]) / 3.0;
    const double rho = std::hypot(cen.x, cen.y);
    const V tube(2 * cen.x / rho, 2 * cen.y / rho, 0);
    EXPECT_GT(ref::dot<double>(ref::face_cross<double>(m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]]),
                               cen - tube),
              0);
  }
}

// Ellipsoid a=2, b=1, c=0.5: vertices satisfy x^2/4 + y^2 + z^2/0.25 = 1 (to float rounding), and
// the gradient normal is parallel to (x/a^2, y/b^2, z/c^2) (hand: grad f / 2).
TEST(Mesh, EllipsoidVerticesOnSurfaceAndGradientNormals) {
  MeshSpec e;
  e.kind = MeshKind::Ellipsoid, e.a = 2, e.b = 1, e.c = 0.5, e.slices = 10, e.stacks = 5;
  for (const Corner& k : corners(mesh_calls(e, 1, 1))) {
    const V p = k.position;
    EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y + p.z * p.z / 0.25, 1.0, 1e-6);
    const V g(p.x / 4, p.y / 1, p.z / 0.25);
    EXPECT_NEAR(ref::dot<double>(k.normal, g / len(g)), 1.0, 1e-6);
  }
}

// Implicit (marching tetrahedra) sphere: closed, consistently oriented, outward, vertices on the
// surface (bisection to double precision, then binary32 rounding).
TEST(Mesh, ImplicitSphereIsClosedOutwardAndOnTheSurface) {
  MeshSpec s;
  s.kind = MeshKind::Implicit, s.surface = MeshKind::Sphere, s.radius = 1, s.grid = 8;
  const TriMesh m = tessellate(s);
  ASSERT_GT(m.triangles.size(), 50u);
  expect_closed_and_oriented(m);
  for (const V& p : m.positions) EXPECT_NEAR(len(p), 1.0, 1e-6);
  for (const ref::Triangle& t : m.triangles) {
    const V cen = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
    EXPECT_GT(ref::dot<double>(ref::face_cross<double>(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]), cen),
              0);
  }
}

TEST(Mesh, ImplicitTorusIsClosed) {
  MeshSpec s;
  s.kind = MeshKind::Implicit, s.surface = MeshKind::Torus, s.R = 1, s.r = 0.4, s.grid = 12;
  const TriMesh m = tessellate(s);
  ASSERT_GT(m.triangles.size(), 50u);
  expect_closed_and_oriented(m);
  for (const V& p : m.positions) EXPECT_NEAR(ref::torus_f<double>(p, 1, 0.4), 0, 1e-5);
}

// Every call carries the directive's line and column.
TEST(Mesh, CallsCarryTheDirectiveLocation) {
  for (const Call& c : mesh_calls(sphere(1, 3, 2, MeshNormals::Gradient), 7, 5)) {
    EXPECT_EQ(c.line, 7);
    EXPECT_EQ(c.column, 5);
  }
}

// mesh.h promises binary32 positions: the face and average normals are computed from exactly what GL
// will receive. (GCC 12.2's vectorizer once dropped this rounding for x and y at -O2; the normals then
// depended on the build type. ref/strict_fp_test.cpp has the minimal case.)
TEST(Mesh, PositionsAreBinary32Values) {
  auto is_binary32 = [](double d) {
    volatile float f = static_cast<float>(d);  // rounding through memory: the optimiser keeps it
    return static_cast<double>(f) == d;
  };
  MeshSpec sphere;
  sphere.slices = 12;
  sphere.stacks = 6;
  MeshSpec torus;
  torus.kind = MeshKind::Torus;
  MeshSpec implicit;
  implicit.kind = MeshKind::Implicit;
  implicit.grid = 8;
  for (const MeshSpec& spec : {sphere, torus, implicit}) {
    const TriMesh m = tessellate(spec);
    ASSERT_FALSE(m.positions.empty());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      const V& p = m.positions[i];
      EXPECT_TRUE(is_binary32(p.x) && is_binary32(p.y) && is_binary32(p.z))
          << "kind " << static_cast<int>(spec.kind) << " position " << i << ": " << p.x << " " << p.y << " " << p.z;
    }
  }
}

}  // namespace
}  // namespace ff
