// The diamond-exit predicate of GL 2.1 §3.4.1, exact on an integer grid.
// Coordinates are integers in grid units (2^subpixelBits per pixel). The diamond of the fragment
// centred at c is R_f = { p : |px - cx| + |py - cy| < H } (H = half a pixel, open). §3.4.1 perturbs
// both endpoints by -(ε, ε²) to break ties; here ε is an infinitesimal: every quantity is a
// polynomial c0 + c1·ε + c2·ε², compared lexicographically, so the result is the one "for any
// 0 < δ ≤ ε" the spec asks for, and no tie survives.
#pragma once
#include <cstdint>

#include "ref/exact.h"

namespace ff::ref {

struct GridPoint {
  std::int64_t x, y;
};

// c0 + c1·ε + c2·ε², ε -> 0+.
struct Eps2 {
  i128 c0 = 0, c1 = 0, c2 = 0;
};
inline Eps2 operator*(const Eps2& a, i128 k) { return {a.c0 * k, a.c1 * k, a.c2 * k}; }
inline Eps2 operator+(const Eps2& a, const Eps2& b) { return {a.c0 + b.c0, a.c1 + b.c1, a.c2 + b.c2}; }
inline int eps_sign(const Eps2& a) {
  if (a.c0 != 0) return a.c0 > 0 ? 1 : -1;
  if (a.c1 != 0) return a.c1 > 0 ? 1 : -1;
  if (a.c2 != 0) return a.c2 > 0 ? 1 : -1;
  return 0;
}

// A bound on the segment parameter t: num / den with den > 0.
struct TBound {
  Eps2 num;
  i128 den = 1;
};
inline bool t_less(const TBound& a, const TBound& b) {  // a < b  <=>  a.num·b.den < b.num·a.den
  return eps_sign(a.num * b.den + b.num * (-a.den)) < 0;
}

// |v - ε·k| for an integer v, k = 1 (x) or the ε² slot (y): the perturbed coordinate's magnitude.
inline Eps2 abs_perturbed(std::int64_t v, bool squared) {
  Eps2 e;
  i128 s = v > 0 ? -1 : 1;  // v > 0: v - ε; v <= 0: -v + ε (v == 0: ε)
  e.c0 = v > 0 ? v : -i128(v);
  (squared ? e.c2 : e.c1) = s;
  return e;
}

// True when the perturbed endpoint b - (ε, ε²) lies in the open diamond of radius H around c.
inline bool ends_in_diamond(GridPoint b, GridPoint c, std::int64_t H) {
  Eps2 m = abs_perturbed(b.x - c.x, false) + abs_perturbed(b.y - c.y, true);
  return eps_sign(m + Eps2{-i128(H), 0, 0}) < 0;
}

// True when the perturbed closed segment [a', b'] meets the open diamond of radius H around c.
// The diamond is 4 open half-planes s1·x + s2·y < H; along p(t) = a' + t·(b - a) each one bounds t
// (t·β < H - s1·ax - s2·ay + s1·ε + s2·ε², β = s1·dx + s2·dy); t in [0, 1] must satisfy them all.
inline bool segment_hits_diamond(GridPoint a, GridPoint b, GridPoint c, std::int64_t H) {
  const i128 ax = a.x - c.x, ay = a.y - c.y, dx = i128(b.x) - a.x, dy = i128(b.y) - a.y;
  bool hasLo = false, hasHi = false;
  TBound lo, hi;
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      const i128 beta = s1 * dx + s2 * dy;
      const Eps2 n{i128(H) - s1 * ax - s2 * ay, s1, s2};
      if (beta == 0) {
        if (eps_sign(n) <= 0) return false;  // 0 < n needed for every t
      } else if (beta > 0) {
        TBound u{n, beta};
        if (!hasHi || t_less(u, hi)) hi = u;
        hasHi = true;
      } else {
        TBound l{n * -1, -beta};
        if (!hasLo || t_less(lo, l)) lo = l;
        hasLo = true;
      }
    }
  const TBound zero{{0, 0, 0}, 1}, one{{1, 0, 0}, 1};
  if (hasLo && !t_less(lo, one)) return false;
  if (hasHi && !t_less(zero, hi)) return false;
  if (hasLo && hasHi && !t_less(lo, hi)) return false;
  return true;
}

// §3.4.1: fragment f is produced when the segment meets R_f and does not end in R_f.
inline bool diamond_exit_produces(GridPoint a, GridPoint b, GridPoint c, std::int64_t H) {
  return !ends_in_diamond(b, c, H) && segment_hits_diamond(a, b, c, H);
}

}  // namespace ff::ref
