// The depth test as the reference machine runs it (GL 2.1 §4.1.6, §4.2.2, §4.2.3): state, both
// buffers (ref/depth.h), the per-fragment test of the reference image, and the coverage classes a
// depth-tested primitive leaves (a surely rejected fragment writes nothing; an undetermined one may).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "ref/coverage.h"
#include "ref/depth.h"
#include "ref/error_model.h"
#include "ref/scalar.h"
#include "ref/vertex.h"
#include "ref/window.h"

namespace ff::ref {

class DepthStage {
 public:
  DepthState state;

  explicit DepthStage(int w = 0, int h = 0) : buf_(w, h) {}

  // The current primitive, for fragment() and classify().
  void set_primitive(const DepthPrimitive& p) { prim_ = p; }
  const DepthPrimitive& primitive() const { return prim_; }

  // §4.1.6: whether the reference's fragment at (x, y) survives the test (always, when disabled; a
  // disabled test also leaves the buffer as it is).
  bool fragment(int x, int y) { return !state.test || buf_.test_and_write(x, y, prim_.z_at(x + 0.5, y + 0.5), state); }

  // The primitive's coverage raises between hold and commit are capped by the depth outcome at each
  // pixel, and the set of values GL's buffer may hold is updated (nothing happens while the test is off).
  void hold(CoverageMap& cov) {
    if (state.test) cov.hold();
  }
  void commit(CoverageMap& cov, bool blending) {
    if (!state.test) return;
    cov.commit([&](int x, int y, Coverage c) {
      const DepthOutcome o = buf_.outcome(x, y, prim_, state.func);
      const DepthCap cap = depth_cap(c, o, blending);
      if (state.mask && cap.cls != Coverage::MustNot)
        buf_.update(x, y, prim_, cap.cls == Coverage::Must && o == DepthOutcome::Pass);
      return cap;
    });
  }

  // §4.2.3: DEPTH_BUFFER_BIT clears to the clear value, under the mask (§4.2.2) and the scissor.
  template <class Inside>
  void clear(int w, int h, Inside&& scissorPasses) {
    if (!state.mask) return;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (scissorPasses(x, y)) buf_.clear(x, y, state.clear);
  }

 private:
  DepthBuffer buf_;
  DepthPrimitive prim_;
};

// The freedom of GL's z at a fragment beyond the vertex's own window-z bound (ErrorBounds::depth):
// the buffer's rounding (kDepthQuantum) and, times the primitive's z gradient per pixel, where GL's
// vertices may lie (the position bound plus one subpixel step of snapping) and, for lines, the one
// unit a fragment may move (§3.4.1 rule 1), plus half a pixel for the sample's place along the line.
template <class S>
DepthPrimitive point_depth(const WindowVertex<S>& w, const ErrorBounds& b, std::uint64_t key) {
  DepthPrimitive p;
  p.z0 = Traits<S>::to_double(w.win.z);
  p.slack = b.depth + kDepthQuantum;
  p.key = key;
  return p;
}

template <class S>
DepthPrimitive line_depth(const WindowVertex<S>& a, const WindowVertex<S>& b, const ErrorBounds& eb,
                          std::uint64_t key) {
  DepthPrimitive p;
  p.kind = DepthPrimitive::Line;
  p.x0 = Traits<S>::to_double(a.win.x), p.y0 = Traits<S>::to_double(a.win.y), p.z0 = Traits<S>::to_double(a.win.z);
  p.x1 = Traits<S>::to_double(b.win.x), p.y1 = Traits<S>::to_double(b.win.y), p.z1 = Traits<S>::to_double(b.win.z);
  const double len = std::max({std::fabs(p.x1 - p.x0), std::fabs(p.y1 - p.y0), 1.0});
  const double grad = std::fabs(p.z1 - p.z0) / len;
  p.slack = eb.depth + kDepthQuantum + grad * (eb.position + 2.5);
  p.key = key;
  return p;
}

// A polygon's plane is that of its first three window vertices; a polygon of more vertices need only
// take a convex combination of theirs (§3.5.1), so the vertices' distance from that plane is freedom too.
template <class S>
DepthPrimitive polygon_depth(const std::vector<WindowVertex<S>>& win, const ErrorBounds& eb, int subpixelBits,
                             std::uint64_t key) {
  auto at = [&](size_t i, double o[3]) {
    o[0] = Traits<S>::to_double(win[i].win.x), o[1] = Traits<S>::to_double(win[i].win.y);
    o[2] = Traits<S>::to_double(win[i].win.z);
  };
  double a[3], b[3], c[3];
  at(0, a), at(1, b), at(2, c);
  DepthPrimitive p = depth_plane(a, b, c);
  double off = 0;
  for (size_t i = 3; i < win.size(); ++i) {
    double v[3];
    at(i, v);
    off = std::max(off, std::fabs(v[2] - p.z_at(v[0], v[1])));
  }
  const double grad = std::fabs(p.dzdx) + std::fabs(p.dzdy);
  p.slack = eb.depth + kDepthQuantum + off + grad * (eb.position + std::ldexp(1.0, -subpixelBits));
  p.key = key;
  return p;
}

// Identity of a draw's geometry inputs (ref/depth.h): the matrices, viewport, depth range and mode,
// as doubles (every tier's values convert exactly enough to tell inputs apart bit for bit).
template <class S>
std::uint64_t draw_geometry_key(const Mat4<S>& mv, const Mat4<S>& pr, const ViewportBox& vp, const DepthRangeS<S>& dr,
                                std::uint32_t mode) {
  double v[32 + 7];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      v[c * 4 + r] = Traits<S>::to_double(mv[c][r]), v[16 + c * 4 + r] = Traits<S>::to_double(pr[c][r]);
  const double rest[7] = {
      double(vp.x), double(vp.y), double(vp.w), double(vp.h), Traits<S>::to_double(dr.n), Traits<S>::to_double(dr.f),
      double(mode)};
  for (int k = 0; k < 7; ++k) v[32 + k] = rest[k];
  return fnv1a(v, sizeof v);
}

// Identity of one primitive: its vertices' keys, in order.
inline std::uint64_t primitive_key(const std::vector<std::uint64_t>& keys, std::initializer_list<size_t> idx) {
  std::uint64_t k[4] = {};
  size_t n = 0;
  for (size_t i : idx) k[n++] = keys[i];
  return fnv1a(k, n * sizeof k[0]);
}

// The same for any number of vertices (a POLYGON's).
inline std::uint64_t primitive_key(const std::vector<std::uint64_t>& keys, const std::vector<size_t>& idx) {
  std::uint64_t h = fnv1a(nullptr, 0);
  for (size_t i : idx) h = fnv1a(&keys[i], sizeof keys[i], h);
  return h;
}

}  // namespace ff::ref
