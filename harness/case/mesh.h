// @mesh generators: tessellate an algebraic surface into triangles and expand it into ordinary
// calls (Begin TRIANGLES; per vertex Normal + Vertex; End), so contexts never see a directive.
// Positions are computed in double and rounded to binary32 (what GL receives); every normal is
// computed from those rounded positions, in double, then rounded to binary32.
#pragma once
#include <cstdint>
#include <vector>

#include "harness/case/scene.h"
#include "ref/normals.h"

namespace ff {

enum class MeshKind : std::uint8_t { Sphere, Ellipsoid, Torus, Implicit };
enum class MeshNormals : std::uint8_t { Face, Average, Gradient };

struct MeshSpec {
  MeshKind kind = MeshKind::Sphere;
  MeshKind surface = MeshKind::Sphere;  // implicit only: which f(x,y,z) = 0 it polygonizes
  MeshNormals normals = MeshNormals::Gradient;
  int slices = 16, stacks = 8;          // sphere/ellipsoid: longitude x latitude; torus: ring x tube
  int grid = 16;                        // implicit: grid cells per axis over the bounding box
  double radius = 1;                    // sphere
  double a = 1, b = 1, c = 1;           // ellipsoid semi-axes along x, y, z
  double R = 1, r = 0.25;               // torus (axis z): ring radius, tube radius
};

// An indexed triangle mesh, CCW seen from outside. Positions hold binary32 values.
struct TriMesh {
  std::vector<ref::Vec3<double>> positions;
  std::vector<ref::Triangle> triangles;
};

// The surface as triangles. Sphere/ellipsoid: a latitude-longitude grid with one vertex per pole;
// torus: a slices x stacks grid; implicit: marching tetrahedra on a grid^3 lattice, vertices found by
// bisection along lattice edges and shared between the cells that meet at an edge.
TriMesh tessellate(const MeshSpec& spec);

// f(p) and grad f(p) of the spec's algebraic surface (implicit: of spec.surface).
double surface_f(const MeshSpec& spec, const ref::Vec3<double>& p);
ref::Vec3<double> surface_gradient(const MeshSpec& spec, const ref::Vec3<double>& p);

// The calls @mesh expands to; each carries the directive's line and column.
std::vector<Call> mesh_calls(const MeshSpec& spec, int line, int column);

}  // namespace ff
