// @mesh generators: tessellate an algebraic surface into triangles and expand it into ordinary
// calls (Begin TRIANGLES; per vertex Normal + Vertex; End), so contexts never see a directive.
// Positions are computed in double and rounded to binary32 (what GL receives); every normal is
// computed from those rounded positions, in double, then rounded to binary32.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "harness/case/error.h"
#include "harness/case/scene.h"
#include "ref/normals.h"

namespace ff {

enum class MeshKind : std::uint8_t { Sphere, Ellipsoid, Torus, Implicit };
enum class MeshNormals : std::uint8_t { Face, Average, Gradient };

struct MeshSpec {
  MeshKind kind = MeshKind::Sphere;
  MeshKind surface = MeshKind::Sphere;  // implicit only: which f(x,y,z) = 0 it polygonizes
  MeshNormals normals = MeshNormals::Gradient;
  int slices = 16, stacks = 8;  // sphere/ellipsoid: longitude x latitude; torus: ring x tube
  int grid = 16;                // implicit: grid cells per axis over the bounding box
  double radius = 1;            // sphere
  double a = 1, b = 1, c = 1;   // ellipsoid semi-axes along x, y, z
  double R = 1, r = 0.25;       // torus (axis z): ring radius, tube radius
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

// ---- @mesh's vocabulary (docs/case-format.md), for the directive's parser ----

// "sphere" "ellipsoid" "torus" "implicit", in MeshKind order.
std::span<const std::string_view> mesh_kind_names();
// The keys a kind takes ("slices", "radius", ...), in documentation order.
std::vector<std::string_view> mesh_keys_of(MeshKind kind);
// Sets key=value (a key of spec.kind) on spec with its range check; a UserError at `at` (the value's
// column) when the value is out of range or of the wrong form.
void set_mesh_key(MeshSpec& spec, const std::string& key, const std::string& value, const SourceLoc& at);

// Triangles the spec makes at most (rounding may drop a degenerate one), counted before any work: sphere/ellipsoid
// 2*slices*(stacks-1) (two fans of `slices` at the poles, 2*slices per inner band), torus 2*slices*stacks; implicit:
// its lattice cells grid^3 bound the work instead (the result is counted after polygonizing), so -1.
long mesh_triangle_count(const MeshSpec& spec);

// The calls @mesh expands to; each carries the directive's line and column.
std::vector<Call> mesh_calls(const MeshSpec& spec, int line, int column);

}  // namespace ff
