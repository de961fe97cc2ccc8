// Cohen–Sutherland line clipping against an axis-aligned rectangle, and the point-in-rectangle test
// (the seed lecture's "Cohen-Sutherland Line Clipping" and "Point Clipping" slides; Foley–van Dam
// §3.12.3). Not GL's rule (GL clips in homogeneous space, ref/clip.h); kept as the slides' algorithm
// and made robust: every intersection is computed from the ORIGINAL segment, each endpoint is clipped
// at most once per boundary, so the loop ends after at most 8 steps and rounding never compounds.
#pragma once
#include "ref/scalar.h"

namespace ff::ref {

enum : unsigned { CS_LEFT = 1, CS_RIGHT = 2, CS_BOTTOM = 4, CS_TOP = 8 };

template <class S>
struct Segment2 {
  S x0, y0, x1, y1;
};

// Region code (slide: "keep a bit-code to indicate which region a vertex is in"). On a boundary
// counts as inside (closed rectangle). NaN compares false everywhere: code 0, so callers reject NaN.
template <class S>
unsigned region_code(S x, S y, S xmin, S ymin, S xmax, S ymax) {
  unsigned c = 0;
  if (x < xmin)
    c |= CS_LEFT;
  else if (x > xmax)
    c |= CS_RIGHT;
  if (y < ymin)
    c |= CS_BOTTOM;
  else if (y > ymax)
    c |= CS_TOP;
  return c;
}

// The slide's point-in-rectangle test, closed on all sides. NaN: outside.
template <class S>
bool point_in_rect(S x, S y, S xmin, S ymin, S xmax, S ymax) {
  return x >= xmin && x <= xmax && y >= ymin && y <= ymax;
}

// Where the ORIGINAL segment crosses boundary `bit`, interpolated from the endpoint `from` (the one
// on the inside of that boundary, for accuracy when the other end is far away).
template <class S>
void cs_boundary_point(const Segment2<S>& s, bool fromEnd1, unsigned bit, S xmin, S ymin, S xmax, S ymax, S& x, S& y) {
  S fx = fromEnd1 ? s.x1 : s.x0, fy = fromEnd1 ? s.y1 : s.y0;
  S tx = fromEnd1 ? s.x0 : s.x1, ty = fromEnd1 ? s.y0 : s.y1;
  if (bit & (CS_LEFT | CS_RIGHT)) {
    x = (bit & CS_LEFT) ? xmin : xmax;
    y = fy + (ty - fy) * ((x - fx) / (tx - fx));
  } else {
    y = (bit & CS_BOTTOM) ? ymin : ymax;
    x = fx + (tx - fx) * ((y - fy) / (ty - fy));
  }
}

template <class S>
unsigned cs_lowest_bit(unsigned c) {
  return c & (~c + 1u);
}

// Trivial accept !(c0|c1), trivial reject (c0&c1), otherwise move one outside endpoint onto one
// boundary and recompute its code, ignoring the boundaries it was already moved onto (a point placed
// on x = xmin is on it, whatever rounding did to y). At most 4 moves per endpoint; if rounding near a
// corner still leaves codes, the result is clamped into the rectangle. NaN/Inf or an empty
// rectangle: rejected. Returns false when rejected, else writes the clipped segment.
template <class S>
bool cohen_sutherland_ordered(Segment2<S> in, S xmin, S ymin, S xmax, S ymax, Segment2<S>& out) {
  using T = Traits<S>;
  Segment2<S> cur = in;
  unsigned done0 = 0, done1 = 0;  // boundaries each endpoint has been moved onto
  for (int step = 0; step < 8; ++step) {
    unsigned c0 = region_code(cur.x0, cur.y0, xmin, ymin, xmax, ymax) & ~done0;
    unsigned c1 = region_code(cur.x1, cur.y1, xmin, ymin, xmax, ymax) & ~done1;
    if (!(c0 | c1)) break;      // slide: render, no clipping needed
    if (c0 & c1) return false;  // slide: don't render
    bool moveEnd1 = c0 == 0;
    unsigned bit = cs_lowest_bit<S>(moveEnd1 ? c1 : c0);
    S x, y;
    cs_boundary_point(in, !moveEnd1, bit, xmin, ymin, xmax, ymax, x, y);
    if (moveEnd1) {
      cur.x1 = x;
      cur.y1 = y;
      done1 |= bit;
    } else {
      cur.x0 = x;
      cur.y0 = y;
      done0 |= bit;
    }
  }
  // Both ends were moved onto boundaries; a segment that misses the rectangle ends up with both
  // points outside on the same side of some boundary, or reversed along the original direction.
  for (S v : {cur.x0, cur.y0, cur.x1, cur.y1})
    if (!T::isfinite(v)) return false;  // a 0/0 from a degenerate rounding case: reject, never NaN out
  unsigned c0 = region_code(cur.x0, cur.y0, xmin, ymin, xmax, ymax);
  unsigned c1 = region_code(cur.x1, cur.y1, xmin, ymin, xmax, ymax);
  if (c0 & c1) return false;
  S dx = in.x1 - in.x0, dy = in.y1 - in.y0;
  if ((cur.x1 - cur.x0) * dx + (cur.y1 - cur.y0) * dy < S(0)) return false;  // clipped ends crossed
  auto clampv = [](S v, S lo, S hi) { return v < lo ? lo : (v > hi ? hi : v); };
  out = {clampv(cur.x0, xmin, xmax), clampv(cur.y0, ymin, ymax), clampv(cur.x1, xmin, xmax),
         clampv(cur.y1, ymin, ymax)};
  return true;
}

// The endpoints are processed in a canonical order (lexicographically smaller original first), so
// swapping them gives the same segment reversed, bit for bit, even where rounding decides.
template <class S>
bool cohen_sutherland(Segment2<S> in, S xmin, S ymin, S xmax, S ymax, Segment2<S>& out) {
  using T = Traits<S>;
  for (S v : {in.x0, in.y0, in.x1, in.y1, xmin, ymin, xmax, ymax})
    if (!T::isfinite(v)) return false;
  if (!(xmin <= xmax && ymin <= ymax)) return false;
  const bool swap = in.x1 < in.x0 || (in.x1 == in.x0 && in.y1 < in.y0);
  if (!swap) return cohen_sutherland_ordered(in, xmin, ymin, xmax, ymax, out);
  Segment2<S> r{};
  if (!cohen_sutherland_ordered(Segment2<S>{in.x1, in.y1, in.x0, in.y0}, xmin, ymin, xmax, ymax, r)) return false;
  out = {r.x1, r.y1, r.x0, r.y0};
  return true;
}

}  // namespace ff::ref
