// Polygon (triangle) rasterization, point-sampled at pixel centres (GL 2.1 §3.5.1), filled as spans
// between the edges on each row (the seed lecture's "render horizontal span between each edge's
// pixel"). Edges are exact on the snapped grid; a centre exactly on an edge belongs to the triangle
// only for a top or left edge, so triangles sharing an edge produce each fragment once.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "ref/diamond.h"
#include "ref/exact.h"
#include "ref/raster_line.h"
#include "ref/vertex.h"

namespace ff::ref {

template <class S>
struct PolyFragment {
  int x, y;
  S b0, b1, b2;
};  // perspective-correct barycentrics of a, b, c

// Signed window-space area (§2.14.1 eq. 2.6): a = 1/2 Σ x_i·y_{i+1} - x_{i+1}·y_i; positive = CCW.
template <class S>
S signed_area(const std::vector<WindowVertex<S>>& poly) {
  S sum(0);
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = poly[i].win;
    const auto& q = poly[(i + 1) % n].win;
    sum += p.x * q.y - q.x * p.y;
  }
  return sum / S(2);
}

// Largest number of pixels a triangle's bounding box may hold (bounds the reference's work).
inline constexpr std::int64_t kMaxTrianglePixels = std::int64_t(1) << 26;

// Twice the signed area of grid triangle (p, q, r), exact.
inline i128 orient2(GridPoint p, GridPoint q, GridPoint r) {
  return (i128(q.x) - p.x) * (i128(r.y) - p.y) - (i128(q.y) - p.y) * (i128(r.x) - p.x);
}

// Top-left rule for a counter-clockwise triangle (y up): an edge p -> q going down (left edge) or
// horizontal going left (top edge) owns the centres lying exactly on it.
inline bool owns_ties(GridPoint p, GridPoint q) { return q.y < p.y || (q.y == p.y && q.x < p.x); }

// On row centre Y, the pixel indices i (centre X = i·U + U/2) with E(X) > 0, or >= 0 when the edge owns
// ties, where E = (q - p) × (X - p) is the edge function of the CCW edge p -> q. Narrows [lo, hi].
inline void narrow_span(GridPoint p, GridPoint q, i128 Y, std::int64_t U, i128& lo, i128& hi) {
  const i128 dx = i128(q.x) - p.x, dy = i128(q.y) - p.y;
  const i128 alpha = -dy * U, beta = dx * (Y - p.y) - dy * (i128(U / 2) - p.x);  // E(i) = alpha·i + beta
  const bool tie = owns_ties(p, q);
  if (alpha == 0) {
    if (!(beta > 0 || (tie && beta == 0))) hi = lo - 1;
  } else if (alpha > 0) {
    lo = std::max(lo, tie ? ceil_div(-beta, alpha) : floor_div(-beta, alpha) + 1);
  } else {
    hi = std::min(hi, tie ? floor_div(beta, -alpha) : ceil_div(beta, -alpha) - 1);
  }
}

// Screen-space barycentric weights of (px, py) in the tier, then §3.5.1 perspective correction
// (eq. 3.9): b_i = (λ_i / w_i) / Σ λ_j / w_j. Non-positive w: the linear weights.
template <class S>
std::array<S, 3> triangle_weights(const WindowVertex<S>& a, const WindowVertex<S>& b, const WindowVertex<S>& c,
                                  const S& px, const S& py) {
  auto cr = [](const Vec3<S>& p, const Vec3<S>& q, const S& x, const S& y) {
    return (q.x - p.x) * (y - p.y) - (q.y - p.y) * (x - p.x);
  };
  const S area = cr(a.win, b.win, c.win.x, c.win.y);
  std::array<S, 3> l{cr(b.win, c.win, px, py) / area, cr(c.win, a.win, px, py) / area, cr(a.win, b.win, px, py) / area};
  if (!(a.w > S(0)) || !(b.w > S(0)) || !(c.w > S(0))) return l;
  const S qa = l[0] / a.w, qb = l[1] / b.w, qc = l[2] / c.w, sum = qa + qb + qc;
  return {qa / sum, qb / sum, qc / sum};
}

// The triangle's fragments on the grid of 2^subpixelBits per pixel (vertices snapped round-half-even),
// rows bottom to top, each row left to right. Either orientation; zero area, NaN/Inf, or a bounding
// box beyond kMaxTrianglePixels: nothing.
template <class S>
std::vector<PolyFragment<S>> rasterize_triangle(const WindowVertex<S>& a, const WindowVertex<S>& b,
                                                const WindowVertex<S>& c, int subpixelBits) {
  std::vector<PolyFragment<S>> out;
  const int bits = std::clamp(subpixelBits, 1, kMaxSubpixelBits);
  const std::int64_t U = std::int64_t(1) << bits;
  std::array<GridPoint, 3> g{};
  if (!snap_point(a.win, bits, g[0]) || !snap_point(b.win, bits, g[1]) || !snap_point(c.win, bits, g[2])) return out;
  const i128 o = orient2(g[0], g[1], g[2]);
  if (o == 0) return out;
  if (o < 0) std::swap(g[1], g[2]);  // walk the edges counter-clockwise
  const std::int64_t ylo = std::min({g[0].y, g[1].y, g[2].y}), yhi = std::max({g[0].y, g[1].y, g[2].y});
  const std::int64_t xlo = std::min({g[0].x, g[1].x, g[2].x}), xhi = std::max({g[0].x, g[1].x, g[2].x});
  const i128 r0 = floor_div(ylo, U) - 1, r1 = floor_div(yhi, U) + 1;
  const i128 c0 = floor_div(xlo, U) - 1, c1 = floor_div(xhi, U) + 1;
  if ((r1 - r0 + 1) * (c1 - c0 + 1) > kMaxTrianglePixels) return out;
  for (i128 j = r0; j <= r1; ++j) {
    const i128 Y = j * U + U / 2;
    i128 lo = c0, hi = c1;
    for (int e = 0; e < 3; ++e) narrow_span(g[e], g[(e + 1) % 3], Y, U, lo, hi);
    const S py = S(S(double(static_cast<std::int64_t>(j))) + S(0.5));
    for (i128 i = lo; i <= hi; ++i) {
      const S px = S(S(double(static_cast<std::int64_t>(i))) + S(0.5));
      auto w = triangle_weights(a, b, c, px, py);
      out.push_back({static_cast<int>(i), static_cast<int>(j), w[0], w[1], w[2]});
    }
  }
  return out;
}

// The contract's form: GL's usual 8 subpixel bits (ref/variant.h Variants::subpixelBits).
template <class S>
std::vector<PolyFragment<S>> rasterize_triangle(const WindowVertex<S>& a, const WindowVertex<S>& b,
                                                const WindowVertex<S>& c) {
  return rasterize_triangle(a, b, c, 8);
}

}  // namespace ff::ref
