#include "harness/case/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "harness/case/lexer.h"
#include "harness/case/suggest.h"

namespace ff {
namespace {

using V3 = ref::Vec3<double>;

// What GL will receive: each coordinate rounded to binary32 (round to nearest).
V3 to_binary32(const V3& p) { return V3(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)); }

std::uint32_t add_vertex(TriMesh& m, const V3& p) {
  m.positions.push_back(to_binary32(p));
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

// Keeps a triangle unless rounding to binary32 made it degenerate (zero cross product).
void add_triangle(TriMesh& m, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  const V3 n = ref::face_cross<double>(m.positions[i], m.positions[j], m.positions[k]);
  if (n.x != 0 || n.y != 0 || n.z != 0) m.triangles.push_back({i, j, k});
}

// Latitude-longitude ellipsoid (a sphere when a = b = c): theta from the +z pole, phi about z.
// p = (a sin(theta) cos(phi), b sin(theta) sin(phi), c cos(theta)); one vertex per pole.
TriMesh tessellate_ellipsoid(const MeshSpec& s, double a, double b, double c) {
  TriMesh m;
  const double pi = std::numbers::pi;
  const std::uint32_t north = add_vertex(m, V3(0, 0, c));
  std::vector<std::uint32_t> ring0;  // first vertex of each inner ring
  for (int i = 1; i < s.stacks; ++i) {
    const double th = pi * i / s.stacks;
    ring0.push_back(static_cast<std::uint32_t>(m.positions.size()));
    for (int j = 0; j < s.slices; ++j) {
      const double ph = 2 * pi * j / s.slices;
      add_vertex(m, V3(a * std::sin(th) * std::cos(ph), b * std::sin(th) * std::sin(ph), c * std::cos(th)));
    }
  }
  const std::uint32_t south = add_vertex(m, V3(0, 0, -c));
  auto at = [&](int ring, int j) { return ring0[ring] + static_cast<std::uint32_t>(j % s.slices); };
  const int rings = s.stacks - 1;
  for (int j = 0; j < s.slices; ++j) {
    add_triangle(m, north, at(0, j), at(0, j + 1));  // CCW seen from +z
    for (int i = 0; i + 1 < rings; ++i) {            // band between ring i and i+1
      add_triangle(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      add_triangle(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
    add_triangle(m, south, at(rings - 1, j + 1), at(rings - 1, j));  // CCW seen from -z
  }
  return m;
}

// Torus about z: p = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), u over slices, v over stacks.
TriMesh tessellate_torus(const MeshSpec& s) {
  TriMesh m;
  const double pi = std::numbers::pi;
  for (int i = 0; i < s.slices; ++i)
    for (int j = 0; j < s.stacks; ++j) {
      const double u = 2 * pi * i / s.slices, v = 2 * pi * j / s.stacks;
      const double rho = s.R + s.r * std::cos(v);
      add_vertex(m, V3(rho * std::cos(u), rho * std::sin(u), s.r * std::sin(v)));
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % s.slices) * s.stacks + (j % s.stacks)); };
  for (int i = 0; i < s.slices; ++i)
    for (int j = 0; j < s.stacks; ++j) {  // du x dv points away from the tube's centre circle
      add_triangle(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      add_triangle(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// Half-extent of the surface's bounding box along each axis.
V3 surface_extent(const MeshSpec& s) {
  switch (s.surface) {
    case MeshKind::Ellipsoid: return V3(s.a, s.b, s.c);
    case MeshKind::Torus: return V3(s.R + s.r, s.R + s.r, s.r);
    default: return V3(s.radius, s.radius, s.radius);
  }
}

// Marching tetrahedra over the Freudenthal split of each lattice cube (six tetrahedra around the
// cube's main diagonal; neighbouring cubes share face diagonals, so the surface has no cracks).
class MarchingTets {
 public:
  explicit MarchingTets(const MeshSpec& s) : s_(s), n_(s.grid) {
    // A box slightly larger than the surface, scaled by an irrational-ish factor so that no lattice
    // point lands exactly on f = 0 for round radii.
    const V3 e = surface_extent(s) * 1.0837;
    lo_ = -e;
    step_ = (e * 2.0) / static_cast<double>(n_);
    f_.resize(static_cast<std::size_t>(n_ + 1) * (n_ + 1) * (n_ + 1));
    for (int i = 0; i <= n_; ++i)
      for (int j = 0; j <= n_; ++j)
        for (int k = 0; k <= n_; ++k) f_[id(i, j, k)] = surface_f(s_, point(id(i, j, k)));
  }

  TriMesh run() {
    static constexpr int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    static constexpr int tets[6][4] = {{0, 5, 1, 6}, {0, 1, 2, 6}, {0, 2, 3, 6},
                                       {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}};
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        for (int k = 0; k < n_; ++k)
          for (const auto& t : tets) {
            std::array<std::size_t, 4> v{};
            for (int q = 0; q < 4; ++q) v[q] = id(i + corner[t[q]][0], j + corner[t[q]][1], k + corner[t[q]][2]);
            tet(v);
          }
    return std::move(m_);
  }

 private:
  std::size_t id(int i, int j, int k) const { return (static_cast<std::size_t>(i) * (n_ + 1) + j) * (n_ + 1) + k; }
  V3 point(std::size_t id) const {
    const int k = static_cast<int>(id % (n_ + 1)), j = static_cast<int>(id / (n_ + 1) % (n_ + 1)),
              i = static_cast<int>(id / (n_ + 1) / (n_ + 1));
    return lo_ + V3(i * step_.x, j * step_.y, k * step_.z);
  }
  bool inside(std::size_t v) const { return f_[v] < 0; }

  // The vertex on lattice edge (u, w), one end inside and one outside: bisection to f = 0.
  std::uint32_t edge_vertex(std::size_t u, std::size_t w) {
    const auto key = std::minmax(u, w);
    if (auto it = edges_.find(key); it != edges_.end()) return it->second;
    V3 in = point(inside(u) ? u : w), out = point(inside(u) ? w : u);
    for (int it = 0; it < 60; ++it) {
      const V3 mid = (in + out) * 0.5;
      (surface_f(s_, mid) < 0 ? in : out) = mid;
    }
    const std::uint32_t idx = add_vertex(m_, (in + out) * 0.5);
    edges_.emplace(key, idx);
    return idx;
  }

  // Emits (p, q, r) turned so that its cross product agrees with the outward gradient.
  void oriented(std::uint32_t p, std::uint32_t q, std::uint32_t r) {
    const auto& P = m_.positions;
    const V3 centroid = (P[p] + P[q] + P[r]) / 3.0;
    const V3 n = ref::face_cross<double>(P[p], P[q], P[r]);
    if (ref::dot<double>(n, surface_gradient(s_, centroid)) < 0) std::swap(q, r);
    add_triangle(m_, p, q, r);
  }

  void tet(const std::array<std::size_t, 4>& v) {
    std::array<std::size_t, 4> in{}, out{};
    int ni = 0, no = 0;
    for (std::size_t x : v) (inside(x) ? in[ni++] : out[no++]) = x;
    if (ni == 1 || ni == 3) {  // one corner separated from the other three: one triangle
      const std::size_t lone = ni == 1 ? in[0] : out[0];
      const auto& rest = ni == 1 ? out : in;
      oriented(edge_vertex(lone, rest[0]), edge_vertex(lone, rest[1]), edge_vertex(lone, rest[2]));
    } else if (ni == 2) {  // two and two: a quad a-c, a-d, b-d, b-c split into two triangles
      const std::uint32_t ac = edge_vertex(in[0], out[0]), ad = edge_vertex(in[0], out[1]),
                          bd = edge_vertex(in[1], out[1]), bc = edge_vertex(in[1], out[0]);
      oriented(ac, ad, bd);
      oriented(ac, bd, bc);
    }
  }

  const MeshSpec& s_;
  int n_;
  V3 lo_, step_;
  std::vector<double> f_;
  std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> edges_;
  TriMesh m_;
};

std::vector<V3> vertex_normals(const MeshSpec& s, const TriMesh& m) {
  if (s.normals == MeshNormals::Average) return ref::average_vertex_normals<double>(m.positions, m.triangles);
  std::vector<V3> n;
  n.reserve(m.positions.size());
  for (const V3& p : m.positions) n.push_back(ref::gradient_normal<double>(surface_gradient(s, p)));
  return n;
}

Call make_call(Op op, std::vector<float> v, int line, int column, std::vector<gl::Enum> e = {}) {
  Call c;
  c.op = op;
  c.e = std::move(e);
  c.v = std::move(v);
  c.line = line;
  c.column = column;
  complete_call(c);
  return c;
}

std::vector<float> floats(const V3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
}

}  // namespace

double surface_f(const MeshSpec& s, const ref::Vec3<double>& p) {
  const MeshKind k = s.kind == MeshKind::Implicit ? s.surface : s.kind;
  switch (k) {
    case MeshKind::Ellipsoid: return ref::ellipsoid_f<double>(p, s.a, s.b, s.c);
    case MeshKind::Torus: return ref::torus_f<double>(p, s.R, s.r);
    default: return ref::sphere_f<double>(p, s.radius);
  }
}

ref::Vec3<double> surface_gradient(const MeshSpec& s, const ref::Vec3<double>& p) {
  const MeshKind k = s.kind == MeshKind::Implicit ? s.surface : s.kind;
  switch (k) {
    case MeshKind::Ellipsoid: return ref::ellipsoid_gradient<double>(p, s.a, s.b, s.c);
    case MeshKind::Torus: return ref::torus_gradient<double>(p, s.R, s.r);
    default: return ref::sphere_gradient<double>(p);
  }
}

TriMesh tessellate(const MeshSpec& s) {
  switch (s.kind) {
    case MeshKind::Sphere: return tessellate_ellipsoid(s, s.radius, s.radius, s.radius);
    case MeshKind::Ellipsoid: return tessellate_ellipsoid(s, s.a, s.b, s.c);
    case MeshKind::Torus: return tessellate_torus(s);
    case MeshKind::Implicit: return MarchingTets(s).run();
  }
  return {};
}

std::vector<Call> mesh_calls(const MeshSpec& s, int line, int column) {
  const TriMesh m = tessellate(s);
  const std::vector<V3> perVertex = s.normals == MeshNormals::Face ? std::vector<V3>{} : vertex_normals(s, m);
  std::vector<Call> calls;
  calls.reserve(m.triangles.size() * 6 + 2);
  calls.push_back(make_call(Op::Begin, {}, line, column, {gl::TRIANGLES}));
  for (const ref::Triangle& t : m.triangles) {
    const V3 face = ref::face_normal<double>(m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
    for (std::uint32_t i : t) {
      calls.push_back(
          make_call(Op::Normal, floats(s.normals == MeshNormals::Face ? face : perVertex[i]), line, column));
      calls.push_back(make_call(Op::Vertex, floats(m.positions[i]), line, column));
    }
  }
  calls.push_back(make_call(Op::End, {}, line, column));
  return calls;
}

// ----- @mesh vocabulary -----

namespace {

struct MeshKey {
  std::string_view key;
  unsigned kinds;  // bit per MeshKind
};
constexpr unsigned kAll = 0xF, kSph = 1, kEll = 2, kTor = 4, kImp = 8;
constexpr MeshKey kMeshKeys[] = {{"normals", kAll},
                                 {"mode", kAll},
                                 {"slices", kSph | kEll | kTor},
                                 {"stacks", kSph | kEll | kTor},
                                 {"grid", kImp},
                                 {"surface", kImp},
                                 {"radius", kSph | kImp},
                                 {"a", kEll | kImp},
                                 {"b", kEll | kImp},
                                 {"c", kEll | kImp},
                                 {"R", kTor | kImp},
                                 {"r", kTor | kImp}};
constexpr std::string_view kMeshKinds[] = {"sphere", "ellipsoid", "torus", "implicit"};

}  // namespace

std::span<const std::string_view> mesh_kind_names() { return kMeshKinds; }

std::vector<std::string_view> mesh_keys_of(MeshKind kind) {
  std::vector<std::string_view> v;
  for (const MeshKey& k : kMeshKeys)
    if (k.kinds & (1u << static_cast<unsigned>(kind))) v.push_back(k.key);
  return v;
}

void set_mesh_key(MeshSpec& spec, const std::string& key, const std::string& val, const SourceLoc& at) {
  const std::string usage = "expected: @mesh sphere|ellipsoid|torus|implicit key=value... (see docs/case-format.md)";
  auto fail = [&](const std::string& msg, const std::string& hint) { throw UserError(at, msg, val, hint); };
  auto integer = [&](int lo, int hi) {
    if (val.find_first_not_of("0123456789") != std::string::npos || val.size() > 6 || std::stoi(val) < lo ||
        std::stoi(val) > hi)
      fail(key + " must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", usage);
    return std::stoi(val);
  };
  auto positive = [&]() {
    if (classify_number(val) == NumKind::Special) fail(key + " must be finite", usage);
    const float f = parse_binary32(at.file, at.line, at.column, val, false);
    if (!(f > 0)) fail(key + " must be positive", usage);
    return static_cast<double>(f);
  };
  auto choice = [&](std::span<const std::string_view> names) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == val || (key == "mode" && strip_gl_prefix(val) == names[k])) return static_cast<int>(k);
    fail("`" + val + "` is not a value of " + key, suggest(val, names) + "expected one of: " + join(names));
    return 0;
  };
  static constexpr std::string_view normalsNames[] = {"face", "average", "gradient"};
  static constexpr std::string_view modeNames[] = {"TRIANGLES"};
  static constexpr std::string_view surfaceNames[] = {"sphere", "ellipsoid", "torus"};
  if (key == "normals")
    spec.normals = static_cast<MeshNormals>(choice(normalsNames));
  else if (key == "mode")
    choice(modeNames);
  else if (key == "surface")
    spec.surface = static_cast<MeshKind>(choice(surfaceNames));
  else if (key == "slices")
    spec.slices = integer(3, 1024);
  else if (key == "stacks")
    spec.stacks = integer(spec.kind == MeshKind::Torus ? 3 : 2, 1024);
  else if (key == "grid")
    spec.grid = integer(2, 128);
  else if (key == "radius")
    spec.radius = positive();
  else if (key == "a")
    spec.a = positive();
  else if (key == "b")
    spec.b = positive();
  else if (key == "c")
    spec.c = positive();
  else if (key == "R")
    spec.R = positive();
  else
    spec.r = positive();
}

long mesh_triangle_count(const MeshSpec& spec) {
  switch (spec.kind) {
    case MeshKind::Torus: return 2L * spec.slices * spec.stacks;
    case MeshKind::Implicit: return -1;
    default: return 2L * spec.slices * (spec.stacks - 1);
  }
}

}  // namespace ff
